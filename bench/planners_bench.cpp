// Time per planning step of the paper's planners on fixed snapshots of
// scenarios/paper.yaml with all 40 obstacles present, on one thread.
//
//   planners_bench [google benchmark flags]
//
// Each benchmark iteration is one plan() call on the next snapshot of the set
// (round robin), with an Rng derived from (1, "bench", iteration). Besides
// Google Benchmark's mean it reports the median of the per-call wall times
// (counter median_us) and of the per-call thread CPU times (median_cpu_us:
// what the call costs when other processes share the cores), and a table
// against the reference's medians (REFERENCE.md §7) at the end.
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "planners/registry.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace {

using namespace vomcts;

struct SnapshotSet {
  std::vector<std::unique_ptr<World>> worlds;  // own the ProblemSpecs the snapshots point to
  std::vector<Snapshot> snapshots;
};

/// Snapshots every 4 steps of vo_planner episodes on paper.yaml (seeds 1..),
/// kept while all 40 obstacles are present and the episode is running.
const SnapshotSet& snapshot_set() {
  static const SnapshotSet set = [] {
    SnapshotSet s;
    const Scenario scenario = load_scenario(VOMCTS_SOURCE_DIR "/scenarios/paper.yaml");
    const auto driver = make_planner("vo_planner", default_params("vo_planner"));
    for (std::uint64_t seed = 1; s.snapshots.size() < 24 && seed <= 50; ++seed) {
      auto world = std::make_unique<World>(scenario, seed);
      driver->reset();
      for (int step = 0; step < 40 && s.snapshots.size() < 24; ++step) {
        const Snapshot snap = world->snapshot();
        if (snap.obstacles.size() < 40) break;
        if (step % 4 == 0) s.snapshots.push_back(snap);
        Rng rng(derive_seed(seed, "planner", static_cast<std::uint64_t>(step)));
        const WorldStepResult r = world->step(driver->plan(snap, rng).action);
        if (r.event != StepEvent::none) break;
      }
      s.worlds.push_back(std::move(world));
    }
    return s;
  }();
  return set;
}

struct Result {
  std::string planner;
  int m = 0;
  double median_us = 0.0;      ///< wall clock
  double median_cpu_us = 0.0;  ///< this thread's CPU time
};

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

double median(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
std::vector<Result>& results() {
  static std::vector<Result> r;
  return r;
}

/// `label` names the row (default: the planner); `sets` ("k=v") over the defaults.
void bench_planner(benchmark::State& state, const std::string& name, int simulations,
                   const std::string& label = "", const std::vector<std::string>& sets = {}) {
  const SnapshotSet& set = snapshot_set();
  Params params = default_params(name);
  if (simulations > 0) params.set("simulations", std::to_string(simulations));
  for (const std::string& a : sets) params.set_assignment(a);
  const auto planner = make_planner(name, params);
  std::vector<double> times, cpu_times;
  std::uint64_t i = 0;
  for (auto _ : state) {
    const Snapshot& snap = set.snapshots[i % set.snapshots.size()];
    Rng rng(derive_seed(1, "bench", i));
    const double c0 = thread_cpu_us();
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult r = planner->plan(snap, rng);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_us();
    benchmark::DoNotOptimize(r.action);
    times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    cpu_times.push_back(c1 - c0);
    ++i;
  }
  const double wall = median(times);
  const double cpu = median(cpu_times);
  state.counters["median_us"] = wall;
  state.counters["median_cpu_us"] = cpu;
  state.counters["snapshots"] = static_cast<double>(set.snapshots.size());
  // Google Benchmark calls this several times while it sizes the run: the
  // last (longest) call is the one to keep.
  const std::string row = label.empty() ? name : label;
  const Result r{row, simulations, wall, cpu};
  auto& all = results();
  const auto same = std::find_if(all.begin(), all.end(), [&](const Result& x) {
    return x.planner == row && x.m == simulations;
  });
  if (same == all.end()) all.push_back(r);
  else *same = r;
}

/// REFERENCE.md §7, median s per step, converted to ms; 0 where not measured.
double reference_ms(const std::string& planner, int m) {
  static const std::map<std::string, std::map<int, double>> ref = {
      {"mcts", {{10, 8}, {50, 37}, {100, 82}, {400, 396}}},
      {"mcts_vo_tree", {{10, 11}, {50, 51}, {100, 106}, {400, 486}}},
      {"mcts_vo2", {{10, 160}, {100, 1600}}},
      {"mcts_vo_rollout", {{10, 130}, {100, 1000}}},
      {"vo_planner", {{0, 0.6}}},
  };
  const auto p = ref.find(planner);
  if (p == ref.end()) return 0.0;
  const auto v = p->second.find(m);
  return v == p->second.end() ? 0.0 : v->second;
}

}  // namespace

int main(int argc, char** argv) {
  const char* planners[] = {"mcts", "mcts_vo_tree", "mcts_vo_rollout", "mcts_vo2"};
  for (const char* p : planners)
    for (const int m : {10, 50, 100, 400})
      benchmark::RegisterBenchmark((std::string(p) + "/m=" + std::to_string(m)).c_str(),
                                   [p, m](benchmark::State& s) { bench_planner(s, p, m); })
          ->Unit(benchmark::kMicrosecond)
          ->MinTime(1.0);
  // mcts_vo_plus (docs/mcts_vo_plus.md) at its defaults, then at m 50 with one
  // idea switched off per row: the planning-time cost of each idea. The
  // snapshots come in episode order, so the velocity tracker has a history.
  for (const int m : {20, 50, 100, 400})
    benchmark::RegisterBenchmark(("mcts_vo_plus/m=" + std::to_string(m)).c_str(),
                                 [m](benchmark::State& s) { bench_planner(s, "mcts_vo_plus", m); })
        ->Unit(benchmark::kMicrosecond)
        ->MinTime(1.0);
  const std::vector<std::pair<std::string, std::vector<std::string>>> ablation = {
      {"mcts_vo_plus-none",
       {"velocity_window=0", "uncertainty_speed=0", "tree_vo=observed", "trap_penalty=0",
        "no_safe_rule=stop", "two_step=off"}},
      {"mcts_vo_plus-without_1", {"velocity_window=0"}},
      {"mcts_vo_plus-without_2", {"uncertainty_speed=0", "tree_vo=observed", "trap_penalty=0"}},
      {"mcts_vo_plus-without_3", {"no_safe_rule=stop", "two_step=off"}},
  };
  for (const auto& [label, sets] : ablation)
    benchmark::RegisterBenchmark((label + "/m=50").c_str(),
                                 [label, sets](benchmark::State& s) {
                                   bench_planner(s, "mcts_vo_plus", 50, label, sets);
                                 })
        ->Unit(benchmark::kMicrosecond)
        ->MinTime(1.0);
  benchmark::RegisterBenchmark("vo_planner", [](benchmark::State& s) {
    bench_planner(s, "vo_planner", 0);
  })->Unit(benchmark::kMicrosecond)->MinTime(0.5);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("%zu snapshots of scenarios/paper.yaml with 40 obstacles\n",
              snapshot_set().snapshots.size());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  std::printf("\n| planner | m | median us/step (wall) | median us/step (CPU) | reference ms/step | "
              "speed-up (wall) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Result& r : results()) {
    const double ref = reference_ms(r.planner, r.m);
    char m[16], sp[32], rf[32];
    std::snprintf(m, sizeof m, "%s", r.m > 0 ? std::to_string(r.m).c_str() : "-");
    if (ref > 0.0) {
      std::snprintf(rf, sizeof rf, "%g", ref);
      std::snprintf(sp, sizeof sp, "%.0fx", ref * 1000.0 / r.median_us);
    } else {
      std::snprintf(rf, sizeof rf, "-");
      std::snprintf(sp, sizeof sp, "-");
    }
    std::printf("| %s | %s | %.1f | %.1f | %s | %s |\n", r.planner.c_str(), m, r.median_us,
                r.median_cpu_us, rf, sp);
  }
  return 0;
}
