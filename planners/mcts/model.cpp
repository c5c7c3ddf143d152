#include "planners/mcts/model.hpp"

namespace vomcts {

bool on_map_border(const Segment& w, const Bounds& map) {
  const auto same = [](double a, double b, double c) { return a == c && b == c; };
  return same(w.a.x(), w.b.x(), map.min.x()) || same(w.a.x(), w.b.x(), map.max.x()) ||
         same(w.a.y(), w.b.y(), map.min.y()) || same(w.a.y(), w.b.y(), map.max.y());
}

void PlanningModel::build(const Snapshot& snapshot, double obstacle_range, double growth,
                          int max_step) {
  const ProblemSpec& spec = snapshot.spec();
  const RobotState& robot = snapshot.robot;
  x_.clear();
  y_.clear();
  hit2_.clear();
  const double range2 = obstacle_range * obstacle_range;
  std::vector<const ObstacleView*>& kept = kept_scratch_;
  kept.clear();
  for (const ObstacleView& o : snapshot.obstacles) {
    if ((o.position - robot.position).squaredNorm() > range2) continue;
    x_.push_back(o.position.x());
    y_.push_back(o.position.y());
    kept.push_back(&o);
  }
  // Level j's time: min(j t_s, growth); the last level is the first whose
  // j t_s reaches the cap (or the deepest step), all deeper steps share it.
  last_level_ = 0;
  while (growth > 0.0 && last_level_ < max_step && last_level_ * spec.dt < growth) ++last_level_;
  for (int j = 0; j <= last_level_; ++j) {
    const double t = std::min(j * spec.dt, growth);
    for (const ObstacleView* o : kept) {
      // Without growth t = 0 and this is (r_R + r_i)^2 exactly, the static model.
      const double hit = robot.radius + o->radius + o->max_speed * t;
      hit2_.push_back(hit * hit);
    }
  }
  interior_walls_.clear();
  for (const Segment& w : spec.walls)
    if (!on_map_border(w, spec.map)) interior_walls_.push_back(w);
  map_ = spec.map;
  limits_ = spec.robot_limits;
  goal_ = spec.goal;
  reward_ = spec.reward;
  dt_ = spec.dt;
  robot_radius_ = robot.radius;
  goal_tolerance2_ = spec.reward.goal_tolerance * spec.reward.goal_tolerance;
  distance_scale_ = spec.distance_scale();
}

}  // namespace vomcts
