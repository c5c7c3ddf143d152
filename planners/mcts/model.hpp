#pragma once
// The search planners' model of the world (REFERENCE.md §4): the robot moves
// as in §3, obstacles within a range of the robot stand still at their
// observed positions, walls are always there; reward and termination as in §1
// (core/reward.hpp). Built once per planning call into flat arrays so that a
// simulated step is a tight loop with no allocation and no virtual call.
//
// Optional growth (beyond the paper, off by default): at simulated step k an
// obstacle's collision disc is r_R + r_i + v_max,i min(k t_s, growth), the
// set it may have reached by then, capped. The squared radii are tabulated by
// level min(k, L) (L = the first k whose k t_s reaches the cap), so a step
// reads one row of the table and the loop stays the same.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/action.hpp"
#include "core/geometry.hpp"
#include "core/kinematics.hpp"
#include "core/reward.hpp"
#include "core/snapshot.hpp"

namespace vomcts {

/// A wall lying along one side of the map: the bounds check stands for it.
bool on_map_border(const Segment& wall, const Bounds& map);

/// What one simulated step did.
struct StepOutcome {
  double reward = 0.0;
  bool terminal = false;  ///< goal, collision or out of bounds
};

class PlanningModel {
 public:
  /// Loads the problem and the obstacles within `obstacle_range` (m, centre to
  /// centre) of the snapshot's robot. `growth` (s, >= 0): the cap on the time
  /// for which an obstacle's reach grows with the simulated step (0: static,
  /// the paper's model); `max_step`: the deepest step that will be simulated
  /// (bounds the table when the cap is beyond it).
  void build(const Snapshot& snapshot, double obstacle_range, double growth = 0.0,
             int max_step = 1);

  /// Applies `action` for one step to (position, heading), §3: the robot turns
  /// to the action's heading and moves speed t_s along it. The reward follows
  /// §1, checked in its order: goal, collision (centre distance <= r_R + r_i,
  /// grown for step `k` (1 = the first step from the snapshot) when growth is
  /// on, or the robot disc touching an interior wall), out of bounds.
  /// A unicycle or diff_drive action moves the robot along its exact arc
  /// (core/kinematics.hpp), as the world does.
  StepOutcome step(Vec2& position, double& heading, const Action& action, int k) const {
    if (action.model == Kinematics::heading_jump) {
      heading = action.heading;
      const double s = action.speed * dt_;
      position.x() += s * std::cos(action.heading);
      position.y() += s * std::sin(action.heading);
    } else {
      advance_on_arc(position, heading, body_rate(action, limits_), dt_);
    }
    const double gx = position.x() - goal_.x();
    const double gy = position.y() - goal_.y();
    const double goal_d2 = gx * gx + gy * gy;
    if (goal_d2 <= goal_tolerance2_) return {reward_.goal_reward, true};
    if (collides(position, k)) return {reward_.collision_reward, true};
    if (!map_.contains_disc(position, robot_radius_)) return {reward_.out_of_bounds_reward, true};
    return {-std::sqrt(goal_d2) / distance_scale_, false};
  }

  /// True when the robot at `position` overlaps a modelled obstacle (its disc
  /// at step `k`; k = 0: as observed) or an interior wall.
  bool collides(const Vec2& position, int k = 0) const {
    const double px = position.x();
    const double py = position.y();
    bool hit = false;
    const std::size_t n = x_.size();
    const double* hit2 = hit2_.data() + static_cast<std::size_t>(std::min(k, last_level_)) * n;
    // Branch-free so the compiler can vectorise the common no-hit case.
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = x_[i] - px;
      const double dy = y_[i] - py;
      hit |= dx * dx + dy * dy <= hit2[i];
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
  /// m^2, level-major: row j holds (r_R + r_i + v_max,i min(j t_s, growth))^2
  /// for j = 0..last_level_ (one row, the static radii, without growth)
  std::vector<double> hit2_;
  int last_level_ = 0;  ///< steps k >= this use its row
  std::vector<const ObstacleView*> kept_scratch_;  ///< build's, capacity kept between calls
  std::vector<Segment> interior_walls_;  ///< walls not on the map border (the bounds check covers those)
  Bounds map_;
  RobotLimits limits_;
  Vec2 goal_ = Vec2::Zero();
  RewardSpec reward_;
  double dt_ = 1.0;
  double robot_radius_ = 0.3;
  double goal_tolerance2_ = 0.09;
  double distance_scale_ = 1.0;
};

}  // namespace vomcts
