// The world owns what the robot can do (issue 13): each model's limits are
// enforced step by step (clamped, or refused under strict_limits), unicycle
// and diff_drive move on exact arcs whose contacts Box2D finds along the arc.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.hpp"
#include "planners/registry.hpp"
#include "sim/episode.hpp"
#include "sim/world.hpp"

namespace vomcts {
namespace {

/// Returns whatever the test asks for, given the snapshot.
class AskingPlanner final : public Planner {
 public:
  explicit AskingPlanner(std::function<Action(const Snapshot&)> ask) : ask_(std::move(ask)) {}
  const std::string& name() const override { return name_; }
  bool supports(Kinematics) const override { return true; }
  PlanResult plan(const Snapshot& s, Rng&) override { return {ask_(s), {}}; }

 private:
  std::function<Action(const Snapshot&)> ask_;
  std::string name_ = "asking";
};

std::string open_field(const std::string& robot_extra, const std::string& episode_extra = "") {
  return "robot: {start: [5.0, 5.0], heading: 0.0, goal: [9.5, 9.5]" + robot_extra +
         "}\nepisode: {max_steps: 12" + episode_extra + "}\n";
}

EpisodeRecord run(const std::string& yaml, std::function<Action(const Snapshot&)> ask) {
  AskingPlanner p(std::move(ask));
  return run_episode(parse_scenario(yaml, "robots.yaml"), p, RunOptions{});
}

TEST(RobotModels, HeadingJumpTurnIsClampedEveryStep) {
  const EpisodeRecord r =
      run(open_field(""), [](const Snapshot& s) { return Action{0.1, wrap_angle(s.robot.heading + kPi)}; });
  ASSERT_EQ(r.steps.size(), 12u);
  double previous = r.initial_robot.heading;
  for (const StepRecord& st : r.steps) {
    EXPECT_NEAR(std::abs(angle_diff(st.robot.heading, previous)), 1.9, 1e-12);
    ASSERT_TRUE(st.requested);
    EXPECT_NEAR(std::abs(angle_diff(st.requested->heading, previous)), kPi, 1e-12);
    ASSERT_EQ(st.warnings.size(), 1u);
    EXPECT_NE(st.warnings[0].find("command clamped to the robot's limits: turn"), std::string::npos)
        << st.warnings[0];
    previous = st.robot.heading;
  }
  EXPECT_EQ(r.summary.clamped_commands, 12);
  EXPECT_EQ(r.summary.warnings, 12);
  const EpisodeRecord back = record_from_json(nlohmann::json::parse(to_json(r).dump()));
  EXPECT_NEAR(back.steps[0].requested->heading, r.steps[0].requested->heading, 1e-15);
}

TEST(RobotModels, HeadingJumpStrictLimitsMakeItAnInvalidAction) {
  const EpisodeRecord r = run(open_field(", strict_limits: true"), [](const Snapshot& s) {
    return Action{0.1, wrap_angle(s.robot.heading + kPi)};
  });
  EXPECT_EQ(r.summary.outcome, Outcome::invalid_action);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].robot.position, r.initial_robot.position);
  EXPECT_NE(r.steps[0].warnings.at(0).find("strict_limits"), std::string::npos);
  // Within the limits, strict changes nothing.
  const EpisodeRecord ok = run(open_field(", strict_limits: true"),
                               [](const Snapshot& s) { return Action{0.3, s.robot.heading + 1.9}; });
  EXPECT_EQ(ok.summary.outcome, Outcome::timeout);
  EXPECT_EQ(ok.summary.warnings, 0);
}

const char* kUnicycle = ", kinematics: unicycle, max_accel: 0.5, max_angular_accel: 1.0";

TEST(RobotModels, UnicycleRatesAndAccelerationsAreClampedEveryStep) {
  const EpisodeRecord r = run(open_field(kUnicycle, ", dt: 0.25"),
                              [](const Snapshot&) { return Action::unicycle(5.0, -10.0); });
  ASSERT_EQ(r.steps.size(), 12u);
  double v = 0.0, w = 0.0;
  for (const StepRecord& st : r.steps) {
    v = std::min(v + 0.5 * 0.25, 0.3);
    w = std::max(w - 1.0 * 0.25, -1.9);
    EXPECT_EQ(st.action.model, Kinematics::unicycle);
    EXPECT_NEAR(st.action.speed, v, 1e-12);
    EXPECT_NEAR(st.action.turn_rate, w, 1e-12);
    EXPECT_NEAR(st.robot.speed, v, 1e-12);
    ASSERT_TRUE(st.requested);
    EXPECT_EQ(st.requested->turn_rate, -10.0);
  }
  EXPECT_EQ(r.summary.clamped_commands, 12);
  const EpisodeRecord back = record_from_json(nlohmann::json::parse(to_json(r).dump()));
  EXPECT_EQ(back.steps[3].action.model, Kinematics::unicycle);
  EXPECT_EQ(back.steps[3].action.turn_rate, r.steps[3].action.turn_rate);
  EXPECT_EQ(episode_hash(back), r.summary.hash);
}

TEST(RobotModels, UnicycleStrictLimitsRefuseAnAccelerationJump) {
  // 0 -> 0.3 m/s in 0.25 s needs 1.2 m/s^2; the limit is 0.5.
  const EpisodeRecord r = run(open_field(std::string(kUnicycle) + ", strict_limits: true", ", dt: 0.25"),
                              [](const Snapshot&) { return Action::unicycle(0.3, 0.0); });
  EXPECT_EQ(r.summary.outcome, Outcome::invalid_action);
  EXPECT_EQ(r.summary.steps, 1);
  EXPECT_NE(r.steps.at(0).warnings.at(0).find("v 0.3 m/s outside [-0.1, 0.125]"), std::string::npos)
      << r.steps.at(0).warnings.at(0);
}

TEST(RobotModels, AnotherModelsActionOrANaNIsAlwaysInvalid) {
  EpisodeRecord r = run(open_field(kUnicycle), [](const Snapshot&) { return Action{0.1, 0.0}; });
  EXPECT_EQ(r.summary.outcome, Outcome::invalid_action);
  EXPECT_NE(r.steps.at(0).warnings.at(0).find("a heading_jump action for a unicycle robot"),
            std::string::npos);
  r = run(open_field(", kinematics: diff_drive"),
          [](const Snapshot&) { return Action::wheels(0.1, std::nan("")); });
  EXPECT_EQ(r.summary.outcome, Outcome::invalid_action);
}

TEST(RobotModels, DiffDriveWheelLimitsAreClamped) {
  const EpisodeRecord r = run(open_field(", kinematics: diff_drive, wheel_base: 0.2, "
                                         "max_wheel_speed: 0.25, max_wheel_accel: 0.1"),
                              [](const Snapshot&) { return Action::wheels(1.0, 0.0); });
  double left = 0.0;
  for (const StepRecord& st : r.steps) {
    left = std::min(left + 0.1, 0.25);
    EXPECT_NEAR(st.action.wheel_left, left, 1e-12);
    EXPECT_NEAR(st.action.wheel_right, 0.0, 1e-12);
    EXPECT_NEAR(st.robot.speed, 0.5 * left, 1e-12);
  }
}

TEST(RobotModels, UnicycleStepEndsOnTheClosedFormArc) {
  const Scenario s = parse_scenario(open_field(", kinematics: unicycle"), "arc.yaml");
  World w(s, 1);
  Vec2 p = s.robot.start;
  double h = s.robot.heading;
  for (int k = 0; k < 5; ++k) {
    const double v = 0.3, omega = 1.2 - 0.5 * k;
    const Vec2 closed = p + (v / omega) * Vec2(std::sin(h + omega) - std::sin(h),
                                               std::cos(h) - std::cos(h + omega));
    w.step(Action::unicycle(v, omega));
    EXPECT_NEAR(w.robot().position.x(), closed.x(), 1e-12);
    EXPECT_NEAR(w.robot().position.y(), closed.y(), 1e-12);
    h = wrap_angle(h + omega);
    EXPECT_NEAR(angle_diff(w.robot().heading, h), 0.0, 1e-12);
    p = closed;
  }
}

TEST(RobotModels, ContactOnTheArcThatTheChordWouldMissIsFound) {
  // v = 1 m/s, omega = pi rad/s for 1 s: a half circle of radius 1/pi from
  // (2, 5) to (2, 5 + 2/pi), its apex at (2 + 1/pi, 5 + 1/pi). The obstacle
  // sits 0.3 m beyond the apex: the robot disc (0.25) touches its disc (0.1)
  // on the arc; the chord x = 2 passes 0.62 m from its centre.
  const double apex = 1.0 / kPi;
  const std::string obstacle = "obstacles: [{position: [" + std::to_string(2.0 + apex + 0.3) + ", " +
                               std::to_string(5.0 + apex) + "], radius: 0.1, behaviour: static}]\n";
  const std::string robot = "robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.5, 9.5], radius: 0.25, "
                            "max_speed: 1.0, max_turn_rate: 3.2";
  World arc(parse_scenario(robot + ", kinematics: unicycle}\n" + obstacle, "arc.yaml"), 1);
  const WorldStepResult on_arc = arc.step(Action::unicycle(1.0, kPi));
  ASSERT_EQ(on_arc.contacts.size(), 1u);
  EXPECT_EQ(on_arc.event, StepEvent::collision);
  EXPECT_TRUE(on_arc.contacts[0].missed_by_step_end);
  EXPECT_NEAR(on_arc.contacts[0].time, 0.5, 0.2);  // around the apex
  EXPECT_NEAR(arc.robot().position.y(), 5.0 + 2.0 * apex, 1e-12);
  // The same step end reached along the chord touches nothing.
  World chord(parse_scenario(robot + "}\n" + obstacle, "chord.yaml"), 1);
  const WorldStepResult straight = chord.step(Action{2.0 * apex, kPi / 2});
  EXPECT_TRUE(straight.contacts.empty());
  EXPECT_EQ(straight.event, StepEvent::none);
}

TEST(RobotModels, APlannerOfAnotherModelIsRefusedAtStartNamingWhatItSupports) {
  const Scenario s = parse_scenario(open_field(kUnicycle), "uni.yaml");
  // nmpc_reference is the authors' formulation for the paper's robot only.
  auto nmpc = make_planner("nmpc_reference", default_params("nmpc_reference"));
  try {
    run_episode(s, *nmpc, RunOptions{});
    FAIL() << "nmpc_reference ran on a unicycle";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not support robot.kinematics unicycle"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("supports: heading_jump"), std::string::npos) << e.what();
  }
}

TEST(RobotModels, ScenarioRejectsLimitsOfAnotherModel) {
  try {
    parse_scenario("robot: {max_accel: 1.0}\n", "bad.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robot.max_accel: only for robot.kinematics unicycle"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_scenario("robot: {kinematics: diff_drive, max_speed: 1}\n", "bad.yaml"), Error);
  EXPECT_THROW(parse_scenario("robot: {kinematics: bicycle}\n", "bad.yaml"), Error);
  const Scenario d = parse_scenario("robot: {kinematics: diff_drive, wheel_base: 0.2, max_wheel_speed: 0.3}\n",
                                    "dd.yaml");
  EXPECT_EQ(d.robot.limits.model, Kinematics::diff_drive);
  EXPECT_DOUBLE_EQ(d.robot.max_turn_rate, 3.0);
  EXPECT_DOUBLE_EQ(d.robot.min_speed, -0.3);
}

}  // namespace
}  // namespace vomcts
