#pragma once
// Hand-made problems and snapshots for planner tests (no sim needed).
#include <memory>
#include <vector>

#include "core/rng.hpp"
#include "core/snapshot.hpp"

namespace vomcts::testing_support {

/// The paper's problem: 10x10 map, border walls, goal (9, 9), code action set.
inline std::unique_ptr<ProblemSpec> paper_problem() {
  auto p = std::make_unique<ProblemSpec>();
  p->walls = {{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}, {{10, 10}, {0, 10}}, {{0, 10}, {0, 0}}};
  return p;
}

inline Snapshot snapshot_at(const ProblemSpec& problem, const Vec2& robot, double heading) {
  Snapshot s;
  s.problem = &problem;
  s.robot.position = robot;
  s.robot.heading = heading;
  return s;
}

inline void add_obstacle(Snapshot& s, const Vec2& p, double max_speed = 0.2) {
  ObstacleView o;
  o.id = static_cast<int>(s.obstacles.size());
  o.position = p;
  o.max_speed = max_speed;
  s.obstacles.push_back(o);
}

/// Random robot pose in the map and 0..40 obstacles, some of them close.
inline Snapshot random_snapshot(const ProblemSpec& problem, Rng& rng) {
  Snapshot s = snapshot_at(problem, {rng.uniform(0.3, 9.7), rng.uniform(0.3, 9.7)},
                           rng.uniform(-kPi, kPi));
  const int far = static_cast<int>(rng.below(41));
  for (int i = 0; i < far; ++i) add_obstacle(s, {rng.uniform(0, 10), rng.uniform(0, 10)});
  const int near = static_cast<int>(rng.below(4));
  for (int i = 0; i < near; ++i)
    add_obstacle(s, s.robot.position + rng.uniform(0.4, 1.2) * unit(rng.uniform(-kPi, kPi)));
  return s;
}

}  // namespace vomcts::testing_support
