// Numerical guards of the episode loop: a NaN or infinity in a snapshot, an
// action or a planner's statistics is a counted warning and a stop, never a
// crash, a silent wrong step or a record that cannot be read back.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "sim/episode.hpp"
#include "sim/world.hpp"

namespace vomcts {
namespace {

/// The statistics of the spoiled test planner below.
constexpr StatKey kVisits{"visits"};
constexpr StatKey kQBest{"q_best"};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Heads +x at full speed and lets the test spoil its result.
class SpoiledPlanner final : public Planner {
 public:
  explicit SpoiledPlanner(std::function<void(PlanResult&)> spoil) : spoil_(std::move(spoil)) {}
  const std::string& name() const override { return name_; }
  PlanResult plan(const Snapshot& s, Rng&) override {
    ++calls;
    PlanResult r;
    r.action = {s.robot.max_speed, 0.0};
    r.stats.scalars.set(kVisits, 10.0);
    r.stats.vo_computed = true;
    r.stats.safe_forward = {{-0.5, 0.5}};
    r.stats.root_actions = {{{0.3, 0.0}, 1.5, 10}};
    spoil_(r);
    return r;
  }
  int calls = 0;

 private:
  std::function<void(PlanResult&)> spoil_;
  std::string name_ = "spoiled";
};

const char* kOpenField = "robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}\nepisode: {max_steps: 4}\n";

EpisodeRecord run_spoiled(std::function<void(PlanResult&)> spoil) {
  SpoiledPlanner p(std::move(spoil));
  RunOptions o;
  return run_episode(parse_scenario(kOpenField, "guards.yaml"), p, o);
}

void expect_stopped_with_warnings(const EpisodeRecord& r, const std::string& phrase) {
  EXPECT_EQ(r.summary.warnings, 4);  // one per step
  ASSERT_EQ(r.steps.size(), 4u);
  for (const StepRecord& st : r.steps) {
    ASSERT_EQ(st.warnings.size(), 1u);
    EXPECT_NE(st.warnings[0].find(phrase), std::string::npos) << st.warnings[0];
    EXPECT_EQ(st.action.speed, 0.0);
  }
  EXPECT_EQ(r.steps.back().robot.position, r.initial_robot.position);
  // Nothing non-finite reaches the record: it reads back, hash intact.
  const EpisodeRecord back = record_from_json(nlohmann::json::parse(to_json(r).dump()));
  EXPECT_EQ(episode_hash(back), r.summary.hash);
}

TEST(NumericalGuards, BaselineRunsCleanly) {
  const auto r = run_spoiled([](PlanResult&) {});
  EXPECT_EQ(r.summary.warnings, 0);
  EXPECT_NEAR(r.steps.back().robot.position.x(), 2.0 + 4 * 0.3, 1e-12);
  EXPECT_EQ(r.steps.back().stats.scalars.at(kVisits), 10.0);
}

TEST(NumericalGuards, NaNStatisticIsDroppedAndStops) {
  const auto r = run_spoiled([](PlanResult& p) { p.stats.scalars.set(kQBest, kNaN); });
  expect_stopped_with_warnings(r, "non-finite planner statistics ('q_best')");
  EXPECT_EQ(r.steps[0].stats.scalars.contains(kQBest), 0u);
  EXPECT_EQ(r.steps[0].stats.scalars.at(kVisits), 10.0);  // the finite ones stay
}

TEST(NumericalGuards, InfiniteRootActionValueIsDroppedAndStops) {
  const auto r = run_spoiled([](PlanResult& p) { p.stats.root_actions[0].q = -kInf; });
  expect_stopped_with_warnings(r, "root action values");
  EXPECT_TRUE(r.steps[0].stats.root_actions.empty());
}

TEST(NumericalGuards, NaNSafeIntervalIsDroppedAndStops) {
  const auto r = run_spoiled([](PlanResult& p) { p.stats.safe_forward[0].hi = kNaN; });
  expect_stopped_with_warnings(r, "VO safe intervals");
  EXPECT_FALSE(r.steps[0].stats.vo_computed);
}

TEST(NumericalGuards, InfiniteHeadingIsAnInvalidAction) {
  const auto r = run_spoiled([](PlanResult& p) { p.action.heading = kInf; });
  EXPECT_EQ(r.summary.outcome, Outcome::invalid_action);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].robot.position, r.initial_robot.position);  // nothing moved
  ASSERT_EQ(r.steps[0].warnings.size(), 1u);
  EXPECT_NE(r.steps[0].warnings[0].find("command refused: a non-finite command"), std::string::npos)
      << r.steps[0].warnings[0];
  EXPECT_FALSE(r.steps[0].requested);  // a record cannot hold it
  const EpisodeRecord back = record_from_json(nlohmann::json::parse(to_json(r).dump()));
  EXPECT_EQ(back.summary.outcome, Outcome::invalid_action);
  EXPECT_EQ(episode_hash(back), r.summary.hash);
}

TEST(NumericalGuards, NaNSpeedIsAnInvalidActionEvenWithoutStrictLimits) {
  const auto r = run_spoiled([](PlanResult& p) { p.action.speed = kNaN; });
  EXPECT_EQ(r.summary.outcome, Outcome::invalid_action);
  EXPECT_EQ(r.summary.steps, 1);
}

TEST(NumericalGuards, ImpossibleSpeedIsClampedWithAWarning) {
  const auto r = run_spoiled([](PlanResult& p) { p.action.speed = 1e300; });
  EXPECT_EQ(r.summary.warnings, 4);
  EXPECT_EQ(r.summary.clamped_commands, 4);
  EXPECT_NE(r.steps[0].warnings.at(0).find(
                "command clamped to the robot's limits: speed 1e+300 m/s outside [-0.1, 0.3]"),
            std::string::npos) << r.steps[0].warnings.at(0);
  ASSERT_TRUE(r.steps[0].requested);
  EXPECT_EQ(r.steps[0].requested->speed, 1e300);
  EXPECT_EQ(r.steps[0].action.speed, 0.3);
  EXPECT_NEAR(r.steps.back().robot.position.x(), 2.0 + 4 * 0.3, 1e-12);
  const EpisodeRecord back = record_from_json(nlohmann::json::parse(to_json(r).dump()));
  EXPECT_EQ(back.steps[0].requested->speed, 1e300);
  EXPECT_EQ(back.summary.clamped_commands, 4);
}

TEST(NumericalGuards, NaNInTheSnapshotSkipsThePlanner) {
  const Scenario s = parse_scenario(
      "robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}\n"
      "obstacles: [{position: [5.0, 5.0], behaviour: static}]\n", "guards.yaml");
  const World world(s, 1);
  Snapshot snap = world.snapshot();
  SpoiledPlanner p([](PlanResult&) {});
  Rng rng(1);
  std::vector<std::string> warnings;
  for (double* bad : {&snap.obstacles.at(0).position.x(), &snap.robot.position.y(), &snap.obstacles.at(0).radius}) {
    const double keep = *bad;
    *bad = kNaN;
    warnings.clear();
    const PlanResult r = guarded_plan(p, snap, rng, warnings, nullptr);
    EXPECT_EQ(p.calls, 0);
    EXPECT_EQ(r.action.speed, 0.0);
    EXPECT_EQ(r.action.heading, snap.robot.heading);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("non-finite value in the snapshot"), std::string::npos);
    *bad = keep;
  }
  snap.robot.heading = kInf;  // a stop must still have a finite heading
  const PlanResult r = guarded_plan(p, snap, rng, warnings, nullptr);
  EXPECT_EQ(r.action.heading, 0.0);
  snap.robot.heading = 0.0;
  EXPECT_EQ(guarded_plan(p, snap, rng, warnings, nullptr).action.speed, 0.3);
  EXPECT_EQ(p.calls, 1);
}

}  // namespace
}  // namespace vomcts
