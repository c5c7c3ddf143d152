// Every input the fuzzers (fuzz/, tools/fuzz.sh) found to crash or misbehave,
// kept in fuzz/regressions/, with the clear error it must give now. The files
// also seed the fuzz corpus.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "sim/atomic_file.hpp"
#include "sim/scenario.hpp"

namespace vomcts {
namespace {

const std::string kDir = std::string(VOMCTS_SOURCE_DIR) + "/fuzz/regressions/";

struct Finding {
  const char* file;     // in fuzz/regressions/
  const char* message;  // the whole error, as the harness gets it
};

// What each did before its fix: docs/hardening.md.
const Finding kScenarioFindings[] = {
    {"scenario_invalid_utf8.yaml", "fuzz.yaml:1:7: (encoding): not UTF-8 text (byte 0xB2)"},
    {"scenario_nul_byte.yaml", "fuzz.yaml:1:7: (encoding): control character 0x00 is not allowed in YAML"},
};

class ScenarioFinding : public testing::TestWithParam<Finding> {};

TEST_P(ScenarioFinding, GivesItsClearError) {
  const Finding& f = GetParam();
  try {
    // As fuzz/fuzz_scenario.cpp calls it.
    parse_scenario(read_text_file(kDir + f.file), "fuzz.yaml", std::string(VOMCTS_SOURCE_DIR) + "/scenarios/regression");
    FAIL() << f.file << ": accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), f.message);
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzz, ScenarioFinding, testing::ValuesIn(kScenarioFindings));

TEST(FuzzFindings, EveryFileIsInATable) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kDir)) n += e.is_regular_file();
  EXPECT_EQ(n, std::size(kScenarioFindings));
}

TEST(ReviewFindings, APlaybackDeviceIsRefusedNotReadForever) {
  // Found reading read_text_file, not by the fuzzer: /dev/zero never ends.
  try {
    parse_scenario("obstacles: [{playback: /dev/zero}]\n", "x.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "x.yaml:1:24: obstacles[0].playback: /dev/zero: not a regular file");
  }
}

TEST(ReviewFindings, SparsePlaybackStepsCostNoMemory) {
  // Found reading parse_playback: tracks were dense up to the last listed step,
  // so these three lines cost 160 MB per obstacle. Rows after an obstacle's
  // first missing step are never replayed; they are no longer stored.
  const auto p = parse_playback("0,0,1,1\n1,0,1,2\n9999999,0,1,1\n9999999,1,2,2\n", "x.csv");
  ASSERT_EQ(p->positions.size(), 1u);  // obstacle 1 is not there at step 0
  EXPECT_EQ(p->positions.at(0).size(), 2u);
  EXPECT_EQ(p->steps, 10000000);
  try {
    parse_playback("5,0,1,1\n", "x.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "x.csv: no obstacle is listed at step 0 (only those are replayed)");
  }
}

TEST(ReviewFindings, PlaybackRowsOutsideTheMapAreRefused) {
  // Found reading read_obstacles: a far-away row teleported the body through
  // the map (and through the robot: a "collision").
  const auto dir = std::filesystem::temp_directory_path() / "vomcts_far_playback";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "far.csv") << "step,id,x,y\n0,3,5,5\n1,3,1e30,5\n2,3,5,5\n";
  try {
    parse_scenario("obstacles: [{playback: far.csv}]\n", "x.yaml", dir.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "x.yaml:1:24: obstacles[0].playback: " + (dir / "far.csv").string() +
                                         ": obstacle 3 at step 1 is at (1e+30, 5), outside the map");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vomcts
