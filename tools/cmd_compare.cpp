// `vomcts compare RUN_DIR --baseline P1 --against P2 [--metric LIST]`: paired
// differences between two planners of a sweep over the seeds both ran
// (sweep/compare.hpp), as a table on stdout and RUN_DIR/compare.csv.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "sim/atomic_file.hpp"
#include "sweep/compare.hpp"
#include "sweep/results.hpp"
#include "sweep/summary.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void print_group(const PairedGroup& g, const CompareOptions& o) {
  auto point = [](const std::string& p) { return p.empty() ? std::string() : " (" + p + ")"; };
  std::printf("## %s: %s%s vs %s%s, %d paired seeds", g.scenario.c_str(), o.against.c_str(),
              point(g.against_params).c_str(), o.baseline.c_str(), point(g.baseline_params).c_str(), g.pairs);
  if (g.baseline_unpaired || g.against_unpaired)
    std::printf(" (unpaired: %d of %s, %d of %s)", g.baseline_unpaired, o.baseline.c_str(),
                g.against_unpaired, o.against.c_str());
  std::printf("\n\n| metric | n | %s | %s | difference | 95%% interval | McNemar p |\n",
              o.baseline.c_str(), o.against.c_str());
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const PairedMetric& m : g.metrics) {
    const MetricInfo& info = metric_info(m.metric);
    const std::string unit = std::string(info.unit) == "1" ? "" : std::string(" (") + info.unit + ")";
    std::printf("| %s%s | %d | %s | %s | %s | [%s, %s] | %s |\n", info.name, unit.c_str(), m.pairs,
                number(m.baseline_mean).c_str(), number(m.against_mean).c_str(), number(m.difference).c_str(),
                number(m.ci_low).c_str(), number(m.ci_high).c_str(),
                info.kind == MetricKind::binary ? number(m.mcnemar_p).c_str() : "");
  }
  std::printf("\noutcome differs on %zu seeds", g.outcome_changes.size());
  for (std::size_t k = 0; k < g.outcome_changes.size(); ++k) {
    const OutcomeChange& c = g.outcome_changes[k];
    std::printf("%s %llu (%s -> %s)", k ? "," : ":", static_cast<unsigned long long>(c.seed),
                c.baseline.c_str(), c.against.c_str());
  }
  std::printf("\n\n");
}

}  // namespace

void add_compare_command(CLI::App& app, Action& chosen) {
  struct Args {
    std::string dir;
    CompareOptions options;
    std::string metrics;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "compare", "Paired comparison of two planners of a sweep over the seeds both ran (compare.csv)");
  cmd->add_option("dir", args->dir, "sweep output folder (holds episodes.jsonl)")->required();
  cmd->add_option("--baseline", args->options.baseline, "planner label to compare against")->required();
  cmd->add_option("--against", args->options.against, "planner label compared with the baseline")->required();
  cmd->add_option("--metric", args->metrics, "metrics, comma-separated (default: all; docs/metrics.md)")
      ->type_name("LIST");
  cmd->add_option("--resamples", args->options.resamples, "bootstrap resamples")
      ->check(decimal_in(100, 10000000))
      ->capture_default_str();
  cmd->add_option("--bootstrap-seed", args->options.seed, "seed of the bootstrap's resampling")
      ->check(decimal_in(0, kMaxSeed))
      ->capture_default_str();
  cmd->add_option("--at", args->options.at,
                  "only grid points with this value, NAME=VALUE, e.g. simulations=100 (repeatable)");
  cmd->add_option("--scenario", args->options.scenario, "only this scenario entry of the sweep");
  cmd->add_option("--out", args->out, "CSV output (default: DIR/compare.csv)");
  cmd->callback([&chosen, args] {
    chosen = [args] {
      namespace fs = std::filesystem;
      if (!args->metrics.empty()) args->options.metrics = parse_metric_list(args->metrics, "--metric");
      const std::string csv = args->out.empty() ? (fs::path(args->dir) / "compare.csv").string() : args->out;
      const auto rows = read_rows_for_report(args->dir);
      const std::vector<PairedGroup> groups = [&] {
        try {
          return compare_rows(rows, args->options);
        } catch (const Error& e) {
          const std::string what = e.what();
          // Row errors ("row 3 (key): ...") name the file they are in.
          if (what.rfind("row ", 0) == 0) throw Error((fs::path(args->dir) / kEpisodesFile).string() + ": " + what);
          throw;
        }
      }();
      check_output_file("--out", csv);  // before anything is written
      for (const char* input : {kEpisodesFile, kSweepInfoFile, "summary.csv"})
        VOMCTS_CHECK(!same_file_path(csv, (fs::path(args->dir) / input).string()), "--out ", csv,
                     " would replace the sweep's ", input);
      const std::string text = compare_csv(groups, args->options);
      for (const PairedGroup& g : groups) print_group(g, args->options);
      write_file_atomically(csv, text);
      std::cout << groups.size() << " paired groups -> " << csv << "\n";
      return 0;
    };
  });
}

}  // namespace vomcts::cli
