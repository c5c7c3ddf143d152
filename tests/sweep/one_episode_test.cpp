// One episode, whoever starts it: a sweep cell runs what `vomcts run` runs on
// the same scenario, planner, settings and seed (sim/planner_choice.hpp), and
// the rerun command a cell prints reproduces its hash. Seeds other than 0
// throughout: seed 0 is where a lost seed cannot show.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "core/hash.hpp"
#include "sweep/results.hpp"
#include "sweep/runner.hpp"
#include "sweep/spec.hpp"
#include "sweep_fixture.hpp"

namespace vomcts {
namespace {

using test::ScratchDir;
namespace fs = std::filesystem;

std::string paper_text() { return read_text_file(test::paper_scenario()); }

/// paper.yaml with a `planner:` block naming mcts at 7 simulations.
std::string scenario_with_block(const ScratchDir& dir) {
  const std::string path = dir / "block.yaml";
  test::write_text(path, paper_text() + "\nplanner: {name: mcts, params: {simulations: 7, depth: 20}}\n");
  return path;
}

/// The hash `vomcts ARGS` prints.
std::string run_hash(const std::string& args) {
  const auto [out, rc] = test::shell(std::string(VOMCTS_BINARY) + " " + args);
  EXPECT_EQ(rc, 0) << args << "\n" << out;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(out, m, std::regex("hash=([0-9a-f]{16})"))) << out;
  return m.size() > 1 ? m[1].str() : "";
}

/// Runs `spec` into dir/out; key -> hash of each row.
std::map<std::string, std::string> sweep_hashes(const ScratchDir& dir, const std::string& spec) {
  const std::string path = dir / "spec.yaml";
  test::write_text(path, spec);
  fs::remove_all(dir / "out");
  EXPECT_EQ(test::run_cli("sweep " + path + " --out " + dir / "out" + " --jobs 2 --no-progress"), 0);
  std::map<std::string, std::string> out;
  for (const auto& r : read_rows(dir / "out/episodes.jsonl").rows)
    out[r["key"].get<std::string>()] = r["hash"].get<std::string>();
  return out;
}

TEST(OneEpisode, SweepCellAppliesTheScenariosPlannerBlockAsRunDoes) {
  ScratchDir dir("one_block");
  const std::string s = scenario_with_block(dir);
  const auto rows = sweep_hashes(dir, "scenarios: [" + s + "]\nseeds: [3, 5]\nplanners: [{name: mcts, max_steps: 12}]\n");
  ASSERT_EQ(rows.size(), 2u);
  for (const int seed : {3, 5}) {
    const std::string key = "block/mcts/-/" + std::to_string(seed);
    ASSERT_TRUE(rows.count(key)) << key;
    const std::string run = run_hash("run " + s + " --planner mcts --seed " + std::to_string(seed) + " --max-steps 12");
    EXPECT_EQ(rows.at(key), run) << key;
    // ... and the block matters: the defaults (100 simulations) give another episode.
    EXPECT_NE(run, run_hash("run " + test::paper_scenario() + " --planner mcts --seed " + std::to_string(seed) +
                            " --max-steps 12"));
  }
  // An entry's params go over the block's, as --set does over it.
  const auto set = sweep_hashes(dir, "scenarios: [" + s + "]\nseeds: [3]\nplanners:\n"
                                     "  - {name: mcts, params: {simulations: 4}, max_steps: 12}\n");
  EXPECT_EQ(set.at("block/mcts/-/3"), run_hash("run " + s + " --planner mcts --set simulations=4 --seed 3 --max-steps 12"));
}

TEST(OneEpisode, GridCellsMatchRunWithTheirSettings) {
  ScratchDir dir("one_grid");
  const std::string s = scenario_with_block(dir);
  const auto rows = sweep_hashes(dir, "scenarios: [" + s + "]\nseeds: [2, 4]\nplanners:\n"
                                      "  - {name: mcts, params: {c: 3}, grid: {simulations: [5, 9]}, max_steps: 12}\n");
  ASSERT_EQ(rows.size(), 4u);
  for (const int sims : {5, 9})
    for (const int seed : {2, 4})
      EXPECT_EQ(rows.at("block/mcts/simulations=" + std::to_string(sims) + "/" + std::to_string(seed)),
                run_hash("run " + s + " --planner mcts --set c=3 --set simulations=" + std::to_string(sims) +
                         " --seed " + std::to_string(seed) + " --max-steps 12"));
}

/// For every cell of `spec`: pasting rerun_command(cell) into a shell gives the row's hash.
void expect_rerun_commands_reproduce(const ScratchDir& dir, const std::string& spec, std::size_t cells) {
  const auto rows = sweep_hashes(dir, spec);
  const Sweep sw = load_sweep(dir / "spec.yaml");
  ASSERT_EQ(sw.cells.size(), cells);
  ASSERT_EQ(rows.size(), cells);
  for (const Cell& c : sw.cells) {
    std::string cmd = rerun_command(c);
    ASSERT_EQ(cmd.rfind("vomcts ", 0), 0u) << cmd;
    cmd.replace(0, 6, VOMCTS_BINARY);
    const auto [out, rc] = test::shell(cmd);
    ASSERT_EQ(rc, 0) << cmd << "\n" << out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("hash=([0-9a-f]{16})"))) << out;
    EXPECT_EQ(m[1].str(), rows.at(c.key)) << c.key << ": " << rerun_command(c);
  }
}

TEST(OneEpisode, RerunCommandOfAGridCellOnAScenarioWithAPlannerBlockReproducesIt) {
  ScratchDir dir("one_rerun_block");
  const std::string s = scenario_with_block(dir);
  // Grid values, an entry param, the block's own value kept (simulations 7 is
  // what `run` picks by itself there, so it must not be needed) and one taken away.
  expect_rerun_commands_reproduce(dir,
                                  "scenarios: [" + s + "]\nseeds: [3]\nplanners:\n"
                                  "  - {name: mcts, params: {c: 3}, grid: {simulations: [7, 100]}, max_steps: 10}\n"
                                  "  - {name: mcts_vo_tree, label: other, max_steps: 10}\n",
                                  3);
  const Sweep sw = load_sweep(dir / "spec.yaml");
  // On the block's planner, its value is what run picks: not repeated; the default is.
  EXPECT_EQ(rerun_command(sw.cells[0]).find("simulations"), std::string::npos) << rerun_command(sw.cells[0]);
  EXPECT_NE(rerun_command(sw.cells[1]).find("--set simulations=100"), std::string::npos) << rerun_command(sw.cells[1]);
}

TEST(OneEpisode, RerunCommandOfAnOverriddenAndAPlaybackCellReproducesIt) {
  ScratchDir dir("one_rerun_playback");
  const std::string obstacles = std::string(VOMCTS_SOURCE_DIR) + "/../shared/paper/obstacles";
  std::string spec = "scenarios:\n  - {file: " + test::paper_scenario() +
                     ", name: lagged, overrides: {episode: {sensing_latency: 1}}}\n";
  std::size_t cells = 2;
  if (fs::is_regular_file(obstacles + "/obs_03.csv")) {
    spec += "  - {file: " + std::string(VOMCTS_SOURCE_DIR) + "/scenarios/playback_obs00.yaml, name: playback, playback: '" +
            obstacles + "/obs_{seed:02}.csv', overrides: {episode: {collision: step_end}}}\n";
    cells = 4;
  }
  spec += "seeds: [3, 5]\nplanners: [vo_planner]\noverrides: {episode: {max_steps: 15}}\n";
  expect_rerun_commands_reproduce(dir, spec, cells);
  const Sweep sw = load_sweep(dir / "spec.yaml");
  EXPECT_NE(rerun_command(sw.cells[0]).find("--override"), std::string::npos) << rerun_command(sw.cells[0]);
}

// --override is a new reader: bad overrides are one located error, exit 1, no output.
TEST(OneEpisode, BadOverridesAreOneLineErrorsAndWriteNothing) {
  ScratchDir dir("one_override_bad");
  const std::pair<std::string, std::string> cases[] = {
      {"'[1, 2]'", "--override[0]: expected a YAML map"},
      {"''", "--override[0]: expected a YAML map"},
      {"'{a: 1, a: 2}'", "--override[0]:1:8: a: duplicate key"},
      {"'{episode: {max_steps: -5}}'", "with --override merged"},
      {"'{episode: {max_steps: [}'", "--override[0]"},
  };
  for (const auto& [text, needle] : cases) {
    const auto [out, rc] = test::shell(std::string(VOMCTS_BINARY) + " run " + test::paper_scenario() +
                                       " --planner stop --max-steps 2 --out " + dir / "r.json" + " --override " + text);
    EXPECT_EQ(rc, 1) << text << "\n" << out;
    EXPECT_NE(out.find(needle), std::string::npos) << text << "\n" << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_FALSE(fs::exists(dir / "r.json")) << text;
  }
}

#ifdef VOMCTS_EXAMPLE_PLUGIN
TEST(OneEpisode, RerunCommandOfAPluginCellReproducesIt) {
  ScratchDir dir("one_rerun_plugin");
  expect_rerun_commands_reproduce(dir,
                                  "plugins: [" + std::string(VOMCTS_EXAMPLE_PLUGIN) + "]\nscenarios: [" +
                                      test::paper_scenario() + "]\nseeds: [3, 5]\nplanners: [potential_field]\n"
                                      "overrides: {episode: {max_steps: 20}}\n",
                                  2);
}
#endif

}  // namespace
}  // namespace vomcts
