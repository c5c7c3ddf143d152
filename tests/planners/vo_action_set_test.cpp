// The VO action set of §5: ordinary when nothing constrains, v_max and the
// backward speed spread over their safe intervals, speed 0 when boxed in.
#include <gtest/gtest.h>

#include <set>

#include "planners/vo/velocity_obstacles.hpp"
#include "tests/planners/snapshot_util.hpp"

namespace vomcts {
namespace {

using test::add_obstacle;
using test::paper_problem;
using test::snapshot_at;

VoHeadings headings_of(const Snapshot& s) {
  VelocityObstacles vo;
  vo.reset(s, VoSettings{});
  VoHeadings h;
  vo.compute(s.robot.position, s.robot.heading, h);
  return h;
}

TEST(VoActionSet, UnconstrainedIsTheOrdinarySet) {
  const auto problem = paper_problem();
  const Snapshot s = snapshot_at(*problem, {5, 5}, 3.0);  // window crosses pi
  std::vector<Action> ordinary;
  build_action_set(problem->action_space, s.robot, problem->dt, ordinary);
  const std::vector<Action> vo = vo_action_set(s, VoSettings{});
  ASSERT_EQ(vo.size(), ordinary.size());
  for (std::size_t i = 0; i < vo.size(); ++i) {
    EXPECT_EQ(vo[i].speed, ordinary[i].speed);
    EXPECT_NEAR(angle_diff(vo[i].heading, ordinary[i].heading), 0.0, 1e-12);
  }
}

TEST(VoActionSet, ConstrainedSpreadsBothSpeedsOverTheirSafeSets) {
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(s, {5.8, 5.1});   // ahead
  add_obstacle(s, {4.25, 5.0});  // behind: constrains backing up
  const VoHeadings h = headings_of(s);
  ASSERT_FALSE(h.forward.empty());
  ASSERT_FALSE(h.backward.empty());
  const std::vector<Action> set = vo_action_set(s, VoSettings{});
  int forward = 0, backward = 0;
  std::set<double> distinct;
  for (const Action& a : set) {
    distinct.insert(a.speed * 100 + a.heading);
    if (a.speed == 0.3) {
      ++forward;
      EXPECT_TRUE(set_contains(h.forward, a.heading)) << a.heading;
    } else {
      ASSERT_EQ(a.speed, -0.1);
      ++backward;
      EXPECT_TRUE(set_contains(h.backward, a.heading)) << a.heading;
      // Correctly flipped: backing up along this heading moves away from
      // the obstacle behind, whose inflated disc (0.7) the end point avoids.
      const Vec2 end = s.robot.position - 0.1 * unit(a.heading);
      EXPECT_GE((end - Vec2(4.25, 5.0)).norm(), 0.7);
    }
  }
  EXPECT_EQ(forward, 11);
  EXPECT_EQ(backward, 11);
  EXPECT_EQ(distinct.size(), set.size());
}

TEST(VoActionSet, HeadingsFollowIntervalLengths) {
  // One obstacle slightly left of dead ahead: the right safe interval is the
  // longer one and must get more of the 11 forward headings.
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(s, Vec2(5, 5) + 0.85 * unit(0.4));
  const VoHeadings h = headings_of(s);
  ASSERT_EQ(h.forward.size(), 2u);
  const double right = h.forward[0].length(), left = h.forward[1].length();
  ASSERT_GT(right, 2 * left);
  int on_right = 0, on_left = 0;
  for (const Action& a : vo_action_set(s, VoSettings{})) {
    if (a.speed != 0.3) continue;
    on_right += interval_contains(h.forward[0], a.heading);
    on_left += interval_contains(h.forward[1], a.heading);
  }
  EXPECT_EQ(on_right + on_left, 11);
  EXPECT_NEAR(on_right, 11 * right / (right + left), 1.0);
  EXPECT_NEAR(on_left, 11 * left / (right + left), 1.0);
}

TEST(VoActionSet, NothingSafeMeansStandingStillFacingAnywhere) {
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  for (int k = 0; k < 8; ++k) add_obstacle(s, Vec2(5, 5) + 0.55 * unit(k * kPi / 4));
  const std::vector<Action> set = vo_action_set(s, VoSettings{});
  ASSERT_EQ(set.size(), 11u);
  std::set<double> headings;
  for (const Action& a : set) {
    EXPECT_EQ(a.speed, 0.0);
    headings.insert(a.heading);
  }
  EXPECT_EQ(headings.size(), 11u);
  EXPECT_NEAR(*headings.rbegin() - *headings.begin(), kTwoPi * 10 / 11, 1e-12);
}

TEST(VoActionSet, TextActionSetHasNoBackwardPart) {
  auto problem = paper_problem();
  problem->action_space.kind = ActionSetKind::text;  // speeds 0 .. v_max
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(s, {5.8, 5.1});
  const std::vector<Action> set = vo_action_set(s, VoSettings{});
  ASSERT_EQ(set.size(), 11u);
  for (const Action& a : set) EXPECT_EQ(a.speed, 0.3);
}

}  // namespace
}  // namespace vomcts
