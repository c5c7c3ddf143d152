#include "planners/vo/vo_planner.hpp"

#include <cmath>

#include "planners/vo/escape.hpp"
#include "planners/vo/primitive_vo.hpp"
#include "planners/vo/vo_sampler.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {

namespace {

class VoPlanner final : public Planner {
 public:
  explicit VoPlanner(const Params& p) {
    settings_ = vo_settings_from(p);
    sampler_.epsilon = 0.0;
    sampler_.half_width = p.real("half_width");
    sampler_.attempts = static_cast<int>(p.integer("attempts"));
  }
  const std::string& name() const override { return name_; }

  bool supports(Kinematics) const override { return true; }

  PlanResult plan(const Snapshot& snapshot, Rng& rng) override {
    vo_.reset(snapshot, settings_);
    const RobotState& robot = snapshot.robot;
    if (snapshot.spec().robot_limits.model != Kinematics::heading_jump) return plan_rates(snapshot, rng);
    vo_.compute(robot.position, robot.heading, headings_);
    const Vec2 to_goal = snapshot.spec().goal - robot.position;
    const double goal_direction = std::atan2(to_goal.y(), to_goal.x());
    PlanResult r;
    r.action = sample_vo_action(headings_, goal_direction, sampler_, rng);
    r.stats.safe_forward = headings_.forward;
    r.stats.safe_backward = headings_.backward;
    r.stats.vo_computed = true;
    r.stats.scalars.set(plan_stat::safe_forward_length, set_length(headings_.forward));
    r.stats.scalars.set(plan_stat::safe_backward_length, set_length(headings_.backward));
    add_fallback_stats(headings_, r.stats);
    return r;
  }

 private:
  /// A rate model: the reachable primitives whose arcs VO proves safe, the
  /// one furthest along goal direction +- half_width; none safe: brake.
  PlanResult plan_rates(const Snapshot& snapshot, Rng& rng) {
    const RobotState& robot = snapshot.robot;
    const ProblemSpec& spec = snapshot.spec();
    const ActionSpaceSpec& as = spec.action_space;
    build_primitives(robot, spec.robot_limits, spec.dt, as.primitive_speeds, as.primitive_turn_rates,
                     as.primitive_wheel_speeds, primitives_);
    safe_.clear();
    primitive_vo_.filter(vo_.world(), robot.position, robot.heading, spec.robot_limits, spec.dt,
                         primitives_, safe_);
    PlanResult r;
    r.stats.scalars.set(plan_stat::safe_primitives, static_cast<double>(safe_.size()));
    if (safe_.empty()) {
      r.action = braking_primitive(robot, spec.robot_limits, spec.dt);
      return r;
    }
    const Vec2 to_goal = spec.goal - robot.position;
    r.action = sample_safe_primitive(safe_, robot.position, robot.heading, spec.robot_limits, spec.dt,
                                     std::atan2(to_goal.y(), to_goal.x()), sampler_, rng);
    return r;
  }

  std::vector<Action> primitives_, safe_;
  PrimitiveVo primitive_vo_;
  std::string name_ = "vo_planner";
  VoSettings settings_;
  SamplerSettings sampler_;
  VelocityObstacles vo_;
  VoHeadings headings_;
};

}  // namespace

void append_vo_planners(std::vector<PlannerInfo>& out) {
  const SamplerSettings d;  // the defaults, stated once in vo_sampler.hpp
  std::vector<ParamSpec> specs = vo_param_specs();
  specs.push_back(ParamSpec::real("half_width", d.half_width, 0.0, kPi,
                                  "rad: headings are drawn within goal direction +- this"));
  specs.push_back(ParamSpec::integer("attempts", d.attempts, 1, 100000,
                                     "goal-directed draws before falling back to any safe interval"));
  out.push_back({"vo_planner", "reactive VO: a safe heading towards the goal each step (no search)",
                 std::move(specs), [](const Params& p) { return std::make_unique<VoPlanner>(p); }});
}

}  // namespace vomcts
