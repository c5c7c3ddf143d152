// render/web/viewer_data.cpp: what `vomcts view` checks and puts into a page
// (the pages themselves are tested in a browser, tests/viewer/test_viewer.py).
#include "render/web/viewer_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "render/web/viewer_template.hpp"

namespace vomcts::web {
namespace {

/// A small valid record: `steps` steps of one obstacle moving along x.
EpisodeRecord record_of(int steps) {
  EpisodeRecord r;
  r.version = VOMCTS_VERSION;
  r.world.walls = {{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}, {{10, 10}, {0, 10}}, {{0, 10}, {0, 0}}};
  r.world.goal = {9, 9};
  r.initial_robot.position = {1, 1};
  r.initial_obstacles = {ObstacleState{3, {5, 5}, 0.2, 0.2, std::nullopt}};
  for (int k = 0; k < steps; ++k) {
    StepRecord s;
    s.step = k;
    s.action = Action{0.3, 0.5};
    s.robot.position = {1 + 0.1 * (k + 1), 1};
    s.obstacles = {ObstacleState{3, {5 + 0.05 * (k + 1), 5}, 0.2, 0.2, Vec2(0.05, 0)}};
    r.steps.push_back(s);
  }
  r.summary.steps = steps;
  r.summary.hash = episode_hash(r);
  return r;
}

std::string error_of(const EpisodeRecord& r) {
  try {
    check_viewable(r);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ViewerData, AValidRecordIsViewable) { EXPECT_EQ(error_of(record_of(5)), ""); }

TEST(ViewerData, NonFiniteAndOutOfRangeNumbersAreNamed) {
  EpisodeRecord r = record_of(5);
  r.steps[2].obstacles[0].position.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(r).find("steps[2].obstacles[0].p[0]"), std::string::npos) << error_of(r);
  r = record_of(5);
  r.steps[4].robot.heading = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(r).find("steps[4].robot.heading"), std::string::npos) << error_of(r);
  r = record_of(5);
  r.initial_obstacles[0].position.y() = 1e300;  // would overflow the page's mm counts
  EXPECT_NE(error_of(r).find("header.initial.obstacles[0].p[1]"), std::string::npos) << error_of(r);
  r = record_of(5);
  r.world.dt = 0.0;
  EXPECT_NE(error_of(r).find("header.world.dt"), std::string::npos) << error_of(r);
}

TEST(ViewerData, ANewerFormatVersionIsRefused) {
  EpisodeRecord r = record_of(2);
  r.version = "99.0.0";
  EXPECT_NE(error_of(r).find("header.version: written by vomcts 99.0.0"), std::string::npos) << error_of(r);
  r.version = "0.1.0";  // older: the reader has converted it
  EXPECT_EQ(error_of(r), "");
}

TEST(ViewerData, AHugeRecordIsRefusedBeforeAnyPage) {
  EpisodeRecord r = record_of(0);
  r.steps.resize(kMaxFrames);  // one frame more than a page holds
  for (std::size_t k = 0; k < r.steps.size(); ++k) r.steps[k].step = static_cast<int>(k);
  EXPECT_NE(error_of(r).find("the viewer holds at most"), std::string::npos) << error_of(r);
  r.steps.resize(kMaxFrames - 1);
  EXPECT_EQ(error_of(r), "");
}

TEST(ViewerData, FirstDifferenceIsTheFirstDecisionOrStateThatDiffers) {
  const EpisodeRecord a = record_of(6);
  EXPECT_EQ(first_difference(a, a), std::nullopt);
  EpisodeRecord b = a;
  b.steps[3].action.heading += 1e-12;  // the decision at frame 3
  EXPECT_EQ(first_difference(a, b), 3);
  b = a;
  b.steps[3].obstacles[0].position.x() += 1e-12;  // the state after step 3: frame 4
  EXPECT_EQ(first_difference(a, b), 4);
  b = a;
  b.steps.resize(4);  // b ended after 4 steps; a decided a fifth
  EXPECT_EQ(first_difference(a, b), 4);
  b = a;
  b.initial_robot.position.x() += 0.5;
  EXPECT_EQ(first_difference(a, b), 0);
}

TEST(ViewerData, TwoScenariosOrSeedsDoNotCompare) {
  EpisodeRecord a = record_of(2), b = record_of(2);
  a.scenario = {{"name", "one"}, {"map", 1}};
  b.scenario = {{"name", "two"}, {"map", 1}};
  try {
    check_comparable(a, "a.json", b, "b.json");
    FAIL() << "compared two scenarios";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("different scenarios (the resolved scenario's 'name' differs)"),
              std::string::npos) << e.what();
  }
  b.scenario = a.scenario;
  b.seed = 7;
  EXPECT_THROW(check_comparable(a, "a.json", b, "b.json"), Error);
  b.seed = a.seed;
  EXPECT_NO_THROW(check_comparable(a, "a.json", b, "b.json"));
}

TEST(ViewerData, NoTextCanCloseThePageScript) {
  const std::string page = page_html({{"kind", "replay"}, {"episodes", {{{"label", "</script><b>x"}}}}});
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  EXPECT_NE(page.find("\\u003c/script>\\u003cb>x"), std::string::npos);
  EXPECT_EQ(page.find(kViewerDataMarker), std::string::npos);
}

TEST(ViewerData, Base64MatchesRfc4648) {
  // RFC 4648 section 10.
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(ViewerData, FramesAreCompactIntegersInMillimetres) {
  const nlohmann::json e = episode_data(record_of(3), "r.json");
  ASSERT_EQ(e["frames"].size(), 4u);
  // [id, x, y (mm), vx, vy (mm/s)]
  EXPECT_EQ(e["frames"][2]["o"], nlohmann::json({3, 5100, 5000, 50, 0}));
  EXPECT_EQ(e["obstacles"]["3"]["r"], 0.2);
  EXPECT_EQ(e["frames"][0]["o"][3], 0);  // the initial state has no velocity
}

}  // namespace
}  // namespace vomcts::web
