#pragma once
// Hand-built snapshots for planner tests, without sim/: the paper's map
// (10 x 10 m, 4 border walls, goal (9, 9)) and random or placed obstacles.
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/planner.hpp"
#include "core/rng.hpp"
#include "core/snapshot.hpp"
#include "planners/registry.hpp"

namespace vomcts::test {

/// The paper's static problem (§1).
inline std::unique_ptr<ProblemSpec> paper_problem() {
  auto p = std::make_unique<ProblemSpec>();
  p->map = Bounds{};
  const Vec2 a(0, 0), b(10, 0), c(10, 10), d(0, 10);
  p->walls = {{a, b}, {b, c}, {c, d}, {d, a}};
  p->goal = Vec2(9, 9);
  return p;
}

/// The paper's problem with a rate model's robot: acceleration limits that
/// bind within a step, wheels 0.16 m apart as the paper_diff_drive robot's.
inline std::unique_ptr<ProblemSpec> rate_model_problem(Kinematics model) {
  auto p = paper_problem();
  p->robot_limits.model = model;
  p->robot_limits.max_accel = 2.5;
  p->robot_limits.max_angular_accel = 3.2;
  p->robot_limits.max_wheel_accel = 2.5;
  p->robot_limits.max_wheel_speed = 0.3;
  return p;
}

/// A rate model's robot limits on a snapshot (RobotState's share of them).
inline void set_rate_model_robot(Snapshot& s, Kinematics model) {
  s.robot.max_turn_rate = model == Kinematics::diff_drive ? 2 * 0.3 / 0.16 : 1.9;
  s.robot.min_speed = model == Kinematics::diff_drive ? -0.3 : -0.1;
}

/// The robot at `robot` with `heading` (rad), at rest, and no obstacles.
inline Snapshot snapshot_at(const ProblemSpec& problem, const Vec2& robot, double heading) {
  Snapshot s;
  s.problem = &problem;
  s.robot.position = robot;
  s.robot.heading = heading;
  return s;
}

/// The robot at the paper's start: (1, 1), heading pi/8, at rest.
inline Snapshot start_snapshot(const ProblemSpec& problem) {
  return snapshot_at(problem, Vec2(1, 1), kPi / 8);
}

/// An obstacle with the next free id; radius in m, max speed in m/s.
inline void add_obstacle(Snapshot& s, const Vec2& p, double radius = 0.2, double max_speed = 0.2) {
  ObstacleView o;
  o.id = static_cast<int>(s.obstacles.size());
  o.position = p;
  o.radius = radius;
  o.max_speed = max_speed;
  s.obstacles.push_back(o);
}

/// A random snapshot: robot anywhere in the map (disc inside), random heading
/// and speed, `count` obstacles anywhere (overlaps with the robot allowed).
inline Snapshot random_snapshot(const ProblemSpec& problem, Rng& rng, int count) {
  Snapshot s = start_snapshot(problem);
  s.step = static_cast<int>(rng.below(200));
  s.robot.position = Vec2(rng.uniform(0.3, 9.7), rng.uniform(0.3, 9.7));
  s.robot.heading = rng.uniform(-kPi, kPi);
  s.robot.speed = rng.uniform(s.robot.min_speed, s.robot.max_speed);
  for (int i = 0; i < count; ++i) add_obstacle(s, Vec2(rng.uniform(0, 10), rng.uniform(0, 10)));
  return s;
}

/// A random robot pose in the map with 0..40 obstacles anywhere and 0..3
/// within 0.4-1.2 m of the robot's centre, where VO constraints bind.
inline Snapshot random_snapshot_with_close_obstacles(const ProblemSpec& problem, Rng& rng) {
  Snapshot s = snapshot_at(problem, {rng.uniform(0.3, 9.7), rng.uniform(0.3, 9.7)},
                           rng.uniform(-kPi, kPi));
  const int far = static_cast<int>(rng.below(41));
  for (int i = 0; i < far; ++i) add_obstacle(s, {rng.uniform(0, 10), rng.uniform(0, 10)});
  const int near = static_cast<int>(rng.below(4));
  for (int i = 0; i < near; ++i)
    add_obstacle(s, s.robot.position + rng.uniform(0.4, 1.2) * unit(rng.uniform(-kPi, kPi)));
  return s;
}

/// A robot at (5, 5) ringed by `n` obstacles whose surfaces are `gap` m from
/// the robot's: no move of more than about `gap` is free.
inline Snapshot boxed_in_snapshot(const ProblemSpec& problem, double gap, int n = 12) {
  Snapshot s = start_snapshot(problem);
  s.robot.position = Vec2(5, 5);
  for (int i = 0; i < n; ++i)
    add_obstacle(s, s.robot.position + (s.robot.radius + 0.2 + gap) * unit(kTwoPi * i / n));
  return s;
}

/// The action is finite, within the robot's speed limits and turn window.
inline void expect_valid_action(const Snapshot& s, const Action& a) {
  ASSERT_TRUE(std::isfinite(a.speed));
  ASSERT_TRUE(std::isfinite(a.heading));
  EXPECT_GE(a.speed, s.robot.min_speed - 1e-12);
  EXPECT_LE(a.speed, s.robot.max_speed + 1e-12);
  EXPECT_GT(a.heading, -kPi);
  EXPECT_LE(a.heading, kPi);
  EXPECT_LE(std::abs(angle_diff(a.heading, s.robot.heading)), s.max_turn() + 1e-9);
}

/// Bit-for-bit the same action.
inline void expect_same_action(const Action& a, const Action& b) {
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.heading, b.heading);
}

/// Builds `name` with `assignments` ("k=v") over its defaults.
inline std::unique_ptr<Planner> make(const std::string& name,
                                     const std::vector<std::string>& assignments = {}) {
  Params p = default_params(name);
  for (const auto& a : assignments) p.set_assignment(a);
  return make_planner(name, p);
}

/// Valid actions on the degenerate snapshots: no obstacles, on the goal,
/// boxed in, and already overlapping an obstacle (reset before each).
inline void expect_valid_on_degenerate_snapshots(Planner& planner) {
  const auto problem = paper_problem();
  Rng rng(3);
  const Snapshot empty = start_snapshot(*problem);
  Snapshot at_goal = empty;
  at_goal.robot.position = problem->goal;
  const Snapshot boxed = boxed_in_snapshot(*problem, 0.02);
  Snapshot overlapping = boxed;
  add_obstacle(overlapping, boxed.robot.position + Vec2(0.3, 0.0));
  Snapshot on_top = boxed;
  add_obstacle(on_top, boxed.robot.position);  // centre on the robot's centre
  const std::vector<const Snapshot*> cases = {&empty, &at_goal, &boxed, &overlapping, &on_top};
  for (const Snapshot* s : cases) {
    planner.reset();
    SCOPED_TRACE(s->obstacles.size());
    expect_valid_action(*s, planner.plan(*s, rng).action);
  }
}

/// For `count` random 40-obstacle snapshots: two fresh planners with the same
/// seed agree bit for bit, and so does the first after reset(); `check` sees
/// the reset planner's result.
inline void expect_same_action_for_same_seed(
    const std::function<std::unique_ptr<Planner>()>& make_one, int count, std::uint64_t seed,
    const std::function<void(const PlanResult&)>& check = {}) {
  const auto problem = paper_problem();
  Rng world(seed);
  for (int i = 0; i < count; ++i) {
    const Snapshot s = random_snapshot(*problem, world, 40);
    auto a = make_one();
    auto b = make_one();
    Rng ra(derive_seed(seed, "planner", i)), rb(derive_seed(seed, "planner", i));
    const Action x = a->plan(s, ra).action;
    expect_same_action(x, b->plan(s, rb).action);
    a->reset();
    Rng rc(derive_seed(seed, "planner", i));
    const PlanResult z = a->plan(s, rc);
    expect_same_action(x, z.action);
    if (check) check(z);
  }
}

}  // namespace vomcts::test
