// `vomcts test`: one line per case, the closing "N passed, M failed", the exit
// code, --jobs, and --update rewriting only the hash text of the file.
#include <gtest/gtest.h>

#include "tests/tools/cli.hpp"

namespace vomcts {
namespace {

using testing_cli::count_lines;
using testing_cli::run_vomcts;
using testing_cli::slurp;
using testing_cli::TempDir;

// The head-on case of scenarios/regression/head_on.yaml, with its pinned hash.
const std::string kHeadOn = R"(# comment kept
robot: {start: [2.0, 5.0], heading: 0.0, goal: [9.0, 5.0]}
obstacles:
  - {id: 0, position: [3.965, 5.0], behaviour: {type: linear, velocity: [-0.2, 0.0]}}
episode: {max_steps: 50}
expect:
)";

TEST(TestCommand, PassingAndFailingCasesAndTheClosingLine) {
  TempDir dir("test_cmd");
  dir.write("a_pass.yaml", kHeadOn + "  planner: straight\n  outcome: collision\n  collision: {body: obstacle, id: 0, step: 2}\n");
  dir.write("b_fail.yaml", kHeadOn + "  planner: straight\n  outcome: success\n  hash: 0000000000000000\n");
  dir.write("c_no_expect.yaml", "name: plain\n");  // skipped inside a folder
  const auto r = run_vomcts("test " + dir.path().string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(count_lines(r.out), 3) << r.out;
  EXPECT_NE(r.out.find("PASS " + (dir / "a_pass.yaml").string() + " planner=straight seed=1: collision steps=3 hit=obstacle 0 step=2 hash="),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL " + (dir / "b_fail.yaml").string() +
                       " planner=straight seed=1: outcome: expected success, got collision (obstacle 0 at step 2 substep 19); "
                       "hash: expected 0000000000000000, got "),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n1 passed, 1 failed\n"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;

  const auto only_pass = run_vomcts("test " + (dir / "a_pass.yaml").string());
  EXPECT_EQ(only_pass.exit_code, 0) << only_pass.out;
  EXPECT_EQ(only_pass.out.substr(only_pass.out.rfind("1 passed")), "1 passed, 0 failed\n");
}

TEST(TestCommand, BrokenFileIsAFailureWithItsError) {
  TempDir dir("test_cmd");
  dir.write("ok.yaml", kHeadOn + "  planner: stop\n");
  dir.write("typo.yaml", kHeadOn + "  planner: stop\n  outcome: colision\n");
  dir.write("unknown.yaml", kHeadOn + "  planner: teleport\n");
  const auto r = run_vomcts("test " + dir.path().string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((dir / "typo.yaml").string() + ":8:12: expect.outcome: 'colision' is not one of"),
            std::string::npos) << r.err;
  EXPECT_NE(r.out.find("FAIL " + (dir / "unknown.yaml").string() + " planner=teleport seed=1: error: " +
                       (dir / "unknown.yaml").string() + ":7:12: expect.planner: unknown planner 'teleport'"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 passed, 2 failed\n"), std::string::npos) << r.out;
}

TEST(TestCommand, ExplicitFileWithoutExpectationsAndMissingPathsAreErrors) {
  TempDir dir("test_cmd");
  const std::string plain = dir.write("plain.yaml", "name: plain\n");
  auto r = run_vomcts("test " + plain);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "vomcts: error: " + plain + ": no expect: block\n");
  r = run_vomcts("test " + (dir / "missing.yaml").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "vomcts: error: " + (dir / "missing.yaml").string() + ": no such file or directory\n");
  r = run_vomcts("test " + dir.path().string() + "/plain.yaml " + dir.path().string());
  EXPECT_EQ(r.exit_code, 1);
  const std::string only_plain_dir = (dir / "sub").string();
  std::filesystem::create_directories(only_plain_dir);
  r = run_vomcts("test " + only_plain_dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no expectations"), std::string::npos) << r.err;
}

TEST(TestCommand, ParallelRunReportsTheSameLinesInTheSameOrder) {
  // The quick shipped cases (the planner ones cost minutes under ASan; the
  // `regression` ctest runs them all).
  const std::string dir = std::string(VOMCTS_SOURCE_DIR) + "/scenarios/regression/";
  std::string args;
  for (const char* f : {"head_on", "crossing", "side_hit", "overtaking", "stopped_hit", "grazing_static",
                        "border_wall", "interior_wall", "missed_by_step_end", "playback_stopped",
                        "stop_static_field", "paper_intention"})
    args += " " + dir + f + ".yaml";
  const auto serial = run_vomcts("test" + args);
  const auto parallel = run_vomcts("test" + args + " --jobs 4");
  EXPECT_EQ(serial.exit_code, 0) << serial.out;
  EXPECT_EQ(parallel.out, serial.out);
  EXPECT_EQ(count_lines(serial.out), 18);  // 17 cases and the closing line
  EXPECT_NE(serial.out.find("\n17 passed, 0 failed\n"), std::string::npos) << serial.out;
}

TEST(TestCommand, UpdateRewritesOnlyTheHashTextAndSaysWhich) {
  TempDir dir("test_cmd");
  const std::string body = kHeadOn +
      "  - name: pinned   # a comment after the name\n"
      "    planner: straight\n"
      "    outcome: collision\n"
      "    hash: \"0123456789abcdef\"   # stale\n"
      "  - {name: placeholder, planner: stop, hash: new}\n"
      "  - {name: wrong_outcome, planner: stop, outcome: success, hash: 0123456789abcdef}\n";
  const std::string file = dir.write("h.yaml", body);
  const auto r = run_vomcts("test --update " + file);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // wrong_outcome still fails
  EXPECT_NE(r.out.find("updated " + file + ":10: hash 0123456789abcdef -> "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("updated " + file + ":11: hash new -> "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("updated " + file + ":12:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 passed, 1 failed"), std::string::npos) << r.out;

  const std::string after = slurp(file);
  ASSERT_EQ(after.size(), body.size() + 13);  // "new" became 16 hex digits; all else the same length
  // Every line but the two hash lines is byte for byte the same.
  std::istringstream a(body), b(after);
  std::string la, lb;
  int line = 0, changed = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    ++line;
    if (la != lb) {
      ++changed;
      EXPECT_TRUE(line == 10 || line == 11) << line << ": " << lb;
    }
  }
  EXPECT_EQ(changed, 2);
  EXPECT_NE(after.find("    hash: \""), std::string::npos);  // still quoted
  EXPECT_NE(after.find("\"   # stale\n"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));

  // The two updated cases now pass without --update; a second update changes nothing.
  const auto again = run_vomcts("test --update " + file);
  EXPECT_EQ(again.out.find("updated "), std::string::npos) << again.out;
  EXPECT_EQ(slurp(file), after);
  EXPECT_NE(again.out.find("2 passed, 1 failed"), std::string::npos) << again.out;
}

TEST(TestCommand, HugeJobCountIsRejected) {
  const auto r = run_vomcts("test . --jobs 99999999999999999999");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
}

}  // namespace
}  // namespace vomcts
