#pragma once
// MCTS_VO_PLUS (issue 15, beyond the paper): MCTS_VO_TREE with Algorithm 1's
// one-step VO kept as the hard filter at the root, plus three switchable
// ideas aimed at its one failure mode, a stopped robot walked into
// (docs/mcts_vo_plus.md):
//
//  1. Velocity estimation. The Snapshot has no velocities; the planner keeps
//     the last `velocity_window` positions of each obstacle id since reset()
//     and estimates v_i = (p_i(t) - p_i(t - w t_s)) / (w t_s), capped at
//     v_max,i. An obstacle seen once has no estimate (v_i = 0, spread v_max,i).
//  2. A moving model inside the search. At simulated step k obstacle i is the
//     disc centred at p_i + v_i min(k, H) t_s (clamped to the map) with radius
//     r_R + r_i + s_i min(k, H) t_s, s_i = `uncertainty_speed` (v_max,i when
//     there is no estimate yet), H = `horizon`. Tree nodes below the root are
//     pruned by VO against that predicted world (`tree_vo: predicted`); a node
//     where it leaves nothing safe is a predicted trap and the edge into it is
//     charged `trap_penalty`; a simulated step within `evade_time` seconds of
//     an obstacle's worst-case reach is charged `threat_weight`.
//  3. No safe action at the root (`no_safe_rule: time_to_reach`): instead of
//     stopping, the action of the ordinary action set (every speed, the
//     turning window) or standing still whose end point an obstacle can reach
//     latest at v_max,i, among those whose one-step path touches nothing as
//     observed.
//
// Guarantee kept: whenever Algorithm 1 (observed positions, discs inflated by
// v_max,i t_s) finds a safe heading at v_max or the backward speed, every
// root action is one of them, so the chosen action is one-step safe against
// any obstacle motion within v_max,i. Heading_jump (the paper's robot) only.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/planner.hpp"
#include "planners/registry.hpp"
#include "planners/vo/velocity_obstacles.hpp"
#include "planners/vo/vo_sampler.hpp"

namespace vomcts {

/// What the root does when Algorithm 1 finds nothing safe.
enum class NoSafeRule {
  stop,           ///< Algorithm 1: stand still (speed 0, any heading)
  time_to_reach,  ///< the action whose end point an obstacle can reach latest
  search,         ///< every action whose path touches nothing as observed; the search decides
};

/// "stop" / "time_to_reach" / "search"; throws vomcts::Error for anything else.
NoSafeRule no_safe_rule_from_string(const std::string& name);

/// Root filter beyond Algorithm 1 (evading early): off, or keep the actions
/// after which a second VO-safe step exists in the worst-case or predicted world.
enum class TwoStep { off, worst_case, predicted };
TwoStep two_step_from_string(const std::string& name);

struct PlusSettings {
  int simulations = 50;     ///< m, simulations per step
  double c = 10.0;          ///< UCB1 exploration constant
  double gamma = 0.7;       ///< discount of simulated returns
  int depth = 5;            ///< tree depth + rollout length, steps
  SamplerSettings rollout;  ///< epsilon, goal half-width delta
  VoSettings vo;            ///< Algorithm 1 at the root (fallback always stop)
  int velocity_window = 3;  ///< steps of history for the velocity estimate; 0: none (v_i = 0)
  double uncertainty_speed = 0.05;  ///< m/s, growth rate of a predicted disc
  int horizon = 3;                  ///< steps; the prediction stops changing beyond it
  bool predicted_tree_vo = true;    ///< tree nodes below the root: VO on the predicted world
  double trap_penalty = -20.0;       ///< reward added on entering a predicted trap (<= 0)
  double evade_time = 0.0;          ///< s; > 0: the worst-case reach horizon of the threat term
  double threat_weight = 0.0;       ///< reward subtracted per simulated step within that reach
  NoSafeRule no_safe = NoSafeRule::search;
  bool predicted_reach = true;   ///< time to reach along the estimate (else at v_max, straight)
  bool reach_path = true;        ///< the time to reach also checks the step's path, not only its end
  double reach_spread = 0.15;    ///< m/s, least growth of the time-to-reach discs (0: the model's spread)
  TwoStep two_step = TwoStep::predicted;
  bool measured_spread = false;  ///< spread from the tracker (else uncertainty_speed)
};

/// Reads PlusSettings from parameters declared by mcts_vo_plus_param_specs().
PlusSettings plus_settings_from(const Params& params);
std::vector<ParamSpec> mcts_vo_plus_param_specs();

/// The per-id velocity estimate of idea 1, kept between plan() calls of one
/// episode. Public for tests.
class VelocityTracker {
 public:
  struct Estimate {
    Vec2 velocity = Vec2::Zero();  ///< m/s
    bool known = false;            ///< at least two observations in the window
    double spread = 0.0;           ///< m/s, RMS deviation of the per-step velocities from `velocity`
    bool spread_known = false;     ///< at least three observations (two velocities)
  };
  void reset() { tracks_.clear(); }
  /// Records the snapshot's positions (a step at or before the last one seen
  /// restarts that obstacle's history: a new episode without reset()).
  void observe(const Snapshot& snapshot, int window);
  /// The estimate for `id` (unknown ids: not known).
  Estimate estimate(int id, double dt, double max_speed) const;

 private:
  struct Sample {
    int step = 0;
    Vec2 position = Vec2::Zero();
  };
  std::map<int, std::vector<Sample>> tracks_;  ///< oldest first, at most window + 1
};

class MctsVoPlusPlanner final : public Planner {
 public:
  explicit MctsVoPlusPlanner(const PlusSettings& settings);
  ~MctsVoPlusPlanner() override;
  const std::string& name() const override { return name_; }
  void reset() override;
  PlanResult plan(const Snapshot& snapshot, Rng& rng) override;
  // supports(): heading_jump only (the default); the search uses the paper's action set.

 private:
  struct Search;
  std::string name_ = "mcts_vo_plus";
  std::unique_ptr<Search> search_;
};

/// Registers mcts_vo_plus.
void append_mcts_vo_plus_planners(std::vector<PlannerInfo>& out);

}  // namespace vomcts
