#include "core/action.hpp"

#include <gtest/gtest.h>

#include "core/snapshot.hpp"

namespace vomcts {
namespace {

TEST(ActionSet, CodeVariantHas5SpeedsTimes11Headings) {
  RobotState robot;
  robot.heading = 0.3;
  std::vector<Action> set;
  build_action_set({ActionSetKind::code, 11, true}, robot, 1.0, set);
  // The current heading is the middle of linspace(h - 1.9, h + 1.9, 11): no 12th.
  ASSERT_EQ(set.size(), 55u);
  EXPECT_DOUBLE_EQ(set.front().speed, -0.1);
  EXPECT_DOUBLE_EQ(set.back().speed, 0.3);
  EXPECT_NEAR(set.front().heading, 0.3 - 1.9, 1e-12);
  EXPECT_TRUE(contains_action(set, {0.0, 0.3}));
}

TEST(ActionSet, EvenHeadingCountAddsCurrentHeading) {
  RobotState robot;
  robot.heading = 3.0;  // the window crosses pi
  std::vector<Action> set;
  build_action_set({ActionSetKind::text, 10, true}, robot, 1.0, set);
  ASSERT_EQ(set.size(), 55u);
  EXPECT_DOUBLE_EQ(set.front().speed, 0.0);
  for (const Action& a : set) {
    EXPECT_GT(a.heading, -kPi);
    EXPECT_LE(a.heading, kPi);
  }
  EXPECT_TRUE(contains_action(set, {0.3, 3.0}));
}

TEST(ActionSet, FullCircleWindowHasNoDuplicateHeading) {
  const auto headings = action_headings({ActionSetKind::code, 11, true}, 0.0, kPi);
  EXPECT_EQ(headings.size(), 10u);  // -pi and pi are one heading
}

TEST(Angles, WrapAngleRange) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(angle_diff(-3.1, 3.1), kTwoPi - 6.2, 1e-12);
}

}  // namespace
}  // namespace vomcts
