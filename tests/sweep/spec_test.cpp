// Sweep specs: expansion into cells (keys, grids, seeds, overrides, playback),
// sharding, and errors that name file:line:col and the field.
#include "sweep/spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "sweep_fixture.hpp"

namespace vomcts {
namespace {

using test::paper_scenario;

Sweep parse(const std::string& yaml) { return parse_sweep(yaml, "spec.yaml", "."); }

TEST(SweepSpec, ExpandsScenariosPlannersGridsAndSeedsInSpecOrder) {
  const Sweep s = parse(test::tiny_spec());
  ASSERT_EQ(s.cells.size(), 12u);  // 2 planners x 2 grid points x 3 seeds
  EXPECT_EQ(s.cells[0].key, "paper/mcts_vo_tree/simulations=5/3");
  EXPECT_EQ(s.cells[1].key, "paper/mcts_vo_tree/simulations=5/1");
  EXPECT_EQ(s.cells[3].key, "paper/mcts_vo_tree/simulations=10/3");
  EXPECT_EQ(s.cells[6].key, "paper/mcts/simulations=5/3");
  EXPECT_EQ(s.cells[11].key, "paper/mcts/simulations=10/2");
  EXPECT_EQ(s.cells[3].params().integer("simulations"), 10);
  EXPECT_EQ(s.cells[3].grid().at("simulations"), "10");
  EXPECT_EQ(s.cells[6].group->max_steps, 60);
  EXPECT_EQ(s.cells[0].group->max_steps, 0);
  EXPECT_EQ(s.cells[1].seed, 1u);
  EXPECT_EQ(s.cells[1].seed_index, 1);
  std::set<std::string> keys;
  for (const Cell& c : s.cells) EXPECT_TRUE(keys.insert(c.key).second) << c.key;
  // One scenario object serves every cell of an entry without playback.
  EXPECT_EQ(s.cells[0].group->world.get(), s.cells[11].group->world.get());
  EXPECT_EQ(s.report.x, "simulations");  // the only grid parameter
  ASSERT_EQ(s.planners.size(), 2u);
  EXPECT_TRUE(s.planners[1].has_x);
}

// A cell is its key, its grid point's index and its seed; what the entry's
// cells share is held once (10^6 cells must plan in the memory budget).
TEST(SweepSpec, CellsShareTheirEntryAndDecodeTheirGridPoint) {
  const Sweep s = parse("scenarios: [" + paper_scenario() +
                        "]\nseeds: [7, 8]\nplanners:\n  - name: mcts\n    params: {depth: 4}\n"
                        "    grid: {simulations: [5, 10, 20], c: [1, 2]}\n");
  ASSERT_EQ(s.cells.size(), 12u);  // 3 x 2 grid points x 2 seeds, last axis fastest, seeds innermost
  for (const Cell& c : s.cells) EXPECT_EQ(c.group.get(), s.cells[0].group.get()) << c.key;
  EXPECT_EQ(s.cells[2].key, "paper/mcts/simulations=5,c=2/7");
  EXPECT_EQ(s.cells[11].key, "paper/mcts/simulations=20,c=2/8");
  const std::map<std::string, std::string> point{{"c", "2"}, {"simulations", "20"}};
  EXPECT_EQ(s.cells[11].grid(), point);
  const Params p = s.cells[11].params();
  EXPECT_EQ(p.integer("simulations"), 20);
  EXPECT_EQ(p.real("c"), 2.0);
  EXPECT_EQ(p.integer("depth"), 4);  // the entry's fixed params stay under the grid's
  EXPECT_EQ(s.cells[4].params().integer("simulations"), 10);
  std::set<std::uint64_t> configs;
  for (const Cell& c : s.cells) configs.insert(c.config);
  EXPECT_EQ(configs.size(), 6u);  // one per grid point: seeds share it
  EXPECT_EQ(s.cells[10].config, s.cells[11].config);
  EXPECT_EQ(s.cells[0].config_text().size(), 16u);
}

// Configs decide whether old rows resume, so they must not drift with code
// that does not change results. These are the configs of rows that
// `experiments/robots.yaml` wrote (runs of 2026-12-15 before the cells were
// made compact, and before a display change of numbers moved nmpc's).
TEST(SweepSpec, ConfigsOfEarlierSweepsStayTheSame) {
  const Sweep s = parse("scenarios: [" + paper_scenario() +
                        "]\nseeds: [0]\nplanners:\n  - name: mcts_vo_tree\n    grid: {simulations: [20, 100]}\n"
                        "  - nmpc\n");
  ASSERT_EQ(s.cells.size(), 3u);
  EXPECT_EQ(s.cells[0].key, "paper/mcts_vo_tree/simulations=20/0");
  EXPECT_EQ(s.cells[0].config_text(), "06eea28ff97211ef");
  EXPECT_EQ(s.cells[1].config_text(), "4c070d01197cc63e");
  EXPECT_EQ(s.cells[2].key, "paper/nmpc/-/0");
  EXPECT_EQ(s.cells[2].config_text(), "cb353516a9a06071");
}

// The command an error message offers must rerun exactly the failed cell.
TEST(SweepSpec, RerunCommandNamesEverySettingOfTheCell) {
  const Sweep s = parse("scenarios: [" + paper_scenario() +
                        "]\nseeds: [3]\nplanners:\n  - name: mcts\n    params: {c: 5}\n"
                        "    grid: {simulations: [5, 10]}\n    max_steps: 60\n");
  ASSERT_EQ(s.cells.size(), 2u);
  const std::string cmd = rerun_command(s.cells[1]);
  for (const std::string part : {"vomcts run " + paper_scenario() + " --planner mcts", std::string(" --set c=5"),
                                 std::string(" --set simulations=10"), std::string(" --seed 3"),
                                 std::string(" --max-steps 60")})
    EXPECT_NE(cmd.find(part), std::string::npos) << part << " in " << cmd;
  EXPECT_EQ(cmd.find("simulations=5"), std::string::npos) << cmd;
  EXPECT_EQ(cmd.find("--set depth"), std::string::npos) << cmd;  // defaults are not repeated
}

TEST(SweepSpec, ConfigChangesWithWhatDecidesTheResultOnly) {
  const Sweep a = parse(test::tiny_spec());
  const Sweep b = parse(test::tiny_spec());
  for (std::size_t i = 0; i < a.cells.size(); ++i) EXPECT_EQ(a.cells[i].config, b.cells[i].config);
  // The same planner and seed with other parameters or step limits: other configs.
  EXPECT_NE(a.cells[0].config, a.cells[3].config);
  std::string capped = test::tiny_spec();
  capped.replace(capped.find("max_steps: 60"), 13, "max_steps: 61");
  EXPECT_NE(a.cells[6].config, parse(capped).cells[6].config);
  EXPECT_EQ(a.cells[0].config, parse(capped).cells[0].config);
  // Seeds are part of the key, not of the config.
  EXPECT_EQ(a.cells[0].config, a.cells[1].config);
  // An override changes the scenario and so the config.
  const Sweep c = parse(test::tiny_spec() + "overrides: {episode: {collision: step_end}}\n");
  EXPECT_NE(a.cells[0].config, c.cells[0].config);
  EXPECT_EQ(c.cells[0].group->world->episode.collision, CollisionMode::step_end);
  EXPECT_EQ(a.cells[0].group->world->episode.collision, CollisionMode::contact);
}

TEST(SweepSpec, SeedForms) {
  const std::string head = "scenarios: [" + paper_scenario() + "]\nplanners: [stop]\n";
  EXPECT_EQ(parse(head + "seeds: {from: 5, count: 3}\n").cells.back().seed, 7u);
  EXPECT_EQ(parse(head + "seeds: {from: 5, to: 9}\n").cells.size(), 5u);
  EXPECT_EQ(parse(head + "seeds: [9, 4]\n").cells[1].seed, 4u);
  // A planner entry may run on its own seeds (the reference ran NMPC on 3).
  const Sweep s = parse("scenarios: [" + paper_scenario() +
                        "]\nseeds: {from: 0, count: 10}\nplanners:\n  - stop\n  - {name: straight, "
                        "seeds: [0, 1]}\n");
  EXPECT_EQ(s.cells.size(), 12u);
}

TEST(SweepSpec, GridIsACartesianProductLastKeyFastest) {
  const Sweep s = parse("scenarios: [" + paper_scenario() +
                        "]\nseeds: [1]\nplanners:\n  - {name: mcts, params: {c: 5}, grid: "
                        "{simulations: [10, 20], vo_geometry: [endpoint, cone]}}\n");
  ASSERT_EQ(s.cells.size(), 4u);
  EXPECT_EQ(s.cells[0].key, "paper/mcts/simulations=10,vo_geometry=endpoint/1");
  EXPECT_EQ(s.cells[1].key, "paper/mcts/simulations=10,vo_geometry=cone/1");
  EXPECT_EQ(s.cells[2].key, "paper/mcts/simulations=20,vo_geometry=endpoint/1");
  EXPECT_EQ(s.cells[3].params().text("vo_geometry"), "cone");
  EXPECT_EQ(s.cells[3].params().real("c"), 5.0);  // fixed params apply to every point
  EXPECT_EQ(s.report.x, "");  // two grid keys: no default x axis
}

TEST(SweepSpec, ScenarioOverridesMergeIntoTheFile) {
  const Sweep s = parse("scenarios:\n  - file: " + paper_scenario() +
                        "\n    name: lagged\n    overrides: {episode: {sensing_latency: 1}, robot: "
                        "{max_speed: 0.25}}\nseeds: [1]\nplanners: [stop]\n");
  const Scenario& sc = *s.cells[0].group->world;
  EXPECT_EQ(s.cells[0].group->scenario, "lagged");
  EXPECT_EQ(sc.episode.sensing_latency, 1);
  EXPECT_DOUBLE_EQ(sc.robot.max_speed, 0.25);
  // Everything the override leaves alone is the file's.
  EXPECT_EQ(sc.groups.size(), 1u);
  EXPECT_EQ(sc.groups[0].count, 40);
  EXPECT_DOUBLE_EQ(sc.robot.min_speed, -0.1);
  EXPECT_TRUE(s.cells[0].group->overridden);
}

TEST(SweepSpec, PlaybackGivesEachSeedItsFileAndSkipsAbsentOnes) {
  test::ScratchDir dir("playback");
  // Two tiny trajectory files for seeds 0 and 1; seed 2 has none.
  test::write_text(dir / "obs_00.csv", "step,id,x,y\n0,0,5,5\n1,0,5.1,5\n");
  test::write_text(dir / "obs_01.csv", "step,id,x,y\n0,0,6,6\n1,0,6.1,6\n0,1,3,7\n");
  const std::string spec = "scenarios:\n  - file: " + paper_scenario() +
                           "\n    playback: obs_{seed:02}.csv\n    if_missing: skip\n    overrides: "
                           "{episode: {collision: step_end}}\nseeds: [0, 1, 2]\nplanners: [stop]\n";
  const Sweep s = parse_sweep(spec, "spec.yaml", dir.path().string());
  ASSERT_EQ(s.cells.size(), 2u);
  EXPECT_EQ(s.cells[0].group->world->obstacles.size(), 1u);
  EXPECT_EQ(s.cells[1].group->world->obstacles.size(), 2u);
  EXPECT_TRUE(s.cells[0].group->world->groups.empty());  // the file's generated obstacles are replaced
  EXPECT_EQ(s.cells[0].group->world->episode.collision, CollisionMode::step_end);
  EXPECT_NE(s.cells[0].config, s.cells[1].config);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("1 of 3 obstacle files not found"), std::string::npos) << s.notes[0];
  EXPECT_NE(s.notes[0].find("obs_02.csv"), std::string::npos) << s.notes[0];
  // Without if_missing: skip an absent file is an error naming it.
  std::string strict = spec;
  strict.replace(strict.find("    if_missing: skip\n"), 21, "");
  try {
    parse_sweep(strict, "spec.yaml", dir.path().string());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("spec.yaml:3:15: scenarios[0].playback"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("obs_02.csv"), std::string::npos) << e.what();
  }
}

TEST(SweepSpec, PlaybackPathIsTheSpecsWhenScenarioAndSpecLiveApartAndTheSpecPathIsRelative) {
  // experiments/paper_playback.yaml's layout: the spec in one folder, the
  // scenario in another, the obstacle files in a third, the spec named by a
  // relative path (as a user types it from the repository root).
  test::ScratchDir dir("playback_apart");
  std::filesystem::create_directories(dir / "exp");
  std::filesystem::create_directories(dir / "scen");
  std::filesystem::create_directories(dir / "obs");
  std::filesystem::copy_file(paper_scenario(), dir / "scen/paper.yaml");
  test::write_text(dir / "obs/obs_00.csv", "step,id,x,y\n0,0,5,5\n1,0,5.1,5\n");
  const std::string spec = "scenarios:\n  - file: ../scen/paper.yaml\n    playback: ../obs/obs_{seed:02}.csv\n"
                           "    overrides: {episode: {collision: step_end}}\nseeds: [0]\nplanners: [stop]\n";
  const auto old_cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  Sweep relative;
  try {
    relative = parse_sweep(spec, "exp/spec.yaml", "exp");
  } catch (...) {
    std::filesystem::current_path(old_cwd);
    throw;
  }
  std::filesystem::current_path(old_cwd);
  ASSERT_EQ(relative.cells.size(), 1u);
  EXPECT_EQ(relative.cells[0].group->world->obstacles.size(), 1u);
  // The same spec read by its absolute path, from elsewhere, is the same cell:
  // the resume key does not depend on where the user stood.
  const Sweep absolute = parse_sweep(spec, "spec.yaml", dir / "exp");
  ASSERT_EQ(absolute.cells.size(), 1u);
  EXPECT_EQ(relative.cells[0].config, absolute.cells[0].config);
}

TEST(SweepSpec, PlaybackPatternsPadTheSeedAndRefuseMalformedFields) {
  test::ScratchDir dir("seed_patterns");
  test::write_text(dir / "a_7.csv", "step,id,x,y\n0,0,5,5\n");
  test::write_text(dir / "b_007.csv", "step,id,x,y\n0,0,6,6\n0,1,3,3\n");
  auto spec = [](const std::string& a, const std::string& b) {
    return "scenarios:\n  - {name: a, file: " + paper_scenario() + ", playback: '" + a +
           "'}\n  - {name: b, file: " + paper_scenario() + ", playback: '" + b +
           "'}\nseeds: [7]\nplanners: [stop]\n";
  };
  const Sweep s = parse_sweep(spec("a_{seed}.csv", "b_{seed:03}.csv"), "spec.yaml", dir.path().string());
  ASSERT_EQ(s.cells.size(), 2u);
  EXPECT_EQ(s.cells[0].group->world->obstacles.size(), 1u);
  EXPECT_EQ(s.cells[1].group->world->obstacles.size(), 2u);
  EXPECT_EQ(parse_sweep(spec("a_{seed}.csv", "b_{seed:3}.csv"), "spec.yaml", dir.path().string())
                .cells.size(),
            2u);
  // A width of 1e9 once meant a gigabyte of zeros; a field that is not one
  // of the two forms is named, not left in the file name.
  for (const char* bad : {"b_{seed:0999999999}.csv", "b_{seed:21}.csv", "b_{seed:x}.csv",
                          "b_{seed.csv", "b_{seed}_{seed:}.csv", "b.csv"}) {
    try {
      parse_sweep(spec("a_{seed}.csv", bad), "spec.yaml", dir.path().string());
      FAIL() << "expected an error for " << bad;
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("spec.yaml:3:"), std::string::npos) << msg;
      EXPECT_NE(msg.find("scenarios[1].playback"), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::string(bad) == "b.csv" ? "needs {seed}" : "malformed field"),
                std::string::npos)
          << msg;
    }
  }
}

TEST(SweepSpec, ACellCountOfMillionsIsAnErrorNotAnAllocation) {
  const std::string spec = "scenarios: [" + paper_scenario() +
                           "]\nseeds: {from: 0, count: 200000}\nplanners:\n  - name: mcts\n    grid: "
                           "{simulations: [1, 2, 3], c: [1, 2]}\n";
  try {
    parse(spec);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("spec.yaml:4:5: planners[0]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("more than 1000000 cells"), std::string::npos) << msg;
  }
}

TEST(SweepSpec, ShardsPartitionTheCellsDeterministically) {
  const Sweep s = parse(test::tiny_spec());
  std::multiset<std::string> seen;
  for (int i = 1; i <= 5; ++i)
    for (const Cell* c : shard_cells(s.cells, i, 5)) seen.insert(c->key);
  ASSERT_EQ(seen.size(), s.cells.size());
  for (const Cell& c : s.cells) EXPECT_EQ(seen.count(c.key), 1u) << c.key;
  EXPECT_EQ(shard_cells(s.cells, 2, 5)[0]->key, s.cells[1].key);
  EXPECT_EQ(shard_cells(s.cells, 2, 5)[1]->key, s.cells[6].key);
  EXPECT_EQ(parse_shard("3/8"), std::make_pair(3, 8));
  for (const char* bad : {"0/4", "5/4", "1", "a/b", "1/0", "-1/3"})
    EXPECT_THROW(parse_shard(bad), Error) << bad;
}

struct BadSpec {
  const char* yaml;  // after "scenarios: [paper.yaml]\n" when prefixed
  bool prefixed;
  const char* where;  // "line:col: field" the message must contain
  const char* what;
};

class BadSweepSpec : public testing::TestWithParam<BadSpec> {};

TEST_P(BadSweepSpec, ErrorNamesFileLineColumnAndField) {
  const BadSpec& c = GetParam();
  const std::string yaml = (c.prefixed ? "scenarios: [" + paper_scenario() + "]\n" : "") + c.yaml;
  try {
    parse(yaml);
    FAIL() << "expected an error for:\n" << yaml;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(std::string("spec.yaml:") + c.where), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
  }
}

const BadSpec kBadSpecs[] = {
    {"seeds: [1]\nplanners: [nosuch]\n", true, "3:12: planners[0].name", "unknown planner 'nosuch'"},
    {"seeds: [1]\nplanners:\n  - {name: straight, grid: {slow_down: [true, maybe]}}\n", true,
     "4:47: planners[0].grid.slow_down[1]", "not true or false"},
    {"seeds: [1]\nplanners:\n  - {name: straight, grid: {speed: [1]}}\n", true,
     "4:37: planners[0].grid.speed[0]", "unknown parameter 'speed'"},
    {"seeds: [1]\nplanners:\n  - {name: straight, params: {slow_down: 3}}\n", true,
     "4:42: planners[0].params.slow_down", "not true or false"},
    {"seeds: [1]\nplanners:\n  - {name: straight, grid: {slow_down: []}}\n", true,
     "4:40: planners[0].grid.slow_down", "non-empty list"},
    {"seeds: [1, 1]\nplanners: [stop]\n", true, "2:8: seeds", "seed 1 listed twice"},
    {"seeds: {from: 3}\nplanners: [stop]\n", true, "2:8: seeds", "exactly one of to"},
    {"seeds: [-2]\nplanners: [stop]\n", true, "2:9: seeds[0]", "out of range"},
    {"planners: [stop]\n", true, "1:1: seeds", "missing"},
    {"seeds: [1]\nplanners: [stop, stop]\n", true, "3:18: planners[1]", "label 'stop' used twice"},
    {"seeds: [1]\nplaners: [stop]\n", true, "3:1: planers", "unknown key"},
    {"seeds: [1]\nplanners: [stop]\nreport: {x: simulations}\n", true, "4:13: report.x",
     "not a grid parameter"},
    {"seeds: [1]\nplanners: [stop]\nreport: {figures: [{name: f, planners: [mcts]}]}\n", true,
     "4:41: report.figures[0].planners", "no planner entry is labelled 'mcts'"},
    {"scenarios: [nosuch.yaml]\nseeds: [1]\nplanners: [stop]\n", false, "1:13: scenarios[0]",
     "not found"},
    {"seeds: [1]\nplanners: [stop, straight]\nreport: {figures: [{name: a_metric, planners: [stop]},"
     " {name: a, planners: [straight], metric: success}]}\n",
     true, "4:63: report.figures[1].name", "would write a_metric_success.png, as report.figures[0] ('a_metric') does"},

    {"seeds: [1]\nplanners: [stop]\noverrides: {episode: {collision: sometimes}}\n", true,
     "4:34: episode.collision", "not one of contact | step_end"},
    {"seeds: [1]\nplanners: [stop]\noverrides: {robot: {start: [20, 20]}}\n", true,
     "4:28: robot.start", "not inside the map"},
    {"seeds: [1]\nplanners: [{name: stop, label: a/b}]\n", true, "3:32: planners[0].label",
     "letters, digits"},
    {"seeds: [1\nplanners: [stop]\n", true, "3:9: (syntax)", "end of sequence"},
};

INSTANTIATE_TEST_SUITE_P(Malformed, BadSweepSpec, testing::ValuesIn(kBadSpecs),
                         [](const auto& info) { return "case" + std::to_string(info.index); });

}  // namespace
}  // namespace vomcts

namespace vomcts {
namespace {

TEST(SweepSpec, ShippedSpecsLoadAndExpandToThePaperProtocol) {
  const std::string dir = std::string(VOMCTS_SOURCE_DIR) + "/experiments/";
  const Sweep paper = load_sweep(dir + "paper.yaml");
  // 4 MCTS variants x 6 m + vo_planner + 4 baselines, 50 seeds each.
  EXPECT_EQ(paper.cells.size(), (4u * 6u + 5u) * 50u);
  EXPECT_TRUE(paper.notes.empty());
  EXPECT_EQ(paper.report.x, "simulations");
  EXPECT_EQ(paper.report.figures.size(), 3u);
  std::set<std::string> planners;
  for (const Cell& c : paper.cells) planners.insert(c.group->planner_name);
  for (const char* p : {"mcts", "mcts_vo_tree", "mcts_vo_rollout", "mcts_vo2", "vo_planner", "dwa",
                        "nmpc", "nmpc_reference"})
    EXPECT_TRUE(planners.count(p)) << p;
  EXPECT_EQ(load_sweep(dir + "smoke.yaml").cells.size(), (4u * 3u + 5u) * 10u);
  EXPECT_EQ(load_sweep(dir + "semantics.yaml").cells.size(), 4u * 5u * 50u);

  // The playback spec reads the reference's files beside the repository, and
  // skips (with a note per scenario) when they are not there.
  const Sweep playback = load_sweep(dir + "paper_playback.yaml");
  if (std::filesystem::exists(std::string(VOMCTS_SOURCE_DIR) + "/../shared/paper/obstacles/obs_49.csv")) {
    EXPECT_EQ(playback.cells.size(), 2u * 29u * 50u);
    EXPECT_TRUE(playback.notes.empty());
    EXPECT_EQ(playback.cells[0].group->world->episode.collision, CollisionMode::step_end);
  } else {
    EXPECT_TRUE(playback.cells.empty());
    ASSERT_EQ(playback.notes.size(), 2u);
    EXPECT_NE(playback.notes[0].find("50 of 50 obstacle files not found"), std::string::npos)
        << playback.notes[0];
  }
}

}  // namespace
}  // namespace vomcts
