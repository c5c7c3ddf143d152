#pragma once
// The Snapshot: everything a planner may know at one step (§1-§3), and nothing
// else. Obstacle velocities are absent by design: the paper's planners know
// only positions, radii and maximum speeds.
#include <cstdint>
#include <vector>

#include "core/action.hpp"
#include "core/geometry.hpp"
#include "core/kinematics.hpp"
#include "core/reward.hpp"

namespace vomcts {

/// The robot as the planner sees it.
struct RobotState {
  Vec2 position = Vec2::Zero();  ///< m
  double heading = 0.0;          ///< rad, (-pi, pi]
  double speed = 0.0;            ///< m/s, the speed of the last action (unicycle, diff_drive: v)
  double turn_rate = 0.0;        ///< rad/s, omega of the last action (0 under heading_jump)
  double radius = 0.3;           ///< m
  double max_speed = 0.3;        ///< m/s, forward limit
  double min_speed = -0.1;       ///< m/s, backward limit (<= 0)
  double max_turn_rate = 1.9;    ///< rad/s (omega_max); the turn window is +-max_turn_rate t_s
  // diff_drive: the three limits above are derived from RobotLimits' wheel limits.
};

/// An obstacle as the planner sees it: no velocity.
struct ObstacleView {
  int id = 0;                    ///< stable over the episode
  Vec2 position = Vec2::Zero();  ///< m
  double radius = 0.2;           ///< m
  double max_speed = 0.2;        ///< m/s, an upper bound on its speed
};

/// The static part of the problem: the same at every step of an episode.
struct ProblemSpec {
  Bounds map;                     ///< m
  std::vector<Segment> walls;     ///< every wall, the 4 borders first
  Vec2 goal = Vec2(9.0, 9.0);     ///< m
  double dt = 1.0;                ///< t_s, s per macro-step
  int max_steps = 1000;           ///< episode limit
  RewardSpec reward;
  ActionSpaceSpec action_space;
  RobotLimits robot_limits;       ///< the kinematic model and its limits beyond RobotState's

  /// d_max of §1: reward.distance_scale, or the map diagonal when that is 0.
  double distance_scale() const {
    return reward.distance_scale > 0.0 ? reward.distance_scale : map.diagonal();
  }
};

/// One step's view of the world. Planners get it by const reference.
struct Snapshot {
  const ProblemSpec* problem = nullptr;  ///< never null in a snapshot handed to a planner
  int step = 0;                          ///< macro-step index, from 0
  /// The episode's seed (`vomcts run --seed`): what names the episode, for a
  /// planner that derives streams of its own or reports it (Python planners).
  std::uint64_t episode_seed = 0;
  RobotState robot;
  std::vector<ObstacleView> obstacles;   ///< the obstacles present now

  const ProblemSpec& spec() const { return *problem; }
  double max_turn() const { return robot.max_turn_rate * problem->dt; }
};

}  // namespace vomcts
