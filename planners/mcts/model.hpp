#pragma once
// The search planners' model of the world (REFERENCE.md §4): the robot moves
// as in §3, obstacles within a range of the robot stand still at their
// observed positions, walls are always there; reward and termination as in §1
// (core/reward.hpp). Built once per planning call into flat arrays so that a
// simulated step is a tight loop with no allocation and no virtual call.
#include <vector>

#include "core/action.hpp"
#include "core/geometry.hpp"
#include "core/reward.hpp"
#include "core/snapshot.hpp"

namespace vomcts {

/// What one simulated step did.
struct StepOutcome {
  double reward = 0.0;
  bool terminal = false;  ///< goal, collision or out of bounds
};

class PlanningModel {
 public:
  /// Loads the problem and the obstacles within `obstacle_range` (m, centre to
  /// centre) of the snapshot's robot.
  void build(const Snapshot& snapshot, double obstacle_range);

  /// Applies `action` for one step to (position, heading), §3: the robot turns
  /// to the action's heading and moves speed t_s along it. The reward follows
  /// §1, checked in its order: goal, collision (centre distance <= r_R + r_i,
  /// or the robot disc touching an interior wall), out of bounds.
  StepOutcome step(Vec2& position, double& heading, const Action& action) const {
    heading = action.heading;
    const double s = action.speed * dt_;
    position.x() += s * std::cos(action.heading);
    position.y() += s * std::sin(action.heading);
    const double gx = position.x() - goal_.x();
    const double gy = position.y() - goal_.y();
    const double goal_d2 = gx * gx + gy * gy;
    if (goal_d2 <= goal_tolerance2_) return {reward_.goal_reward, true};
    if (collides(position)) return {reward_.collision_reward, true};
    if (!map_.contains_disc(position, robot_radius_)) return {reward_.out_of_bounds_reward, true};
    return {-std::sqrt(goal_d2) / distance_scale_, false};
  }

  /// True when the robot at `position` overlaps a modelled obstacle or interior wall.
  bool collides(const Vec2& position) const {
    const double px = position.x();
    const double py = position.y();
    bool hit = false;
    const std::size_t n = x_.size();
    // Branch-free so the compiler can vectorise the common no-hit case.
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = x_[i] - px;
      const double dy = y_[i] - py;
      hit |= dx * dx + dy * dy <= hit2_[i];
    }
    if (hit) return true;
    for (const Segment& w : interior_walls_)
      if (distance_to_segment(w, position) <= robot_radius_) return true;
    return false;
  }

  const Vec2& goal() const { return goal_; }
  double dt() const { return dt_; }
  std::size_t obstacle_count() const { return x_.size(); }

 private:
  std::vector<double> x_, y_;  ///< m, obstacle centres
  std::vector<double> hit2_;   ///< m^2, (r_R + r_i)^2
  std::vector<Segment> interior_walls_;  ///< walls not on the map border (the bounds check covers those)
  Bounds map_;
  Vec2 goal_ = Vec2::Zero();
  RewardSpec reward_;
  double dt_ = 1.0;
  double robot_radius_ = 0.3;
  double goal_tolerance2_ = 0.09;
  double distance_scale_ = 1.0;
};

}  // namespace vomcts
