// Expectations (`expect:` blocks): reading with "file:line:col: field: what"
// errors, checking episodes against them, and in-place hash edits.
#include "sim/expectation.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "planners/registry.hpp"
#include "sim/episode.hpp"

namespace vomcts {
namespace {

std::vector<Expectation> read(const std::string& yaml, std::uint64_t default_seed = 1) {
  const YAML::Node root = YAML::Load(yaml);
  return read_expectations(YamlReader("x.yaml"), root["expect"], default_seed);
}

TEST(ExpectationRead, EveryFieldOfOneCase) {
  const auto cases = read(R"(
expect:
  planner: straight
  params: {slow_down: false}
  seed: 7
  outcome: collision
  collision: {body: obstacle, id: 3, step: [2, 4], substep: 19, robot_moving: true, fault: obstacle, missed_by_step_end: false}
  no_collision_while_moving: false
  steps: {at_most: 120}
  min_clearance: {at_least: 0.05}
  discounted_return: [-10, 5.5]
  contacts: 1
  contacts_missed_by_step_end: 0
  warnings: 0
  hash: 0123456789ABCDEF
)");
  ASSERT_EQ(cases.size(), 1u);
  const Expectation& e = cases[0];
  EXPECT_EQ(e.file, "x.yaml");
  EXPECT_EQ(e.planner, "straight");
  EXPECT_EQ(e.params, std::vector<std::string>{"slow_down=false"});
  EXPECT_EQ(e.planner_at, "x.yaml:3:12: expect.planner");
  EXPECT_EQ(e.seed, 7u);
  EXPECT_EQ(e.outcomes, std::vector<Outcome>{Outcome::collision});
  ASSERT_TRUE(e.collision);
  EXPECT_EQ(e.collision->body, BodyKind::obstacle);
  EXPECT_EQ(e.collision->id, 3);
  EXPECT_EQ(e.collision->step->describe(), "[2, 4]");
  EXPECT_EQ(e.collision->substep->describe(), "19");
  EXPECT_EQ(e.collision->robot_moving, true);
  EXPECT_EQ(e.collision->robot_fault, false);
  EXPECT_EQ(e.collision->missed_by_step_end, false);
  EXPECT_EQ(e.steps->describe(), "<= 120");
  EXPECT_EQ(e.min_clearance->describe(), ">= 0.05");
  EXPECT_TRUE(e.discounted_return->contains(-10.0));
  EXPECT_TRUE(e.discounted_return->contains(5.5));
  EXPECT_FALSE(e.discounted_return->contains(5.5000001));
  EXPECT_EQ(e.contacts->describe(), "1");
  ASSERT_TRUE(e.hash);
  EXPECT_EQ(*e.hash, 0x0123456789abcdefULL);
  EXPECT_EQ(e.hash_mark.line, 14);  // 0-based: the block starts on line 1
  EXPECT_EQ(e.hash_mark.column, 8);
}

TEST(ExpectationRead, SeedsExpandAndListsNeedNames) {
  const auto cases = read(R"(
expect:
  - {name: a, planner: stop, seeds: [1, 2, 3], outcome: [timeout, success]}
  - {name: b, planner: straight}
)", 42);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[0].seed, 1u);
  EXPECT_EQ(cases[2].seed, 3u);
  EXPECT_EQ(cases[2].name, "a");
  EXPECT_EQ(cases[0].outcomes.size(), 2u);
  EXPECT_EQ(cases[3].seed, 42u);  // the scenario's seed when none is given
  EXPECT_EQ(cases[3].label(), "x.yaml [b] planner=straight seed=42");
}

TEST(ExpectationRead, PlaceholderHashIsPinnedButUnknown) {
  const auto cases = read("expect: {planner: stop, hash: new}\n");
  EXPECT_TRUE(cases[0].hash_pinned);
  EXPECT_FALSE(cases[0].hash);
}

struct BadCase {
  const char* yaml;
  int line;
  const char* field;
  const char* what;
};

const BadCase kBad[] = {
    {"expect:\n  planer: stop\n", 2, "expect.planer", "unknown key"},
    {"expect:\n  outcome: crashed\n", 2, "expect.outcome", "not one of"},
    {"expect:\n  outcome: success\n  collision: {body: wall}\n", 3, "expect.collision", "outcome allows neither"},
    {"expect:\n  collision: {body: door}\n", 2, "expect.collision.body", "not one of"},
    {"expect:\n  collision: {id: 3}\n", 2, "expect.collision.id", "give body"},
    {"expect:\n  collision:\n    body: obstacle\n    step: [5, 2]\n", 4, "expect.collision.step", "lower bound is above"},
    {"expect:\n  steps: 12.5\n", 2, "expect.steps", "expected an integer"},
    {"expect:\n  steps: {below: 3}\n", 2, "expect.steps.below", "unknown key"},
    {"expect:\n  steps: {}\n", 2, "expect.steps", "at_least, at_most or both"},
    {"expect:\n  min_clearance: [0.1]\n", 2, "expect.min_clearance", "expected [lo, hi]"},
    {"expect:\n  min_clearance: .nan\n", 2, "expect.min_clearance", "finite number"},
    {"expect:\n  seed: -1\n", 2, "expect.seed", "out of range"},
    {"expect:\n  seed: 1\n  seeds: [2]\n", 3, "expect.seeds", "not both"},
    {"expect:\n  seeds: [1, 1]\n", 2, "expect.seeds[1]", "listed twice"},
    {"expect:\n  seeds: [1, 2]\n  hash: 0123456789abcdef\n", 3, "expect.hash", "single seed"},
    {"expect:\n  hash: 0123\n", 2, "expect.hash", "16 hex digits"},
    {"expect:\n  no_collision_while_moving: sometimes\n", 2, "expect.no_collision_while_moving", "true or false"},
    {"expect:\n  - {planner: stop}\n", 2, "expect[0].name", "needs a name"},
    {"expect:\n  - {name: a}\n  - {name: a}\n", 3, "expect[1].name", "used twice"},
    {"expect: []\n", 1, "expect", "non-empty list"},
    {"expect: 3\n", 1, "expect", "a mapping"},
    {"expect:\n  params: [a, b]\n", 2, "expect.params", "expected a mapping"},
};

class BadExpectation : public testing::TestWithParam<BadCase> {};

TEST_P(BadExpectation, ErrorNamesFileLineAndField) {
  const BadCase& c = GetParam();
  // Through the scenario loader: `vomcts check` and `run` report these too.
  try {
    parse_scenario(c.yaml, "bad.yaml");
    FAIL() << c.yaml << ": accepted";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.yaml:" + std::to_string(c.line) + ":", 0), 0u) << msg;
    EXPECT_NE(msg.find(std::string(": ") + c.field + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Malformed, BadExpectation, testing::ValuesIn(kBad),
                         [](const auto& info) { return "case" + std::to_string(info.index); });

/// Head-on: contact in step 2 with obstacle 0 (tests/sim/world_test.cpp has the analytic time).
EpisodeRecord head_on(const std::string& planner) {
  const Scenario s = parse_scenario(R"(
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [3.965, 5.0], behaviour: {type: linear, velocity: [-0.2, 0.0]}}
episode: {max_steps: 50}
)", "head_on.yaml");
  auto p = make_planner(planner, default_params(planner));
  RunOptions o;
  return run_episode(s, *p, o);
}

Expectation expect(const std::string& yaml) { return read("expect:\n" + yaml).at(0); }

TEST(ExpectationCheck, MatchingEpisodeHasNoFailures) {
  const EpisodeRecord r = head_on("straight");
  const auto res = check_expectation(
      expect("  outcome: collision\n  collision: {body: obstacle, id: 0, step: 2, substep: [18, 20], "
             "robot_moving: true, fault: robot, missed_by_step_end: false}\n  steps: 3\n"
             "  contacts: 1\n  hash: " + hash_hex(r.summary.hash) + "\n"),
      r);
  EXPECT_TRUE(res.failures.empty()) << res.failures.at(0);
  EXPECT_FALSE(res.hash_differs);
}

TEST(ExpectationCheck, EachDifferenceIsNamedWithExpectedAndActual) {
  const EpisodeRecord r = head_on("straight");
  const auto res = check_expectation(
      expect("  outcome: success\n  steps: {at_least: 10}\n  min_clearance: {at_least: 0.1}\n"
             "  hash: ffffffffffffffff\n"),
      r);
  ASSERT_EQ(res.failures.size(), 4u);
  EXPECT_EQ(res.failures[0], "outcome: expected success, got collision (obstacle 0 at step 2 substep 19)");
  EXPECT_EQ(res.failures[1], "steps: expected >= 10, got 3");
  EXPECT_EQ(res.failures[2].rfind("min_clearance: expected >= 0.1, got -", 0), 0u) << res.failures[2];
  EXPECT_EQ(res.failures[3], "hash: expected ffffffffffffffff, got " + hash_hex(r.summary.hash));
  EXPECT_TRUE(res.hash_differs);
  EXPECT_FALSE(res.holds_except_hash());
}

TEST(ExpectationCheck, PathLengthTellsAMovingRobotFromAStandingOne) {
  const EpisodeRecord moved = head_on("straight");
  const EpisodeRecord stood = head_on("stop");
  ASSERT_GT(moved.summary.path_length, 0.5);
  ASSERT_EQ(stood.summary.path_length, 0.0);
  const Expectation e = expect("  path_length: {at_least: 0.5}\n");
  EXPECT_TRUE(check_expectation(e, moved).failures.empty());
  const auto res = check_expectation(e, stood);
  ASSERT_EQ(res.failures.size(), 1u);
  EXPECT_EQ(res.failures[0], "path_length: expected >= 0.5, got 0");
}

TEST(ExpectationCheck, CollisionDetailsAreCheckedFieldByField) {
  const EpisodeRecord r = head_on("straight");
  const auto res = check_expectation(
      expect("  collision: {body: wall, id: 2, step: [5, 9], robot_moving: false, fault: obstacle, "
             "missed_by_step_end: true}\n"),
      r);
  ASSERT_EQ(res.failures.size(), 5u);
  EXPECT_EQ(res.failures[0], "collision.body: expected wall 2, got obstacle 0");
  EXPECT_EQ(res.failures[1], "collision.step: expected [5, 9], got 2");
  EXPECT_EQ(res.failures[2], "collision.robot_moving: expected false, got true");
  EXPECT_EQ(res.failures[3].rfind("collision.fault: expected obstacle, got robot (robot_share 0.6", 0), 0u)
      << res.failures[3];
  EXPECT_EQ(res.failures[4], "collision.missed_by_step_end: expected true, got false");
}

TEST(ExpectationCheck, NoCollisionAndNoCollisionWhileMoving) {
  const EpisodeRecord moving = head_on("straight");
  const EpisodeRecord stopped = head_on("stop");
  const Expectation e = expect("  no_collision_while_moving: true\n");
  ASSERT_EQ(check_expectation(e, moving).failures.size(), 1u);
  EXPECT_EQ(check_expectation(e, moving).failures[0],
            "no_collision_while_moving: obstacle 0 at step 2 substep 19 while moving");
  // The stopped robot is hit too, but not while moving.
  EXPECT_EQ(stopped.summary.outcome, Outcome::collision);
  EXPECT_TRUE(check_expectation(e, stopped).failures.empty());
  const auto none = check_expectation(expect("  collision: {body: obstacle}\n"),
                                      head_on("stop"));
  EXPECT_TRUE(none.failures.empty());
}

TEST(ExpectationCheck, UnpinnedHashFailsAndCanBeUpdated) {
  const EpisodeRecord r = head_on("stop");
  const auto res = check_expectation(expect("  hash: new\n"), r);
  ASSERT_EQ(res.failures.size(), 1u);
  EXPECT_TRUE(res.hash_differs);
  EXPECT_TRUE(res.holds_except_hash());
}

TEST(ScalarEdits, ReplaceOnlyTheScalarKeepingCommentsAndQuotes) {
  const std::string text =
      "# keep me\nexpect:\n  - {name: a, hash: \"0000000000000000\"}  # and me\n"
      "  - {name: b, seed: 2, hash: new}\n";
  const auto cases = read(text);
  std::vector<ScalarEdit> edits;
  for (const Expectation& e : cases) edits.push_back({e.hash_mark, e.hash_text, "abcdefabcdefabcd"});
  const std::string out = apply_scalar_edits(text, edits, "x.yaml");
  EXPECT_EQ(out,
            "# keep me\nexpect:\n  - {name: a, hash: \"abcdefabcdefabcd\"}  # and me\n"
            "  - {name: b, seed: 2, hash: abcdefabcdefabcd}\n");
}

TEST(ScalarEdits, SeveralOnOneLineAndCrLf) {
  const std::string text = "expect: [{name: a, hash: new}, {name: b, hash: 1111111111111111}]\r\n";
  const auto cases = read(text);
  const std::string out = apply_scalar_edits(
      text, {{cases[0].hash_mark, "new", "2222222222222222"}, {cases[1].hash_mark, "1111111111111111", "3"}},
      "x.yaml");
  EXPECT_EQ(out, "expect: [{name: a, hash: 2222222222222222}, {name: b, hash: 3}]\r\n");
}

TEST(ScalarEdits, RefusesWhenTheTextMoved) {
  try {
    apply_scalar_edits("expect:\n  hash: abc\n", {{{1, 8}, "new", "x"}}, "x.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:2:9: cannot update 'new'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_scalar_edits("a\n", {{{5, 0}, "a", "b"}}, "x.yaml"), Error);
  EXPECT_THROW(apply_scalar_edits("hash: a\n", {{{0, 6}, "a", "b"}, {{0, 6}, "a", "c"}}, "x.yaml"), Error);
}

}  // namespace
}  // namespace vomcts
