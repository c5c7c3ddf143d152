#pragma once
// Whole episodes of a planner through sim's run_episode, for behaviour tests.
#include <cmath>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/rng.hpp"
#include "planners/registry.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace vomcts::test {

/// The paper's robot and map with no obstacles (start (1, 1), goal (9, 9)).
inline const char* kEmptyMap = "name: empty\nrobot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9]}\n";

/// Steps a robot at full speed needs on the straight line from start to the
/// goal region of `scenario`.
inline int straight_line_steps(const Scenario& scenario) {
  const double d = (scenario.robot.goal - scenario.robot.start).norm() - scenario.reward.goal_tolerance;
  return static_cast<int>(std::ceil(d / (scenario.robot.max_speed * scenario.episode.dt) - 1e-9));
}

/// A wall of static obstacles across the diagonal between start and goal,
/// placed per seed: centre at a random fraction of the way, a random tilt
/// and length, discs 0.45 m apart (the robot, 0.6 m wide, cannot pass
/// between two of them). The robot must go round an end or stop.
inline std::string static_wall_yaml(std::uint64_t seed) {
  Rng rng(derive_seed(seed, "wall"));
  const Vec2 start(1, 1), goal(9, 9);
  const Vec2 centre = start + rng.uniform(0.35, 0.65) * (goal - start);
  const double angle = -kPi / 4 + rng.uniform(-0.5, 0.5);  // across the diagonal
  const double length = rng.uniform(3.0, 6.0);
  std::ostringstream y;
  y.precision(17);
  y << "name: wall\nrobot: {start: [1, 1], heading: 0.39269908169872414, goal: [9, 9]}\n"
    << "episode: {max_steps: 300}\nobstacles:\n";
  const int n = static_cast<int>(length / 0.45) + 1;
  for (int i = 0; i < n; ++i) {
    const Vec2 p = centre + (i * 0.45 - length / 2) * unit(angle);
    if (p.x() < 0.25 || p.y() < 0.25 || p.x() > 9.75 || p.y() > 9.75) continue;
    y << "  - {position: [" << p.x() << ", " << p.y() << "], radius: 0.2, max_speed: 0, behaviour: static}\n";
  }
  return y.str();
}

/// Runs `planner_name` (defaults plus `sets`) on the scenario text once.
inline EpisodeRecord run_planner(const std::string& yaml, const std::string& planner_name,
                                 std::uint64_t seed, const std::vector<std::string>& sets = {}) {
  Params params = default_params(planner_name);
  for (const auto& a : sets) params.set_assignment(a);
  auto planner = make_planner(planner_name, params);
  RunOptions options;
  options.planner_name = planner_name;
  options.planner_params = params;
  options.seed = seed;
  return run_episode(parse_scenario(yaml, planner_name + "_episode.yaml"), *planner, options);
}

/// Summaries of episodes for seeds first..first+count-1, on two threads.
template <typename ScenarioOfSeed>
std::vector<EpisodeSummary> run_seeds(const ScenarioOfSeed& yaml_of, const std::string& planner_name,
                                      std::uint64_t first, int count,
                                      const std::vector<std::string>& sets = {}) {
  std::vector<EpisodeSummary> out(static_cast<std::size_t>(count));
  const auto work = [&](int parity) {
    for (int i = parity; i < count; i += 2)
      out[i] = run_planner(yaml_of(first + i), planner_name, first + i, sets).summary;
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  return out;
}

}  // namespace vomcts::test
