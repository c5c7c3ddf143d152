// `vomcts sweep SPEC --out DIR`: every cell of a sweep spec on worker
// threads, resumable, one JSON line per episode in DIR/episodes.jsonl.
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string_view>
#include <thread>
#include <unordered_set>

#include "plugin/loader.hpp"
#include "sweep/results.hpp"
#include "sweep/runner.hpp"
#include "sweep/spec.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

namespace {
struct SweepArgs {
  std::string spec;
  std::string out;
  int jobs = 0;
  std::string shard = "1/1";
  bool dry_run = false;
  bool no_progress = false;
  long test_abort_after = -1;
  bool fail_fast = false;
  bool retry_failed = false;
  std::vector<std::string> plugins;
};

void print_plan(const Sweep& sweep, const std::vector<const Cell*>& cells, const std::string& out) {
  std::map<std::string, int> per_entry;
  for (const Cell* c : cells) ++per_entry[c->group->scenario + " / " + c->group->planner];
  for (const auto& [name, n] : per_entry) std::cout << "  " << name << ": " << n << " cells\n";
  const std::string rows = (std::filesystem::path(out) / kEpisodesFile).string();
  int done = 0;
  std::unordered_set<std::string_view> keys;  // views: no second copy of 10^6 keys
  keys.reserve(cells.size());
  for (const Cell* c : cells) keys.insert(c->key);
  for (const RowStub& row : read_row_index(rows).rows) done += keys.count(row.key) ? 1 : 0;
  std::cout << sweep.name << ": " << cells.size() << " cells in this shard, " << done
            << " already in " << rows << ", " << cells.size() - done << " to run\n";
}
}  // namespace

void add_sweep_command(CLI::App& app, Action& chosen) {
  static SweepArgs args;
  auto* cmd = app.add_subcommand(
      "sweep", "Run a sweep spec (scenarios x planners x grids x seeds) into DIR/episodes.jsonl; "
               "rerun to resume");
  cmd->add_option("spec", args.spec, "sweep spec YAML (see docs/experiments.md)")->required();
  cmd->add_option("--out", args.out, "output folder (created; reused to resume)")->required()->check(non_empty_path());
  cmd->add_option("--jobs,-j", args.jobs, "worker threads (default: every core)")
      ->transform(decimal_in(1, 1024));
  cmd->add_option("--shard", args.shard, "run only shard i of N (1-based), e.g. 2/8");
  add_plugin_option(*cmd, args.plugins);
  cmd->add_flag("--dry-run", args.dry_run, "list the cells and how many are done; run nothing");
  cmd->add_flag("--no-progress", args.no_progress, "no progress bar (it is off anyway when stderr is not a terminal)");
  cmd->add_flag("--fail-fast", args.fail_fast,
                "stop at the first cell that fails (default: record it as an error row and go on)");
  cmd->add_flag("--retry-failed", args.retry_failed,
                "rerun the cells whose rows are error rows (default: resume keeps them)");
  cmd->add_option("--test-abort-after", args.test_abort_after,
                  "test hook: after K new rows, write half a line and exit 137 (stands in for kill -9)")
      ->group("");
  cmd->callback([&chosen] {
    chosen = [] {
      const auto [index, count] = parse_shard(args.shard);
      load_plugins(args.plugins);
      const Sweep sweep = load_sweep(args.spec);
      for (const std::string& note : sweep.notes) std::cerr << "vomcts: note: " << note << "\n";
      if (args.dry_run) {
        print_plan(sweep, shard_cells(sweep.cells, index, count), args.out);
        return 0;
      }
      if (sweep.cells.empty()) {
        std::cout << sweep.name << ": no cells to run (see the notes above)\n";
        return 0;
      }
      SweepOptions o;
      o.out_dir = args.out;
      o.jobs = args.jobs;
      o.shard_index = index;
      o.shard_count = count;
      o.progress = !args.no_progress;
      o.test_abort_after = args.test_abort_after;
      o.fail_fast = args.fail_fast;
      o.retry_failed = args.retry_failed;
      const SweepStats s = run_sweep(sweep, o);
      const int jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::thread::hardware_concurrency());
      if (s.torn_tail_redone)
        std::cerr << "vomcts: note: the last line of " << args.out << "/" << kEpisodesFile
                  << " was torn (a killed sweep); it was cut off and its cell rerun\n";
      if (s.stale_rows > 0)
        std::cerr << "vomcts: note: " << s.stale_rows << " rows of " << args.out << "/" << kEpisodesFile
                  << " belong to no cell of this spec; they stay (and `vomcts report` counts them)\n";
      std::printf("%s: %d cells%s, %d already done, %d run in %.1f s (%.2f episodes/s on %d %s) -> %s/%s\n",
                  sweep.name.c_str(), s.cells, count > 1 ? (" in shard " + args.shard).c_str() : "",
                  s.already_done, s.ran, s.seconds, s.seconds > 0 ? s.ran / s.seconds : 0.0, jobs,
                  jobs == 1 ? "thread" : "threads",
                  args.out.c_str(), kEpisodesFile);
      if (s.failed_before > 0)
        std::cerr << "vomcts: note: " << s.failed_before << " cells failed in an earlier run; their error rows "
                  << "stay (rerun them with --retry-failed)\n";
      if (s.failed > 0) {
        std::cerr << "vomcts: error: " << s.failed << " of " << s.ran << " cells failed: each has an error row in "
                  << args.out << "/" << kEpisodesFile << " (its \"error\" and a \"rerun\" command); "
                  << "rerun them with --retry-failed\n";
        return 1;
      }
      return 0;
    };
  });
}

}  // namespace vomcts::cli
