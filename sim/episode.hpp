#pragma once
// The episode loop: snapshot -> planner -> action -> world step (contacts) ->
// reward -> termination, recorded step by step.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/kinematics.hpp"
#include "core/params.hpp"
#include "core/planner.hpp"
#include "sim/record.hpp"
#include "sim/scenario.hpp"

namespace vomcts {

/// Called by run_episode once with the initial state (`step` null, no steps
/// yet) and then after each step is recorded (`step` is that step, also when
/// keep_steps is false and `record.steps` stays empty). `record.summary` is
/// the summary so far (outcome set on the last step's call). For drawing or
/// watching an episode as it runs; it must not change the episode.
using StepObserver = std::function<void(const EpisodeRecord& record, const StepRecord* step)>;

struct RunOptions {
  std::string planner_name;        ///< for the record header
  Params planner_params;           ///< for the record header
  std::uint64_t seed = 1;          ///< episode seed: obstacles, placement and planner streams
  int max_steps = 0;               ///< 0: the scenario's
  bool keep_steps = true;          ///< false: summary only (sweeps), hash still computed
  StepObserver on_step;            ///< optional, see StepObserver
};

class World;

/// One episode stepped from outside, one decision at a time: the loop
/// run_episode() runs, and what the Python binding's Env drives, so both
/// record and hash the same steps. `scenario` must outlive the episode.
class Episode {
 public:
  /// Builds the world for options.seed and the record's header; calls
  /// options.on_step with the initial state.
  Episode(const Scenario& scenario, const RunOptions& options);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  const ProblemSpec& problem() const;
  /// What the planner sees at the current step.
  Snapshot snapshot() const;
  /// The stream the planner draws from at the current step (planner_stream).
  Rng planner_rng() const;
  /// Steps taken so far.
  int steps() const { return record_.summary.steps; }
  /// The episode ended (goal, collision, out of bounds, invalid action) or
  /// reached its step limit; step() is then an error.
  bool done() const { return ended_ || steps() >= max_steps_; }
  /// The step limit in force (options.max_steps, else the scenario's).
  int max_steps() const { return max_steps_; }
  /// How the last step ended (none before the first).
  StepEvent last_event() const { return last_event_; }

  /// Throws vomcts::Error naming the supported models unless `planner`
  /// supports the scenario's robot model.
  void check_supports(const Planner& planner, const std::string& planner_name) const;
  /// One step of the loop with `planner`: plan_episode_step() on the
  /// snapshot (at step 0 this checks the planner supports the robot model and
  /// resets it), then step(). The episode owns the planner's life: callers
  /// never reset it or derive its stream themselves.
  const StepRecord& step(Planner& planner, const std::string& planner_name = "");
  /// One step with a decision taken elsewhere: `plan` is applied by the
  /// world (which clamps or refuses it), `warnings` and `planning_time` (s)
  /// go into the step record. Returns the step (valid until the next step).
  const StepRecord& step(PlanResult plan, std::vector<std::string> warnings = {},
                         double planning_time = 0.0);

  /// The record so far, its summary settled to the steps taken.
  const EpisodeRecord& record() {
    settle_summary();
    return record_;
  }
  EpisodeRecord take_record() {
    settle_summary();
    return std::move(record_);
  }

 private:
  void settle_summary();
  const RunOptions options_;
  std::unique_ptr<World> world_;
  EpisodeRecord record_;
  MetricAccumulator metrics_;
  Fnv1a64 hash_;
  int max_steps_ = 0;
  double d_max_ = 0.0;
  double planning_total_ = 0.0;
  double discount_ = 1.0;
  Vec2 previous_position_ = Vec2::Zero();
  bool ended_ = false;
  StepEvent last_event_ = StepEvent::none;
  StepRecord last_step_;  ///< the last step when steps are not kept
};

/// Runs one episode of `scenario` with `planner` (Episode::step resets it at step 0).
EpisodeRecord run_episode(const Scenario& scenario, Planner& planner, const RunOptions& options);

/// A record with no steps: the scenario's initial state for `seed` (for drawing).
EpisodeRecord initial_record(const Scenario& scenario, std::uint64_t seed);

// action_is_finite(): core/kinematics.hpp.

/// The stream a planner draws from at step `step` of the episode with seed
/// `episode_seed`: derive_seed(episode_seed, "planner", step). Written once,
/// for the episode loop and for a loop driven from outside (Python).
Rng planner_stream(std::uint64_t episode_seed, int step);

/// Throws vomcts::Error naming the models `planner` supports unless it
/// supports `model`; `where` names the scenario ("" : "scenario").
void check_planner_supports(const Planner& planner, const std::string& planner_name, Kinematics model,
                            const std::string& where);

/// One decision by the episode's rules, the one place they are written: at
/// step 0 the planner is reset; it draws from planner_stream(snapshot's
/// episode seed, its step); the call goes through guarded_plan(). The episode
/// loop and Python's make_planner(...).plan both call this, so a loop driven
/// from outside makes the decisions `vomcts run` makes.
PlanResult plan_episode_step(Planner& planner, const Snapshot& snapshot, std::vector<std::string>& warnings,
                             double* planning_time);

/// One planner call with the numerical guards of the episode loop, each a
/// warning appended to `warnings`: a snapshot with a non-finite value skips the
/// planner; non-finite statistics (dropped from the result, as JSON cannot
/// hold them) make the action the braking one (heading_jump: speed 0, current
/// heading). A non-finite action is passed on for the world to refuse
/// (invalid_action), and the limits are the world's to enforce.
/// `planning_time` (s) gets the planner call's duration when not null.
PlanResult guarded_plan(Planner& planner, const Snapshot& snapshot, Rng& rng,
                        std::vector<std::string>& warnings, double* planning_time);

}  // namespace vomcts
