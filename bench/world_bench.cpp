// Cost of one 1 s macro-step of the Box2D world on paper.yaml (40 obstacles,
// 20 sub-steps): target <= 50 us median, so physics never dominates planning.
//   build/bench/world_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>

#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace {

void BM_WorldMacroStep(benchmark::State& state) {
  const vomcts::Scenario scenario = vomcts::load_scenario(VOMCTS_SOURCE_DIR "/scenarios/paper.yaml");
  std::uint64_t seed = 1;
  auto world = std::make_unique<vomcts::World>(scenario, seed);
  int steps = 0;
  for (auto _ : state) {
    // The robot turns in place (speed 0): the episode never ends, and all 40
    // obstacles stay in play during the first 20 steps.
    const vomcts::Action turn{0.0, 0.1 * steps};
    benchmark::DoNotOptimize(world->step(turn));
    if (++steps == 20) {
      state.PauseTiming();
      world = std::make_unique<vomcts::World>(scenario, ++seed);
      steps = 0;
      state.ResumeTiming();
    }
  }
  state.counters["obstacles"] = static_cast<double>(scenario.groups.at(0).count);
}
BENCHMARK(BM_WorldMacroStep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
