#include "planners/mcts/model.hpp"

namespace vomcts {

namespace {
/// A wall lying along one side of the map: the bounds check stands for it.
bool on_border(const Segment& w, const Bounds& map) {
  const auto same = [](double a, double b, double c) { return a == c && b == c; };
  return same(w.a.x(), w.b.x(), map.min.x()) || same(w.a.x(), w.b.x(), map.max.x()) ||
         same(w.a.y(), w.b.y(), map.min.y()) || same(w.a.y(), w.b.y(), map.max.y());
}
}  // namespace

void PlanningModel::build(const Snapshot& snapshot, double obstacle_range) {
  const ProblemSpec& spec = snapshot.spec();
  const RobotState& robot = snapshot.robot;
  x_.clear();
  y_.clear();
  hit2_.clear();
  const double range2 = obstacle_range * obstacle_range;
  for (const ObstacleView& o : snapshot.obstacles) {
    if ((o.position - robot.position).squaredNorm() > range2) continue;
    x_.push_back(o.position.x());
    y_.push_back(o.position.y());
    const double hit = robot.radius + o.radius;
    hit2_.push_back(hit * hit);
  }
  interior_walls_.clear();
  for (const Segment& w : spec.walls)
    if (!on_border(w, spec.map)) interior_walls_.push_back(w);
  map_ = spec.map;
  goal_ = spec.goal;
  reward_ = spec.reward;
  dt_ = spec.dt;
  robot_radius_ = robot.radius;
  goal_tolerance2_ = spec.reward.goal_tolerance * spec.reward.goal_tolerance;
  distance_scale_ = spec.distance_scale();
}

}  // namespace vomcts
