// Reading records a user hands in: errors name the JSON path, and
// verify_record() refuses a record whose hash, step order or obstacle ids are
// not what the episode loop writes (`vomcts replay` runs it unless --no-verify).
#include "sim/record.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "planners/registry.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace vomcts {
namespace {

EpisodeRecord short_record() {
  const Scenario s = parse_scenario(
      "robot: {start: [1, 1], goal: [9, 9]}\n"
      "obstacles: [{position: [5, 5], radius: 0.3, behaviour: static},"
      " {position: [1.0, 3.0], radius: 0.1, behaviour: static}]\n"
      "episode: {max_steps: 4}\n",
      "short.yaml");
  auto planner = make_planner("straight", default_params("straight"));
  RunOptions o;
  o.seed = 3;
  return run_episode(s, *planner, o);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ContactAttribution, TheRobotIsAtFaultOnlyForWallsOrWhenItClosed) {
  ContactEvent c;
  c.kind = BodyKind::obstacle;
  c.robot_share = 0.0, c.obstacle_share = 0.0;  // nobody closed: someone appeared on a standing robot
  EXPECT_FALSE(robot_at_fault(c));
  c.robot_share = 0.5, c.obstacle_share = 0.5;  // two movers, equal: the robot
  EXPECT_TRUE(robot_at_fault(c));
  c.robot_share = 0.4, c.obstacle_share = 0.6;
  EXPECT_FALSE(robot_at_fault(c));
  c.robot_share = 1.0, c.obstacle_share = 0.0;
  EXPECT_TRUE(robot_at_fault(c));
  c.kind = BodyKind::wall, c.robot_share = 0.0;  // a wall never moves
  EXPECT_TRUE(robot_at_fault(c));
}

TEST(RecordReading, ErrorsNameTheJsonPath) {
  const EpisodeRecord r = short_record();
  ASSERT_GE(r.steps.size(), 2u);
  nlohmann::json j = to_json(r);
  nlohmann::json bad = j;
  bad["steps"][1].erase("reward");
  EXPECT_EQ(error_of([&] { record_from_json(bad); }), "not an episode record: steps[1]: key 'reward' not found");
  bad = j;
  bad["steps"][1]["step"] = "one";
  EXPECT_NE(error_of([&] { record_from_json(bad); }).find("record: steps[1]: step: expected an integer"),
            std::string::npos) << error_of([&] { record_from_json(bad); });
  bad = j;
  bad["steps"][0]["contacts"] = nlohmann::json::array({nlohmann::json::object()});
  EXPECT_NE(error_of([&] { record_from_json(bad); }).find("steps[0].contacts[0]: key '"), std::string::npos)
      << error_of([&] { record_from_json(bad); });
  bad = j;
  bad["header"]["world"].erase("dt");
  EXPECT_EQ(error_of([&] { record_from_json(bad); }), "not an episode record: header.world: key 'dt' not found");
}

TEST(RecordReading, VerifyRefusesChangedHashOrderAndIds) {
  const EpisodeRecord r = short_record();
  EXPECT_NO_THROW(verify_record(r));
  EXPECT_NO_THROW(verify_record(record_from_json(to_json(r))));

  EpisodeRecord moved = r;
  moved.steps[1].robot.position.x() += 1e-9;  // a hand-edited position
  EXPECT_NE(error_of([&] { verify_record(moved); }).find("but the states hash to"), std::string::npos);
  EpisodeRecord swapped = r;
  std::swap(swapped.steps[0], swapped.steps[1]);
  EXPECT_NE(error_of([&] { verify_record(swapped); }).find("steps[0].step is 1"), std::string::npos)
      << error_of([&] { verify_record(swapped); });
  EpisodeRecord twice = r;
  twice.steps[1].obstacles[1].id = twice.steps[1].obstacles[0].id;
  EXPECT_NE(error_of([&] { verify_record(twice); }).find("steps[1].obstacles: id 0 appears twice"), std::string::npos)
      << error_of([&] { verify_record(twice); });
  // A summary-only record has no states to hash: order and ids only.
  EpisodeRecord summary_only = r;
  summary_only.steps.clear();
  summary_only.summary.hash ^= 1;
  EXPECT_NO_THROW(verify_record(summary_only));
}

TEST(Messages, NumbersPrintInShortestRoundTripForm) {
  EXPECT_EQ(detail::concat("radius ", 0.2, ", ", 0.1 + 0.2, ", ", 1e300, ", ", 3, ", ", 2.5f), "radius 0.2, 0.30000000000000004, 1e+300, 3, 2.5");
}

}  // namespace
}  // namespace vomcts
