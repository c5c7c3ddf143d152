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
#include "tests/sim/paper_files.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {
namespace {

struct Tally {
  int episodes = 0;
  int success = 0;
  int collision = 0;        ///< episodes that ended in a collision (any)
  int moving_collision = 0; ///< ... with the robot moving (the paper's collision rate)
  int out_of_bounds = 0;
  int timeout = 0;
  /// ... in a step where nothing was VO-safe and vo_fallback=escape moved the
  /// robot: the collisions while moving that VO's guarantee does not cover.
  int escape_collision = 0;
  std::vector<std::uint64_t> hashes;  ///< per episode, in job order
};

/// Forwards to a planner and remembers whether its last decision was escape's.
class Watched final : public Planner {
 public:
  explicit Watched(std::unique_ptr<Planner> inner) : inner_(std::move(inner)) {}
  const std::string& name() const override { return inner_->name(); }
  void reset() override {
    inner_->reset();
    escaped_ = false;
  }
  PlanResult plan(const Snapshot& snapshot, Rng& rng) override {
    PlanResult r = inner_->plan(snapshot, rng);
    const double* escape = r.stats.scalars.find(plan_stat::escape_actions);
    escaped_ = escape && *escape > 0.0 && r.action.speed != 0.0;
    return r;
  }
  bool escaped() const { return escaped_; }

 private:
  std::unique_ptr<Planner> inner_;
  bool escaped_ = false;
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
  std::vector<char> escaped(jobs.size(), 0);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    Params p = default_params(planner);
    for (const std::string& a : params) p.set_assignment(a);
    Watched instance(make_planner(planner, p));
    for (std::size_t j; (j = next.fetch_add(1)) < jobs.size();) {
      RunOptions options;
      options.planner_name = planner;
      options.planner_params = p;
      options.seed = jobs[j].seed;
      options.keep_steps = false;
      summaries[j] = run_episode(*jobs[j].scenario, instance, options).summary;
      escaped[j] = instance.escaped();  // the decision of the last step
    }
  };
  const unsigned threads = std::max(2u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  Tally tally;
  for (std::size_t j = 0; j < summaries.size(); ++j) {
    const EpisodeSummary& s = summaries[j];
    ++tally.episodes;
    tally.escape_collision += s.outcome == Outcome::collision && escaped[j];
    tally.hashes.push_back(s.hash);
    tally.success += s.outcome == Outcome::success;
    tally.collision += s.outcome == Outcome::collision;
    tally.moving_collision += s.outcome == Outcome::collision && s.collided_while_moving;
    tally.out_of_bounds += s.outcome == Outcome::out_of_bounds;
    tally.timeout += s.outcome == Outcome::timeout;
  }
  return tally;
}

void report(const std::string& what, const Tally& t) {
  std::printf("[ counts   ] %s: %d episodes, %d success, %d collision (%d moving, %d of them "
              "escaping), %d out of bounds, %d timeout\n",
              what.c_str(), t.episodes, t.success, t.collision, t.moving_collision,
              t.escape_collision, t.out_of_bounds, t.timeout);
  ::testing::Test::RecordProperty(what + "_success", t.success);
  ::testing::Test::RecordProperty(what + "_collision", t.collision);
  ::testing::Test::RecordProperty(what + "_moving_collision", t.moving_collision);
  ::testing::Test::RecordProperty(what + "_escape_collision", t.escape_collision);
}

Scenario scenario(const std::string& file) {
  return load_scenario(std::string(VOMCTS_SOURCE_DIR) + "/scenarios/" + file);
}

/// The reference's obstacle files found in `dir` (test::paper_obstacles_dir())
/// as playback scenarios with step-end collisions; files missing from it are
/// left out, for the caller to count.
std::vector<Scenario> reference_playbacks(const std::string& dir) {
  std::vector<Scenario> scenarios;
  for (int i = 0; i < 20; ++i) {
    const std::string name = test::paper_obstacles_file(i);
    if (!std::filesystem::exists(dir + "/" + name)) continue;
    scenarios.push_back(parse_scenario(
        "name: playback\n"
        "map: {width: 10, height: 10}\n"
        "robot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9], min_speed: -0.1}\n"
        "obstacles:\n"
        "  - {playback: " + dir + "/" + name + ", radius: 0.2, max_speed: 0.2}\n"
        "episode: {dt: 1.0, substeps: 20, max_steps: 1000, collision: step_end, seed: 1}\n",
        name));
  }
  return scenarios;
}

std::vector<const Scenario*> pointers(const std::vector<Scenario>& scenarios) {
  std::vector<const Scenario*> out;
  for (const Scenario& s : scenarios) out.push_back(&s);
  return out;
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
    // The other fallback (the default is stop): escape must not collide
    // either. Among static obstacles no move beats standing still
    // (planners/vo/escape.hpp), so the episodes are the very same.
    std::vector<std::string> escape = params;
    escape.push_back("vo_fallback=escape");
    const Tally e = run_all({&s}, planner, escape, 100);
    report("static_" + planner + "_escape", e);
    EXPECT_EQ(e.collision, 0) << planner;
    EXPECT_EQ(e.out_of_bounds, 0) << planner;
    EXPECT_EQ(e.hashes, t.hashes) << planner;
  }
}

TEST(Behaviour, StaticObstaclesPlainMctsCollides) {
  // Observed: 5 of 100 episodes end in a collision at m = 10 (see
  // docs/planners.md); the bound leaves room for changes in the random
  // streams but not for a planner that never hits anything.
  const Scenario s = scenario("static.yaml");
  const Tally t = run_all({&s}, "mcts", {"simulations=10"}, 100);
  report("static_mcts_m10", t);
  EXPECT_GE(t.collision, 2);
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
  const std::string dir = test::paper_obstacles_dir();
  if (dir.empty()) GTEST_SKIP() << test::paper_obstacles_missing();
  const std::vector<Scenario> scenarios = reference_playbacks(dir);
  ASSERT_EQ(scenarios.size(), 20u) << "obs_00..obs_19.csv are not all in " << dir;
  const std::vector<const Scenario*> all = pointers(scenarios);
  const Tally t = run_all(all, "mcts_vo_tree", {"simulations=10"}, 1);
  report("playback_mcts_vo_tree_m10", t);
  EXPECT_GE(t.success, 14);  // the reference: 17 of 20
  EXPECT_EQ(t.moving_collision, 0);
}

TEST(Behaviour, PaperDomainEscapeMovesOnlyWhenNothingIsSafe) {
  // vo_fallback=escape on the gate above. It collides in the same number of
  // episodes as stop here (4 of 20, the same seeds, each in the step where
  // stop is walked into), but moving: the paper's "collision while moving"
  // then counts them. Every one of them must be in an escape step; a
  // collision while moving on a VO-safe action is a failure of VO itself.
  const Scenario s = scenario("paper.yaml");
  const Tally t = run_all({&s}, "mcts_vo_tree", {"simulations=50", "vo_fallback=escape"}, 20);
  const Tally plain = run_all({&s}, "mcts", {"simulations=50", "vo_fallback=escape"}, 20);
  report("paper_mcts_vo_tree_m50_escape", t);
  EXPECT_GE(t.success, 12);
  EXPECT_EQ(t.moving_collision, t.escape_collision);
  EXPECT_GT(plain.collision, t.collision);
}

TEST(Behaviour, ReferenceObstacleMotionEscapeCollidesLessThanStop) {
  const std::string dir = test::paper_obstacles_dir();
  if (dir.empty()) GTEST_SKIP() << test::paper_obstacles_missing();
  const std::vector<Scenario> scenarios = reference_playbacks(dir);
  ASSERT_EQ(scenarios.size(), 20u) << "obs_00..obs_19.csv are not all in " << dir;
  const std::vector<const Scenario*> all = pointers(scenarios);
  // Observed (docs/planners.md, "When nothing is safe"): mcts_vo_tree m 10
  // 16 success / 4 collisions with stop, 19 / 1 with escape; vo_planner
  // 14 / 6 and 16 / 4.
  for (const auto& [planner, params] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"mcts_vo_tree", {"simulations=10"}}, {"vo_planner", {}}}) {
    std::vector<std::string> stop = params, escape = params;
    stop.push_back("vo_fallback=stop");
    escape.push_back("vo_fallback=escape");
    const Tally st = run_all(all, planner, stop, 1);
    const Tally es = run_all(all, planner, escape, 1);
    report("playback_" + planner + "_stop", st);
    report("playback_" + planner + "_escape", es);
    EXPECT_EQ(st.moving_collision, 0) << planner;
    EXPECT_EQ(es.moving_collision, es.escape_collision) << planner;
    EXPECT_LT(es.collision, st.collision) << planner;
    EXPECT_GE(es.success, st.success) << planner;
  }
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
