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
  for (auto it = stats.scalars.begin(); it != stats.scalars.end();) {
    if (std::isfinite(it->second)) {
      ++it;
    } else {
      bad.push_back("'" + it->first + "'");
      it = stats.scalars.erase(it);
    }
  }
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

EpisodeRecord run_episode(const Scenario& scenario, Planner& planner, const RunOptions& options) {
  World world(scenario, options.seed);
  EpisodeRecord record;
  fill_header(record, scenario, world, options.seed);
  record.planner = options.planner_name.empty() ? planner.name() : options.planner_name;
  record.planner_params = options.planner_params.values();

  const ProblemSpec& problem = world.problem();
  const int max_steps = options.max_steps > 0 ? options.max_steps : problem.max_steps;
  const double d_max = problem.distance_scale();
  EpisodeSummary& sum = record.summary;
  sum.outcome = Outcome::timeout;
  sum.min_clearance = world.clearance();
  Fnv1a64 hash;
  hash_episode_state(hash, -1, record.initial_robot, record.initial_obstacles);

  const Kinematics model = problem.robot_limits.model;
  if (!planner.supports(model)) {
    std::string supported;
    for (const Kinematics k : {Kinematics::heading_jump, Kinematics::unicycle, Kinematics::diff_drive})
      if (planner.supports(k)) supported += (supported.empty() ? "" : ", ") + std::string(to_string(k));
    throw Error(detail::concat("planner '", record.planner, "' does not support robot.kinematics ",
                               to_string(model), " (", scenario.path.empty() ? "scenario" : scenario.path,
                               "); it supports: ", supported.empty() ? "none" : supported));
  }
  MetricAccumulator metrics(record.world, record.initial_robot, scenario.metrics);
  planner.reset();
  // The summary as of the steps so far, so an observer sees a consistent record.
  double planning_total = 0.0;
  const auto settle_summary = [&] {
    sum.mean_planning_time = sum.steps > 0 ? planning_total / sum.steps : 0.0;
    sum.hash = hash.value();
    sum.metrics = metrics.finish(sum);
  };
  if (options.on_step) {
    settle_summary();
    options.on_step(record, nullptr);
  }
  Vec2 previous_position = record.initial_robot.position;
  double discount = 1.0;
  for (int k = 0; k < max_steps; ++k) {
    StepRecord st;
    st.step = k;
    st.time = k * problem.dt;
    const Snapshot snap = world.snapshot();
    Rng rng(derive_seed(options.seed, "planner", static_cast<std::uint64_t>(k)));

    PlanResult plan = guarded_plan(planner, snap, rng, st.warnings, &st.planning_time);

    const WorldStepResult res = world.step(plan.action);
    st.action = res.executed;
    if (st.action.model == Kinematics::heading_jump) st.action.heading = wrap_angle(st.action.heading);
    st.requested = res.requested;
    if (res.requested && res.event != StepEvent::invalid_action) ++sum.clamped_commands;
    st.robot = world.robot();
    st.obstacles = world.obstacles();
    st.removed = res.removed;
    st.contacts = res.contacts;
    st.stats = std::move(plan.stats);
    st.warnings.insert(st.warnings.end(), res.warnings.begin(), res.warnings.end());
    st.reward = step_reward(problem.reward, res.event, st.robot.position, problem.goal, d_max);

    sum.discounted_return += discount * st.reward;
    sum.undiscounted_return += st.reward;
    discount *= problem.reward.gamma;
    sum.path_length += (st.robot.position - previous_position).norm();
    previous_position = st.robot.position;
    sum.min_clearance = std::min(sum.min_clearance, world.clearance());
    sum.contacts += static_cast<int>(res.contacts.size());
    for (const ContactEvent& c : res.contacts)
      if (c.missed_by_step_end) ++sum.contacts_missed_by_step_end;
    sum.warnings += static_cast<int>(st.warnings.size());
    planning_total += st.planning_time;
    sum.max_planning_time = std::max(sum.max_planning_time, st.planning_time);
    sum.steps = k + 1;
    hash_episode_state(hash, k, st.robot, st.obstacles);
    metrics.add_step(st);

    const StepEvent event = res.event;
    if (res.ending && event != StepEvent::none) sum.collision = res.ending;
    if (event == StepEvent::collision) {
      // The reference's two flags: any collision, and a collision while the robot moved.
      sum.any_collision = true;
      sum.collided_while_moving = res.ending && res.ending->robot_moving;
    }
    if (options.keep_steps) record.steps.push_back(std::move(st));
    if (event == StepEvent::goal) sum.outcome = Outcome::success;
    if (event == StepEvent::collision) sum.outcome = Outcome::collision;
    if (event == StepEvent::out_of_bounds) sum.outcome = Outcome::out_of_bounds;
    if (event == StepEvent::invalid_action) sum.outcome = Outcome::invalid_action;
    if (options.on_step) {
      settle_summary();
      options.on_step(record, options.keep_steps ? &record.steps.back() : &st);
    }
    if (event != StepEvent::none) break;
  }
  settle_summary();
  return record;
}

}  // namespace vomcts
