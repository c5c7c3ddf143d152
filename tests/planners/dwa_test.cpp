#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "planners/dwa.hpp"
#include "episode_util.hpp"
#include "snapshot_util.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {
namespace {

using test::make;

/// Surface gap of the robot disc at p to the nearest obstacle or wall.
double clearance_at(const Snapshot& s, const Vec2& p) {
  double c = 1e9;
  for (const ObstacleView& o : s.obstacles)
    c = std::min(c, (p - o.position).norm() - s.robot.radius - o.radius);
  for (const Segment& w : s.spec().walls) c = std::min(c, distance_to_segment(w, p) - s.robot.radius);
  return c;
}

Vec2 next_position(const Snapshot& s, const Action& a) {
  return s.robot.position + a.speed * s.spec().dt * unit(a.heading);
}

class DwaBothCosts : public ::testing::TestWithParam<const char*> {
 protected:
  std::unique_ptr<Planner> planner() const { return make("dwa", {std::string("cost=") + GetParam()}); }
};

TEST_P(DwaBothCosts, ValidActionOnRandomSnapshots) {
  const auto problem = test::paper_problem();
  Rng rng(11);
  auto dwa = planner();
  for (int i = 0; i < 200; ++i) {
    const Snapshot s = test::random_snapshot(*problem, rng, static_cast<int>(rng.below(41)));
    Rng plan_rng(derive_seed(11, "planner", i));
    test::expect_valid_action(s, dwa->plan(s, plan_rng).action);
  }
}

TEST_P(DwaBothCosts, ValidActionOnDegenerateSnapshots) {
  auto dwa = planner();
  test::expect_valid_on_degenerate_snapshots(*dwa);
}

TEST_P(DwaBothCosts, SameSnapshotAndSeedGiveSameAction) {
  // reset() forgets the remembered yaw rate.
  test::expect_same_action_for_same_seed([this] { return planner(); }, 20, 5);
}

INSTANTIATE_TEST_SUITE_P(Costs, DwaBothCosts, ::testing::Values("classic", "reference"));

TEST(Dwa, ClassicNeverChoosesACollidingStep) {
  // The executed step never touches an obstacle as seen or a wall, whether
  // obstacles are grown along the rollout (the default) or held as seen:
  // standing still is always clear, so the fallback has a clear step too.
  const auto problem = test::paper_problem();
  for (const char* inflation : {"inflation_time=3", "inflation_time=0"}) {
    Rng rng(21);
    auto dwa = make("dwa", {inflation});
    int checked = 0, boxed_in = 0;
    for (int i = 0; i < 300; ++i) {
      const Snapshot s = test::random_snapshot(*problem, rng, 40);
      if (clearance_at(s, s.robot.position) <= 0.0) continue;  // starts in contact: no promise
      Rng plan_rng(i);
      const PlanResult r = dwa->plan(s, plan_rng);
      ++checked;
      EXPECT_GT(clearance_at(s, next_position(s, r.action)), 0.0) << inflation << " snapshot " << i;
      boxed_in += r.stats.scalars.at(plan_stat::boxed_in) != 0.0;
    }
    EXPECT_GT(checked, 100);
    // Held as seen, standing still is a feasible rollout: never boxed in.
    if (std::string(inflation) == "inflation_time=0") {
      EXPECT_EQ(boxed_in, 0);
    }
  }
}

TEST(Dwa, ClassicHeadsForTheGoalInTheOpen) {
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  s.robot.heading = kPi / 4;  // already facing (9, 9)
  Rng rng(1);
  const Action a = make("dwa")->plan(s, rng).action;
  EXPECT_DOUBLE_EQ(a.speed, s.robot.max_speed);
  EXPECT_NEAR(a.heading, kPi / 4, 0.1);
}

TEST(Dwa, ClassicWindowFollowsTheAccelerationLimits) {
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  s.robot.speed = 0.1;
  // 0.1 +- 0.05 m/s in steps of 0.05: 3 speeds; yaw 0 +- 0.2 in 0.1: 5 rates.
  auto dwa = make("dwa", {"max_accel=0.05", "max_yaw_accel=0.2"});
  Rng rng(1);
  const PlanResult r = dwa->plan(s, rng);
  EXPECT_EQ(r.stats.scalars.at(plan_stat::candidates), 15.0);
  EXPECT_GE(r.action.speed, 0.05 - 1e-12);
  EXPECT_LE(r.action.speed, 0.15 + 1e-12);
  EXPECT_LE(std::abs(angle_diff(r.action.heading, s.robot.heading)), 0.2 + 1e-9);
}

TEST(Dwa, ClassicStuckRuleTurnsInPlace) {
  const auto problem = test::paper_problem();
  // 2 cm all round: every move of 5 cm or more collides, standing still does not.
  const Snapshot s = test::boxed_in_snapshot(*problem, 0.02, 16);
  Rng rng(1);
  const PlanResult r = make("dwa")->plan(s, rng);
  EXPECT_EQ(r.action.speed, 0.0);
  EXPECT_EQ(r.stats.scalars.at(plan_stat::stuck), 1.0);
  EXPECT_NEAR(angle_diff(r.action.heading, s.robot.heading), -s.max_turn(), 1e-9);
}

TEST(Dwa, ReferenceSamplesTheAuthorsWindow) {
  const auto problem = test::paper_problem();
  Rng rng(9);
  auto dwa = make("dwa", {"cost=reference"});
  std::set<double> speeds;
  for (int i = 0; i < 100; ++i) {
    const Snapshot s = test::random_snapshot(*problem, rng, 40);
    dwa->reset();  // yaw rate 0: the window is -0.698 .. +0.698 in steps of 1.9/11
    Rng plan_rng(i);
    const PlanResult r = dwa->plan(s, plan_rng);
    // v from arange(-0.1, 0.3, 0.1) (4 values, 0.3 lost) x 9 yaw rates.
    EXPECT_EQ(r.stats.scalars.at(plan_stat::candidates), 36.0);
    speeds.insert(std::round(r.action.speed * 10) / 10);
    EXPECT_LE(std::abs(angle_diff(r.action.heading, s.robot.heading)), 0.698 + 1e-3);
  }
  for (const double v : speeds) EXPECT_TRUE(v == -0.1 || v == 0.0 || v == 0.1 || v == 0.2) << v;
  EXPECT_FALSE(speeds.count(0.3));
}

TEST(Dwa, ReferenceAvoidsAPredictedCollisionWhenItCan) {
  // An obstacle straight ahead on the way to the goal: the reference's +100
  // makes any colliding rollout lose against one that does not collide.
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  s.robot.heading = kPi / 4;
  test::add_obstacle(s, Vec2(2, 2));
  Rng rng(1);
  const PlanResult r = make("dwa", {"cost=reference"})->plan(s, rng);
  EXPECT_LT(r.stats.scalars.at(plan_stat::cost), 100.0);
}

TEST(Dwa, ParametersAreChecked) {
  Params p = default_params("dwa");
  EXPECT_THROW(p.set("cost", "fancy"), Error);
  EXPECT_THROW(p.set("speed_resolution", "0"), Error);
  EXPECT_THROW(p.set("nonsense", "1"), Error);
}

}  // namespace
}  // namespace vomcts

// ------------------------------------------------------------ whole episodes

namespace vomcts {
namespace {

TEST(DwaEpisode, ReachesTheGoalOnAnEmptyMap) {
  for (const char* cost : {"cost=classic", "cost=reference"}) {
    const EpisodeRecord r = test::run_planner(test::kEmptyMap, "dwa", 1, {cost});
    EXPECT_EQ(r.summary.outcome, Outcome::success) << cost << ": " << to_string(r.summary.outcome);
    EXPECT_EQ(r.summary.contacts, 0) << cost;
  }
}

TEST(DwaEpisode, NeverHitsAWallOfStaticObstaclesOver20Seeds) {
  // It may stop in front of the wall (a local minimum, as DWA has no plan
  // round it) but it must not touch it.
  const auto summaries = test::run_seeds(test::static_wall_yaml, "dwa", 1, 20);
  int successes = 0;
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const EpisodeSummary& s = summaries[i];
    EXPECT_FALSE(s.any_collision) << "seed " << i + 1 << ": " << to_string(s.outcome);
    EXPECT_NE(s.outcome, Outcome::collision) << "seed " << i + 1;
    EXPECT_NE(s.outcome, Outcome::out_of_bounds) << "seed " << i + 1;
    successes += s.outcome == Outcome::success;
  }
  RecordProperty("successes", successes);
}

}  // namespace
}  // namespace vomcts
