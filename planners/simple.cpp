#include "planners/simple.hpp"

#include <algorithm>

#include "core/kinematics.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {

namespace {

class StraightPlanner final : public Planner {
 public:
  explicit StraightPlanner(const Params& p) : slow_down_(p.boolean("slow_down")) {}
  const std::string& name() const override { return name_; }
  bool supports(Kinematics) const override { return true; }
  PlanResult plan(const Snapshot& s, Rng&) override {
    const Vec2 to_goal = s.spec().goal - s.robot.position;
    const double wanted = std::atan2(to_goal.y(), to_goal.x());
    PlanResult r;
    if (s.spec().robot_limits.model == Kinematics::heading_jump) {
      const double turn = std::clamp(angle_diff(wanted, s.robot.heading), -s.max_turn(), s.max_turn());
      r.action.heading = wrap_angle(s.robot.heading + turn);
      r.action.speed = s.robot.max_speed;
      // Arriving: do not overshoot the goal when it is nearer than one full step.
      if (slow_down_) r.action.speed = std::min(r.action.speed, to_goal.norm() / s.spec().dt);
      r.stats.scalars.set(plan_stat::heading_error, angle_diff(wanted, r.action.heading));
      return r;
    }
    // A rate model: turn towards the goal as fast as the window allows, full
    // speed (capped as above), both within the reachable window.
    const double dt = s.spec().dt;
    const double error = angle_diff(wanted, s.robot.heading);
    BodyRate rate{s.robot.max_speed, error / dt};
    if (slow_down_) rate.v = std::min(rate.v, to_goal.norm() / dt);
    r.action = feasible_command(rate, s.robot, s.spec().robot_limits, dt);
    r.stats.scalars.set(plan_stat::heading_error, error);
    return r;
  }

 private:
  std::string name_ = "straight";
  bool slow_down_;
};

class StopPlanner final : public Planner {
 public:
  const std::string& name() const override { return name_; }
  bool supports(Kinematics) const override { return true; }
  /// heading_jump: speed 0, the current heading; a rate model: as near to
  /// standing still as the acceleration limits allow.
  PlanResult plan(const Snapshot& s, Rng&) override {
    return {braking_primitive(s.robot, s.spec().robot_limits, s.spec().dt), {}};
  }

 private:
  std::string name_ = "stop";
};

}  // namespace

void append_simple_planners(std::vector<PlannerInfo>& out) {
  out.push_back({"straight", "head for the goal at full speed, within the turn window",
                 {ParamSpec::boolean("slow_down", true,
                                     "cap the speed so the last step ends on the goal")},
                 [](const Params& p) { return std::make_unique<StraightPlanner>(p); }});
  out.push_back({"stop", "stand still (speed 0, keep the heading)", {},
                 [](const Params&) { return std::make_unique<StopPlanner>(); }});
}

}  // namespace vomcts
