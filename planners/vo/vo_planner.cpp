#include "planners/vo/vo_planner.hpp"

#include <cmath>

#include "planners/vo/escape.hpp"
#include "planners/vo/vo_sampler.hpp"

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

  PlanResult plan(const Snapshot& snapshot, Rng& rng) override {
    vo_.reset(snapshot, settings_);
    const RobotState& robot = snapshot.robot;
    vo_.compute(robot.position, robot.heading, headings_);
    const Vec2 to_goal = snapshot.spec().goal - robot.position;
    const double goal_direction = std::atan2(to_goal.y(), to_goal.x());
    PlanResult r;
    r.action = sample_vo_action(headings_, goal_direction, sampler_, rng);
    r.stats.safe_forward = headings_.forward;
    r.stats.safe_backward = headings_.backward;
    r.stats.vo_computed = true;
    r.stats.scalars["safe_forward_length"] = set_length(headings_.forward);
    r.stats.scalars["safe_backward_length"] = set_length(headings_.backward);
    add_fallback_stats(headings_, r.stats);
    return r;
  }

 private:
  std::string name_ = "vo_planner";
  VoSettings settings_;
  SamplerSettings sampler_;
  VelocityObstacles vo_;
  VoHeadings headings_;
};

}  // namespace

void append_vo_planners(std::vector<PlannerInfo>& out) {
  std::vector<ParamSpec> specs = vo_param_specs();
  specs.push_back(ParamSpec::real("half_width", 1.0, 0.0, kPi,
                                  "rad: headings are drawn within goal direction +- this"));
  specs.push_back(ParamSpec::integer("attempts", 20, 1, 100000,
                                     "goal-directed draws before falling back to any safe interval"));
  out.push_back({"vo_planner", "reactive VO: a safe heading towards the goal each step (no search)",
                 std::move(specs), [](const Params& p) { return std::make_unique<VoPlanner>(p); }});
}

}  // namespace vomcts
