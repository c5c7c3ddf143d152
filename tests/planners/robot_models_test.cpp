// Every planner on every robot model (issue 13): whole episodes of the paper
// domain run to an outcome with commands the world never has to clamp, and
// the cone-VO planners never collide while moving among static obstacles.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <thread>

#include "planners/registry.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace vomcts {
namespace {

std::string scenario_path(const std::string& file) {
  return std::string(VOMCTS_SOURCE_DIR) + "/scenarios/" + file;
}

/// The paper domain's file for each model.
const char* paper_file(Kinematics k) {
  switch (k) {
    case Kinematics::unicycle: return "paper_unicycle.yaml";
    case Kinematics::diff_drive: return "paper_diff_drive.yaml";
    case Kinematics::heading_jump: break;
  }
  return "paper.yaml";
}

/// static.yaml with the robot of the model's paper scenario.
Scenario static_with(Kinematics k) {
  YAML::Node root = YAML::LoadFile(scenario_path("static.yaml"));
  root["robot"] = YAML::LoadFile(scenario_path(paper_file(k)))["robot"];
  return parse_scenario_node(root, std::string("static+") + to_string(k));
}

constexpr Kinematics kModels[] = {Kinematics::heading_jump, Kinematics::unicycle, Kinematics::diff_drive};

/// Runs `seeds` episodes on two threads, summaries only.
std::vector<EpisodeSummary> run_seeds(const Scenario& s, const std::string& planner,
                                      const std::vector<std::string>& sets, int seeds, int max_steps) {
  std::vector<EpisodeSummary> out(static_cast<std::size_t>(seeds));
  std::atomic<int> next{0};
  auto worker = [&] {
    Params p = default_params(planner);
    for (const std::string& a : sets) p.set_assignment(a);
    auto instance = make_planner(planner, p);
    for (int j; (j = next.fetch_add(1)) < seeds;) {
      RunOptions o;
      o.planner_name = planner;
      o.seed = static_cast<std::uint64_t>(j + 1);
      o.max_steps = max_steps;
      o.keep_steps = false;
      out[static_cast<std::size_t>(j)] = run_episode(s, *instance, o).summary;
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  return out;
}

TEST(RobotModels, EveryPlannerOnEveryModelRunsToAnOutcome) {
  // Small searches (m 10, depth 10) and 60 steps: this checks the wiring,
  // not the quality (experiments/robots.yaml measures that).
  const std::vector<std::pair<std::string, std::vector<std::string>>> planners = {
      {"straight", {}}, {"stop", {}}, {"vo_planner", {}}, {"dwa", {}},
      {"mcts", {"simulations=10", "depth=10"}}, {"mcts_vo_tree", {"simulations=10", "depth=10"}},
      {"mcts_vo_rollout", {"simulations=10", "depth=10"}}, {"mcts_vo2", {"simulations=10", "depth=10"}},
      {"nmpc", {"horizon=20", "controls=8", "max_evaluations=40"}}};
  for (const Kinematics k : kModels) {
    const Scenario s = load_scenario(scenario_path(paper_file(k)));
    for (const auto& [planner, sets] : planners) {
      int moved = 0;
      for (const EpisodeSummary& e : run_seeds(s, planner, sets, 20, 60)) {
        EXPECT_NE(e.outcome, Outcome::invalid_action) << planner << " on " << to_string(k);
        // A planner returns what the robot can do: the world never corrects it.
        EXPECT_EQ(e.clamped_commands, 0) << planner << " on " << to_string(k);
        EXPECT_EQ(e.warnings, 0) << planner << " on " << to_string(k);
        moved += e.path_length > 0.5;
      }
      if (planner != "stop") {
        EXPECT_GE(moved, 15) << planner << " on " << to_string(k);
      }
    }
  }
}

TEST(RobotModels, ConeVoPlannersNeverCollideWhileMovingAmongStaticObstacles) {
  // 100 seeds per model; mcts_vo_tree at m 5, depth 5 keeps it to seconds.
  for (const Kinematics k : kModels) {
    const Scenario s = static_with(k);
    for (const auto& [planner, sets] : std::vector<std::pair<std::string, std::vector<std::string>>>{
             {"vo_planner", {"vo_geometry=cone"}},
             {"mcts_vo_tree", {"vo_geometry=cone", "simulations=5", "depth=5"}}}) {
      int success = 0, drove = 0;
      for (const EpisodeSummary& e : run_seeds(s, planner, sets, 100, 150)) {
        EXPECT_FALSE(e.outcome == Outcome::collision && e.collided_while_moving)
            << planner << " on " << to_string(k);
        EXPECT_NE(e.outcome, Outcome::out_of_bounds) << planner << " on " << to_string(k);
        success += e.outcome == Outcome::success;
        drove += e.path_length > 3.0;
      }
      std::printf("[ counts   ] static %s on %s: %d of 100 successes, %d drove > 3 m\n", planner.c_str(),
                  to_string(k), success, drove);
      // Not vacuous: the robot drives among the obstacles (m 5 is a weak
      // search, so success itself is not asked for).
      EXPECT_GE(drove, 80) << planner << " on " << to_string(k);
    }
  }
}

}  // namespace
}  // namespace vomcts
