// Planning time per step of the paper's baselines on paper.yaml snapshots
// with all 40 obstacles present (targets: dwa < 1 ms, nmpc at N = 70 < 100 ms;
// nmpc_reference as measured). Each benchmark cycles through the same 60
// snapshots and reports the median and 90th percentile of single plan() calls
// as counters (the iteration time is their mean). NMPC is timed cold (reset
// before each call: no warm start), the dearer case; docs/baselines.md also
// gives the in-episode figures.
//   build/bench/baselines_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "planners/registry.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace {

using namespace vomcts;

/// Snapshots of paper.yaml seeds 1.. at steps 0, 3, 6, ..., the robot driven
/// by `straight` until then, kept while all 40 obstacles are present. The
/// worlds stay alive: snapshots point into their ProblemSpec.
struct Snapshots {
  std::vector<std::unique_ptr<World>> worlds;
  std::vector<Snapshot> all;

  Snapshots() {
    const Scenario scenario = load_scenario(VOMCTS_SOURCE_DIR "/scenarios/paper.yaml");
    auto straight = make_planner("straight", default_params("straight"));
    for (std::uint64_t seed = 1; all.size() < 60; ++seed) {
      for (int at = 0; at <= 12 && all.size() < 60; at += 3) {
        auto world = std::make_unique<World>(scenario, seed);
        Rng rng(seed);
        for (int k = 0; k < at; ++k) world->step(straight->plan(world->snapshot(), rng).action);
        Snapshot s = world->snapshot();
        if (s.obstacles.size() != 40) break;
        all.push_back(s);
        worlds.push_back(std::move(world));
      }
    }
  }
};

const Snapshots& snapshots() {
  static const Snapshots s;
  return s;
}

void run(benchmark::State& state, const std::string& name, const std::vector<std::string>& sets) {
  Params params = default_params(name);
  for (const auto& a : sets) params.set_assignment(a);
  auto planner = make_planner(name, params);
  const auto& snaps = snapshots().all;
  std::vector<double> ms;
  std::size_t i = 0;
  for (auto _ : state) {
    const Snapshot& s = snaps[i % snaps.size()];
    Rng rng(derive_seed(7, "planner", i));
    ++i;
    planner->reset();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(planner->plan(s, rng));
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
  state.counters["snapshots"] = static_cast<double>(std::min(ms.size(), snaps.size()));
}

void BM_Dwa(benchmark::State& state) { run(state, "dwa", {}); }
void BM_DwaReferenceCost(benchmark::State& state) { run(state, "dwa", {"cost=reference"}); }
void BM_Nmpc(benchmark::State& state) { run(state, "nmpc", {}); }
void BM_NmpcNoBlocking(benchmark::State& state) { run(state, "nmpc", {"controls=0"}); }
void BM_NmpcReference(benchmark::State& state) { run(state, "nmpc_reference", {}); }

BENCHMARK(BM_Dwa)->Unit(benchmark::kMillisecond)->Iterations(600);
BENCHMARK(BM_DwaReferenceCost)->Unit(benchmark::kMillisecond)->Iterations(600);
BENCHMARK(BM_Nmpc)->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK(BM_NmpcNoBlocking)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK(BM_NmpcReference)->Unit(benchmark::kMillisecond)->Iterations(60);

}  // namespace

BENCHMARK_MAIN();
