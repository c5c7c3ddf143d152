// Behaviour gates of the paper's planners in full episodes (sim/): safety
// on static obstacles, success and safety on paper.yaml, and on the
// reference's own obstacle motion (playback of obs_00..19, step-end
// collisions). Episodes run in parallel over seeds; every count is printed
// and recorded as a test property.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "planners/registry.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace vomcts {
namespace {

struct Tally {
  int episodes = 0;
  int success = 0;
  int collision = 0;        ///< episodes that ended in a collision (any)
  int moving_collision = 0; ///< ... with the robot moving (the paper's collision rate)
  int out_of_bounds = 0;
  int timeout = 0;
};

/// Runs `planner` with `params` (name=value) on each scenario for each seed,
/// in parallel on the machine's cores.
Tally run_all(const std::vector<const Scenario*>& scenarios, const std::string& planner,
              const std::vector<std::string>& params, int seeds) {
  struct Job {
    const Scenario* scenario;
    std::uint64_t seed;
  };
  std::vector<Job> jobs;
  for (const Scenario* s : scenarios)
    for (int seed = 1; seed <= seeds; ++seed) jobs.push_back({s, static_cast<std::uint64_t>(seed)});
  std::vector<EpisodeSummary> summaries(jobs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    Params p = default_params(planner);
    for (const std::string& a : params) p.set_assignment(a);
    const auto instance = make_planner(planner, p);
    for (std::size_t j; (j = next.fetch_add(1)) < jobs.size();) {
      RunOptions options;
      options.planner_name = planner;
      options.planner_params = p;
      options.seed = jobs[j].seed;
      options.keep_steps = false;
      summaries[j] = run_episode(*jobs[j].scenario, *instance, options).summary;
    }
  };
  const unsigned threads = std::max(2u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  Tally tally;
  for (const EpisodeSummary& s : summaries) {
    ++tally.episodes;
    tally.success += s.outcome == Outcome::success;
    tally.collision += s.outcome == Outcome::collision;
    tally.moving_collision += s.outcome == Outcome::collision && s.collided_while_moving;
    tally.out_of_bounds += s.outcome == Outcome::out_of_bounds;
    tally.timeout += s.outcome == Outcome::timeout;
  }
  return tally;
}

void report(const std::string& what, const Tally& t) {
  std::printf("[ counts   ] %s: %d episodes, %d success, %d collision (%d moving), %d out of "
              "bounds, %d timeout\n",
              what.c_str(), t.episodes, t.success, t.collision, t.moving_collision,
              t.out_of_bounds, t.timeout);
  ::testing::Test::RecordProperty(what + "_success", t.success);
  ::testing::Test::RecordProperty(what + "_collision", t.collision);
  ::testing::Test::RecordProperty(what + "_moving_collision", t.moving_collision);
}

Scenario scenario(const std::string& file) {
  return load_scenario(std::string(VOMCTS_SOURCE_DIR) + "/scenarios/" + file);
}

/// The reference's obstacle files: ../shared beside the checkout (main), or
/// two levels up from a worktree under wt/.
std::string paper_obstacles_dir() {
  for (const char* up : {"/../shared/paper/obstacles", "/../../shared/paper/obstacles"}) {
    const std::string dir = std::string(VOMCTS_SOURCE_DIR) + up;
    if (std::filesystem::exists(dir + "/obs_00.csv")) return dir;
  }
  return "";
}

TEST(Behaviour, StaticObstaclesVoPlannersNeverCollide) {
  const Scenario s = scenario("static.yaml");
  for (const auto& [planner, params] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"mcts_vo_tree", {}}, {"mcts_vo2", {"simulations=50"}}, {"vo_planner", {}}}) {
    const Tally t = run_all({&s}, planner, params, 100);
    report("static_" + planner, t);
    EXPECT_EQ(t.collision, 0) << planner;
    EXPECT_EQ(t.out_of_bounds, 0) << planner;
  }
}

TEST(Behaviour, StaticObstaclesPlainMctsCollides) {
  // Observed: 5 of 100 episodes end in a collision at m = 10 (see
  // docs/planners.md); the bound leaves room for changes in the random
  // streams but not for a planner that never hits anything.
  const Scenario s = scenario("static.yaml");
  const Tally t = run_all({&s}, "mcts", {"simulations=10"}, 100);
  report("static_mcts_m10", t);
  EXPECT_GE(t.collision + t.out_of_bounds, 2);
}

TEST(Behaviour, PaperDomainMctsVoTreeReachesTheGoalSafely) {
  const Scenario s = scenario("paper.yaml");
  const Tally tree = run_all({&s}, "mcts_vo_tree", {"simulations=50"}, 20);
  const Tally plain = run_all({&s}, "mcts", {"simulations=50"}, 20);
  report("paper_mcts_vo_tree_m50", tree);
  report("paper_mcts_m50", plain);
  EXPECT_GE(tree.success, 12);
  EXPECT_EQ(tree.moving_collision, 0);
  EXPECT_GT(plain.collision, tree.collision);
}

TEST(Behaviour, ReferenceObstacleMotionMctsVoTreeAtM10) {
  const std::string dir = paper_obstacles_dir();
  ASSERT_FALSE(dir.empty()) << "the reference's obstacle files are missing";
  std::vector<Scenario> scenarios;
  for (int i = 0; i < 20; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "obs_%02d.csv", i);
    scenarios.push_back(parse_scenario(
        "name: playback\n"
        "map: {width: 10, height: 10}\n"
        "robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9], min_speed: -0.1}\n"
        "obstacles:\n"
        "  - {playback: " + dir + "/" + name + ", radius: 0.2, max_speed: 0.2}\n"
        "episode: {dt: 1.0, substeps: 20, max_steps: 1000, collision: step_end, seed: 1}\n",
        name));
  }
  std::vector<const Scenario*> all;
  for (const Scenario& s : scenarios) all.push_back(&s);
  const Tally t = run_all(all, "mcts_vo_tree", {"simulations=10"}, 1);
  report("playback_mcts_vo_tree_m10", t);
  EXPECT_GE(t.success, 14);  // the reference: 17 of 20
  EXPECT_EQ(t.moving_collision, 0);
}

TEST(Behaviour, EpisodeHashIsStable) {
  const Scenario s = scenario("paper.yaml");
  for (const char* planner : {"mcts_vo_tree", "mcts_vo2", "vo_planner"}) {
    Params p = default_params(planner);
    if (p.has("simulations")) p.set("simulations", "20");
    RunOptions options;
    options.planner_name = planner;
    options.planner_params = p;
    options.seed = 3;
    options.max_steps = 40;
    const auto a = make_planner(planner, p);
    const auto b = make_planner(planner, p);
    const EpisodeRecord first = run_episode(s, *a, options);
    const EpisodeRecord again = run_episode(s, *a, options);  // reused planner, reset()
    const EpisodeRecord fresh = run_episode(s, *b, options);
    EXPECT_EQ(first.summary.hash, again.summary.hash) << planner;
    EXPECT_EQ(first.summary.hash, fresh.summary.hash) << planner;
    EXPECT_GT(first.summary.steps, 5) << planner;
  }
}

}  // namespace
}  // namespace vomcts
