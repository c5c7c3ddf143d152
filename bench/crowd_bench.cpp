// Cost of the reacting crowds (sim/crowd/): one velocity update of N ORCA or
// social-force pedestrians, and a whole world macro-step (crowd updates + Box2D
// sub-steps) at 1,000 of them. Layout of the RVO2 anchor (issue 12): N agents
// evenly on a circle with 1 m between neighbours (radius N / 2 pi), goals
// opposite, neighbour distance 3 m, 10 neighbours, time horizons 2 s, radius
// 0.2 m, max speed 1.3 m/s, dt 0.25 s; each run averages the first 200 updates
// (the agents cross the circle at 100), then starts again.
//   build/bench/crowd_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Targets: ORCA per agent at or below RVO2's on the same machine
// (docs/simulation.md, "Crowd speed"), the macro-step at 1,000 <= 3 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sim/crowd/crowd.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace {

using vomcts::Vec2;

constexpr int kUpdatesPerRun = 200;
constexpr double kDt = 0.25;

/// The anchor's circle as a scenario: the robot waits at a corner of a map
/// wide enough for the circle.
std::string circle_yaml(int n, const char* model, double update_period, double robot_offset) {
  const double R = n / (2.0 * vomcts::kPi);
  const double half = R + 5.0;
  std::ostringstream y;
  y.precision(17);
  y << "map: {origin: [" << -half << ", " << -half << "], width: " << 2 * half << ", height: " << 2 * half << "}\n"
    << "robot: {start: [" << robot_offset << ", " << -half + 1.0 << "], goal: [" << robot_offset << ", " << half - 1.0
    << "], radius: 0.3, max_speed: 1.0}\n"
    << "episode: {dt: " << kDt << ", substeps: 5, max_steps: 100000}\n"
    << "crowd: {update_period: " << update_period << "}\nobstacles:\n";
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * vomcts::kPi * k / n;
    const Vec2 p = R * vomcts::unit(a);
    y << "  - {position: [" << p.x() << ", " << p.y() << "], radius: 0.2, max_speed: 1.3, behaviour: {type: "
      << model << ", goal: [" << -p.x() << ", " << -p.y() << "], goal_radius: 0.05, neighbor_distance: 3"
      << (std::string(model) == "orca" ? ", max_neighbors: 10, time_horizon: 2, time_horizon_obst: 2, safety_margin: 0"
                                       : "")
      << "}}\n";
  }
  return y.str();
}

/// One crowd update of N agents, the world's part (positions fed back) outside it.
void crowd_update(benchmark::State& state, const char* model) {
  const int n = static_cast<int>(state.range(0));
  const vomcts::Scenario s = vomcts::parse_scenario(circle_yaml(n, model, kDt, 0.0), "bench.yaml");
  const std::vector<vomcts::ObstacleSpec> specs = vomcts::resolve_obstacles(s, 1);
  std::shared_ptr<vomcts::Crowd> crowd;
  std::vector<Vec2> positions, targets(specs.size()), robot_path;
  std::vector<char> present(specs.size(), 1), moving(specs.size(), 0);
  vomcts::CrowdInput in;
  in.positions = &positions;
  in.present = &present;
  in.targets = &targets;
  in.moving = &moving;
  in.robot_path = &robot_path;
  int updates = kUpdatesPerRun;
  for (auto _ : state) {
    if (updates == kUpdatesPerRun) {
      state.PauseTiming();
      crowd = vomcts::Crowd::make(specs, s.map, s.all_walls(), kDt, kDt, 1);
      positions.clear();
      for (const vomcts::ObstacleSpec& o : specs) positions.push_back(o.position);
      robot_path.assign(2, s.robot.start);
      updates = 0;
      state.ResumeTiming();
    }
    crowd->update(in);
    for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = crowd->path(i)[1];
    ++updates;
  }
  state.counters["agents"] = n;
  // s per agent-update (Google Benchmark prints it in its own unit, e.g. 3.1u = 3.1 us).
  state.counters["per_agent"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_OrcaUpdate(benchmark::State& state) { crowd_update(state, "orca"); }
void BM_SocialForceUpdate(benchmark::State& state) { crowd_update(state, "social_force"); }
BENCHMARK(BM_OrcaUpdate)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SocialForceUpdate)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMicrosecond);

/// A whole macro-step of the world at N pedestrians: the crowd's updates, the
/// Box2D sub-steps, the step-end checks. The robot crosses the circle at 1 m/s
/// through its centre, so some pedestrians are near it (awake in Box2D).
/// Argument 2: the crowd update period in ms (250: one update per step).
void crowd_macro_step(benchmark::State& state, const char* model) {
  const int n = static_cast<int>(state.range(0));
  const double period = static_cast<double>(state.range(1)) / 1000.0;
  const vomcts::Scenario s = vomcts::parse_scenario(circle_yaml(n, model, period, 0.5), "bench.yaml");
  std::unique_ptr<vomcts::World> world;
  int steps = kUpdatesPerRun;
  for (auto _ : state) {
    if (steps == kUpdatesPerRun) {
      state.PauseTiming();
      world = std::make_unique<vomcts::World>(s, 1);
      steps = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(world->step(vomcts::Action{1.0, vomcts::kPi / 2}));
    ++steps;
  }
  state.counters["agents"] = n;
  state.counters["crowd_updates_per_step"] = vomcts::crowd_updates_per_step(kDt, period);
}

void BM_OrcaMacroStep(benchmark::State& state) { crowd_macro_step(state, "orca"); }
void BM_SocialForceMacroStep(benchmark::State& state) { crowd_macro_step(state, "social_force"); }
BENCHMARK(BM_OrcaMacroStep)->Args({1000, 250})->Args({1000, 100})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SocialForceMacroStep)->Args({1000, 250})->Args({1000, 100})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
