#pragma once
// Hand-built episode records for the render tests and benchmark: no World, no
// planner, just the record types, with known positions to probe pixels at.
#include <cmath>

#include "sim/record.hpp"

namespace vomcts::render::testing {

/// The paper's world: [0, 10]^2 with its 4 border walls, goal (9, 9).
inline WorldInfo paper_world() {
  WorldInfo w;
  w.map = Bounds{Vec2(0, 0), Vec2(10, 10)};
  w.walls = {{Vec2(0, 0), Vec2(10, 0)},
             {Vec2(10, 0), Vec2(10, 10)},
             {Vec2(10, 10), Vec2(0, 10)},
             {Vec2(0, 10), Vec2(0, 0)}};
  w.goal = Vec2(9, 9);
  return w;
}

/// A zero-step record: the robot and obstacles given, nothing else.
inline EpisodeRecord still_record(const RobotPose& robot, std::vector<ObstacleState> obstacles) {
  EpisodeRecord r;
  r.version = "test";
  r.planner = "hand";
  r.world = paper_world();
  r.initial_robot = robot;
  r.initial_obstacles = std::move(obstacles);
  return r;
}

/// Where obstacle `i` of moving_record is after `k` steps: on a circle of
/// 0.4 m about a point of its own.
inline Vec2 hand_obstacle_position(int i, int k) {
  const double a = 0.3 * k + i;
  return {1.5 + 0.8 * (i % 10) + 0.2 * (i / 10) + 0.4 * std::cos(a),
          5.0 + 3.0 * std::sin(i) + 0.4 * std::sin(a)};
}

/// An episode of `steps` steps: the robot drives from (1, 1) towards the goal
/// at 0.1 m/s, `obstacles` obstacles drift on circles, obstacle 3 is removed
/// after step 5, every step carries VO intervals and 12 root actions, and
/// step 7 has a contact with obstacle 4.
inline EpisodeRecord moving_record(int steps, int obstacles = 10) {
  EpisodeRecord r;
  r.version = "test";
  r.scenario_file = "hand-built";
  r.seed = 7;
  r.planner = "hand";
  r.planner_params = {{"simulations", "50"}};
  r.world = paper_world();
  const auto obstacles_at = [obstacles](int k) {
    std::vector<ObstacleState> obs;
    for (int i = 0; i < obstacles; ++i) {
      if (i == 3 && k > 5) continue;  // removed
      obs.push_back({i, hand_obstacle_position(i, k), 0.2, 0.2, std::nullopt});
    }
    return obs;
  };
  const Vec2 dir = (r.world.goal - Vec2(1, 1)).normalized();
  const double heading = std::atan2(dir.y(), dir.x());
  r.initial_robot = {Vec2(1, 1), heading, 0.0};
  r.initial_obstacles = obstacles_at(0);
  double discounted = 0.0, undiscounted = 0.0, g = 1.0;
  for (int k = 0; k < steps; ++k) {
    StepRecord s;
    s.step = k;
    s.time = k * 1.0;
    s.action = {0.1, heading};
    s.robot = {Vec2(1, 1) + 0.1 * (k + 1) * dir, heading, 0.1};
    s.obstacles = obstacles_at(k + 1);
    s.reward = -(r.world.goal - s.robot.position).norm() / (10 * std::sqrt(2.0));
    s.planning_time = 0.001;
    s.stats.scalars.set(StatKey{"depth"}, 1.0);
    s.stats.vo_computed = true;
    s.stats.safe_forward = {{heading - 1.0, heading + 0.4}};
    // Action headings safe at the backward speed (the robot then moves along heading + pi).
    s.stats.safe_backward = {{heading - 0.5, heading + 0.5}};
    for (int j = 0; j < 12; ++j) {
      const double h = wrap_angle(heading - 1.9 + j * 3.8 / 11.0);
      const double v = j % 3 == 0 ? 0.0 : (j % 3 == 1 ? 0.3 : -0.1);
      s.stats.root_actions.push_back({{v, h}, -1.0 + 0.1 * j, 4 + j});
    }
    if (k == 7) {
      ContactEvent c;
      c.step = k;
      c.substep = 3;
      c.time = k + 0.15;
      c.kind = BodyKind::obstacle;
      c.body_id = 4;
      c.point = s.obstacles[3].position + Vec2(-0.2, 0.0);  // on its left edge
      c.normal = Vec2(1, 0);
      s.contacts.push_back(c);
    }
    discounted += g * s.reward;
    undiscounted += s.reward;
    g *= 0.7;
    r.steps.push_back(std::move(s));
  }
  r.summary.outcome = Outcome::timeout;
  r.summary.steps = steps;
  r.summary.discounted_return = discounted;
  r.summary.undiscounted_return = undiscounted;
  r.summary.hash = episode_hash(r);
  return r;
}

}  // namespace vomcts::render::testing
