#include "potential_field.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geometry.hpp"
#include "core/snapshot.hpp"

namespace example {

using vomcts::Vec2;

/// This planner's per-step statistics, declared once (the record's "scalars").
constexpr vomcts::StatKey kForceNorm{"force_norm"};
constexpr vomcts::StatKey kNearestClearance{"nearest_clearance"};

PotentialField::PotentialField(const vomcts::Params& p)
    : influence_(p.real("influence")), repulsion_(p.real("repulsion")), caution_(p.real("caution")) {}

vomcts::PlanResult PotentialField::plan(const vomcts::Snapshot& s, vomcts::Rng&) {
  const vomcts::RobotState& robot = s.robot;
  const Vec2 to_goal = s.spec().goal - robot.position;
  const double goal_distance = to_goal.norm();
  Vec2 force = goal_distance > 0.0 ? Vec2(to_goal / goal_distance) : Vec2::Zero();
  double nearest = influence_;  // clearance to the nearest repeller, m

  // Repulsion of the classic form (1/d - 1/d0) / d^2 along the away
  // direction, d the clearance between the robot's disc and the repeller.
  auto repel = [&](const Vec2& away, double distance, double clearance) {
    if (distance <= 0.0 || clearance >= influence_) return;
    const double d = std::max(clearance, 0.05);
    force += repulsion_ * (1.0 / d - 1.0 / influence_) / (d * d) * (away / distance);
    nearest = std::min(nearest, clearance);
  };
  for (const vomcts::ObstacleView& o : s.obstacles) {
    const Vec2 away = robot.position - o.position;
    repel(away, away.norm(), away.norm() - o.radius - robot.radius);
  }
  for (const vomcts::Segment& w : s.spec().walls) {
    const Vec2 away = robot.position - vomcts::closest_point(w, robot.position);
    repel(away, away.norm(), away.norm() - robot.radius);
  }

  // Head along the force, within the turn window; slow down when the heading
  // is far off the force or a repeller is close.
  const double wanted = std::atan2(force.y(), force.x());
  const double turn = std::clamp(vomcts::angle_diff(wanted, robot.heading), -s.max_turn(), s.max_turn());
  vomcts::PlanResult r;
  r.action.heading = vomcts::wrap_angle(robot.heading + turn);
  const double alignment = std::max(0.0, std::cos(vomcts::angle_diff(wanted, r.action.heading)));
  const double proximity = std::clamp(nearest / (caution_ * influence_), 0.0, 1.0);
  r.action.speed = robot.max_speed * alignment * proximity;
  // Do not overshoot the goal on the last step.
  r.action.speed = std::min(r.action.speed, goal_distance / s.spec().dt);
  r.stats.scalars.set(kForceNorm, force.norm());
  r.stats.scalars.set(kNearestClearance, nearest);
  return r;
}

vomcts::PlannerInfo potential_field_info() {
  using vomcts::ParamSpec;
  vomcts::PlannerInfo info;
  info.name = "potential_field";
  info.doc = "example plugin: goal attraction plus obstacle and wall repulsion (Khatib 1986)";
  info.params = {
      ParamSpec::real("influence", 1.5, 0.1, 10.0, "m, clearance beyond which nothing repels"),
      ParamSpec::real("repulsion", 0.05, 0.0, 10.0, "repulsion gain (attraction is a unit vector)"),
      ParamSpec::real("caution", 0.5, 0.01, 1.0,
                      "full speed only beyond caution * influence of clearance"),
  };
  info.make = [](const vomcts::Params& p) { return std::make_unique<PotentialField>(p); };
  return info;
}

}  // namespace example
