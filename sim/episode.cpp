#include "sim/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/kinematics.hpp"
#include "core/params.hpp"
#include "sim/world.hpp"

namespace vomcts {

namespace {

void fill_header(EpisodeRecord& r, const Scenario& s, const World& world, std::uint64_t seed) {
  r.version = VOMCTS_VERSION;
  r.scenario_file = s.path;
  r.scenario = scenario_to_json(s, world.resolved_obstacles());
  r.seed = seed;
  r.world = world.info();
  r.initial_robot = world.robot();
  r.initial_obstacles = world.obstacles();
}

bool snapshot_is_finite(const Snapshot& s) {
  bool ok = std::isfinite(s.robot.position.x()) && std::isfinite(s.robot.position.y()) &&
            std::isfinite(s.robot.heading);
  for (const ObstacleView& o : s.obstacles)
    ok = ok && std::isfinite(o.position.x()) && std::isfinite(o.position.y()) &&
         std::isfinite(o.radius) && std::isfinite(o.max_speed);
  return ok;
}

/// Drops the non-finite parts of a planner's statistics; returns their names.
std::vector<std::string> drop_non_finite_stats(PlanStats& stats) {
  std::vector<std::string> bad;
  for (const std::string& name : stats.scalars.drop_non_finite()) bad.push_back("'" + name + "'");
  auto finite_intervals = [](const std::vector<AngleInterval>& v) {
    for (const AngleInterval& i : v)
      if (!std::isfinite(i.lo) || !std::isfinite(i.hi)) return false;
    return true;
  };
  if (stats.vo_computed && (!finite_intervals(stats.safe_forward) || !finite_intervals(stats.safe_backward))) {
    bad.push_back("VO safe intervals");
    stats.safe_forward.clear();
    stats.safe_backward.clear();
    stats.vo_computed = false;
  }
  for (const RootActionStat& r : stats.root_actions) {
    if (!action_is_finite(r.action) || !std::isfinite(r.q)) {
      bad.push_back("root action values");
      stats.root_actions.clear();
      break;
    }
  }
  return bad;
}

}  // namespace

PlanResult guarded_plan(Planner& planner, const Snapshot& snap, Rng& rng,
                        std::vector<std::string>& warnings, double* planning_time) {
  RobotState braking_from = snap.robot;
  if (!std::isfinite(braking_from.heading)) braking_from.heading = 0.0;
  const Action stop = braking_primitive(braking_from, snap.spec().robot_limits, snap.spec().dt);
  if (!snapshot_is_finite(snap)) {
    warnings.push_back("non-finite value in the snapshot: planner skipped, robot stopped");
    return {stop, {}};
  }
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult plan = planner.plan(snap, rng);
  if (planning_time)
    *planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // A non-finite command is the world's to refuse (invalid_action); the
  // limits are the world's to enforce. A non-finite statistic means the
  // search itself went wrong (an argmax over NaN values picks anything): do
  // not trust the action it produced either.
  if (!action_is_finite(plan.action)) return plan;
  const std::vector<std::string> bad = drop_non_finite_stats(plan.stats);
  if (!bad.empty()) {
    std::string names;
    for (const std::string& b : bad) names += (names.empty() ? "" : ", ") + b;
    warnings.push_back("non-finite planner statistics (" + names + "): dropped, robot stopped");
    plan.action = stop;
  }
  return plan;
}

EpisodeRecord initial_record(const Scenario& scenario, std::uint64_t seed) {
  const World world(scenario, seed);
  EpisodeRecord r;
  fill_header(r, scenario, world, seed);
  r.summary.min_clearance = world.clearance();
  Fnv1a64 h;
  hash_episode_state(h, -1, r.initial_robot, r.initial_obstacles);
  r.summary.hash = h.value();
  return r;
}

namespace {
EpisodeRecord header_record(const Scenario& scenario, const World& world, const RunOptions& options) {
  EpisodeRecord r;
  fill_header(r, scenario, world, options.seed);
  r.planner = options.planner_name;
  r.planner_params = options.planner_params.values();
  return r;
}
}  // namespace

Episode::Episode(const Scenario& scenario, const RunOptions& options)
    : options_(options),
      world_(std::make_unique<World>(scenario, options.seed)),
      record_(header_record(scenario, *world_, options)),
      metrics_(record_.world, record_.initial_robot, scenario.metrics) {
  const ProblemSpec& problem = world_->problem();
  max_steps_ = options.max_steps > 0 ? options.max_steps : problem.max_steps;
  d_max_ = problem.distance_scale();
  EpisodeSummary& sum = record_.summary;
  sum.outcome = Outcome::timeout;
  sum.min_clearance = world_->clearance();
  hash_episode_state(hash_, -1, record_.initial_robot, record_.initial_obstacles);
  previous_position_ = record_.initial_robot.position;
  // The summary as of the steps so far, so an observer sees a consistent record.
  settle_summary();
  if (options_.on_step) options_.on_step(record_, nullptr);
}

Episode::~Episode() = default;

const ProblemSpec& Episode::problem() const { return world_->problem(); }

Snapshot Episode::snapshot() const { return world_->snapshot(); }

Rng planner_stream(std::uint64_t episode_seed, int step) {
  return Rng(derive_seed(episode_seed, "planner", static_cast<std::uint64_t>(step)));
}

PlanResult plan_episode_step(Planner& planner, const Snapshot& snapshot, std::vector<std::string>& warnings,
                             double* planning_time) {
  if (snapshot.step == 0) planner.reset();
  Rng rng = planner_stream(snapshot.episode_seed, snapshot.step);
  return guarded_plan(planner, snapshot, rng, warnings, planning_time);
}

Rng Episode::planner_rng() const { return planner_stream(options_.seed, steps()); }

void Episode::settle_summary() {
  EpisodeSummary& sum = record_.summary;
  sum.mean_planning_time = sum.steps > 0 ? planning_total_ / sum.steps : 0.0;
  sum.hash = hash_.value();
  sum.metrics = metrics_.finish(sum);
}

void check_planner_supports(const Planner& planner, const std::string& planner_name, Kinematics model,
                            const std::string& where) {
  if (planner.supports(model)) return;
  std::string supported;
  for (const Kinematics k : {Kinematics::heading_jump, Kinematics::unicycle, Kinematics::diff_drive})
    if (planner.supports(k)) supported += (supported.empty() ? "" : ", ") + std::string(to_string(k));
  throw Error(detail::concat("planner '", planner_name, "' does not support robot.kinematics ",
                             to_string(model), " (", where.empty() ? "scenario" : where,
                             "); it supports: ", supported.empty() ? "none" : supported));
}

void Episode::check_supports(const Planner& planner, const std::string& planner_name) const {
  check_planner_supports(planner, planner_name, problem().robot_limits.model, record_.scenario_file);
}

const StepRecord& Episode::step(Planner& planner, const std::string& planner_name) {
  VOMCTS_CHECK(!done(), "episode: step after the episode ended (", steps(), " steps, outcome ",
               to_string(record_.summary.outcome), ")");
  const Snapshot snap = world_->snapshot();
  if (snap.step == 0) check_supports(planner, planner_name.empty() ? planner.name() : planner_name);
  std::vector<std::string> warnings;
  double planning_time = 0.0;
  PlanResult plan = plan_episode_step(planner, snap, warnings, &planning_time);
  return step(std::move(plan), std::move(warnings), planning_time);
}

const StepRecord& Episode::step(PlanResult plan, std::vector<std::string> warnings,
                                double planning_time) {
  VOMCTS_CHECK(!done(), "episode: step after the episode ended (", steps(), " steps, outcome ",
               to_string(record_.summary.outcome), ")");
  const ProblemSpec& problem = world_->problem();
  EpisodeSummary& sum = record_.summary;
  const int k = sum.steps;
  StepRecord st;
  st.step = k;
  st.time = k * problem.dt;
  st.warnings = std::move(warnings);
  st.planning_time = planning_time;

  const WorldStepResult res = world_->step(plan.action);
  st.action = res.executed;
  if (st.action.model == Kinematics::heading_jump) st.action.heading = wrap_angle(st.action.heading);
  st.requested = res.requested;
  if (res.requested && res.event != StepEvent::invalid_action) ++sum.clamped_commands;
  st.robot = world_->robot();
  st.obstacles = world_->obstacles();
  st.removed = res.removed;
  st.contacts = res.contacts;
  st.stats = std::move(plan.stats);
  st.warnings.insert(st.warnings.end(), res.warnings.begin(), res.warnings.end());
  st.reward = step_reward(problem.reward, res.event, st.robot.position, problem.goal, d_max_);

  sum.discounted_return += discount_ * st.reward;
  sum.undiscounted_return += st.reward;
  discount_ *= problem.reward.gamma;
  sum.path_length += (st.robot.position - previous_position_).norm();
  previous_position_ = st.robot.position;
  sum.min_clearance = std::min(sum.min_clearance, world_->clearance());
  sum.contacts += static_cast<int>(res.contacts.size());
  for (const ContactEvent& c : res.contacts)
    if (c.missed_by_step_end) ++sum.contacts_missed_by_step_end;
  sum.warnings += static_cast<int>(st.warnings.size());
  planning_total_ += st.planning_time;
  sum.max_planning_time = std::max(sum.max_planning_time, st.planning_time);
  sum.steps = k + 1;
  hash_episode_state(hash_, k, st.robot, st.obstacles);
  metrics_.add_step(st);

  const StepEvent event = res.event;
  last_event_ = event;
  if (res.ending && event != StepEvent::none) sum.collision = res.ending;
  if (event == StepEvent::collision) {
    // The reference's two flags: any collision, and a collision while the robot moved.
    sum.any_collision = true;
    sum.collided_while_moving = res.ending && res.ending->robot_moving;
  }
  if (event == StepEvent::goal) sum.outcome = Outcome::success;
  if (event == StepEvent::collision) sum.outcome = Outcome::collision;
  if (event == StepEvent::out_of_bounds) sum.outcome = Outcome::out_of_bounds;
  if (event == StepEvent::invalid_action) sum.outcome = Outcome::invalid_action;
  if (event != StepEvent::none) ended_ = true;
  const StepRecord* kept = &last_step_;
  if (options_.keep_steps) {
    record_.steps.push_back(std::move(st));
    kept = &record_.steps.back();
  } else {
    last_step_ = std::move(st);
  }
  if (options_.on_step) {
    settle_summary();
    options_.on_step(record_, kept);
  }
  return *kept;
}

EpisodeRecord run_episode(const Scenario& scenario, Planner& planner, const RunOptions& options) {
  RunOptions named = options;
  if (named.planner_name.empty()) named.planner_name = planner.name();
  Episode episode(scenario, named);
  while (!episode.done()) episode.step(planner, named.planner_name);
  return episode.take_record();
}

}  // namespace vomcts
