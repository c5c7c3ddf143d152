#include "planners/simple.hpp"

#include <algorithm>

namespace vomcts {

namespace {

class StraightPlanner final : public Planner {
 public:
  explicit StraightPlanner(const Params& p) : slow_down_(p.boolean("slow_down")) {}
  const std::string& name() const override { return name_; }
  PlanResult plan(const Snapshot& s, Rng&) override {
    const Vec2 to_goal = s.spec().goal - s.robot.position;
    const double wanted = std::atan2(to_goal.y(), to_goal.x());
    const double turn = std::clamp(angle_diff(wanted, s.robot.heading), -s.max_turn(), s.max_turn());
    PlanResult r;
    r.action.heading = wrap_angle(s.robot.heading + turn);
    r.action.speed = s.robot.max_speed;
    // Arriving: do not overshoot the goal when it is nearer than one full step.
    if (slow_down_) r.action.speed = std::min(r.action.speed, to_goal.norm() / s.spec().dt);
    r.stats.scalars["heading_error"] = angle_diff(wanted, r.action.heading);
    return r;
  }

 private:
  std::string name_ = "straight";
  bool slow_down_;
};

class StopPlanner final : public Planner {
 public:
  const std::string& name() const override { return name_; }
  PlanResult plan(const Snapshot& s, Rng&) override { return {{0.0, s.robot.heading}, {}}; }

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
