#include "sweep/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <thread>

#include "core/error.hpp"
#include "planners/registry.hpp"
#include "sim/atomic_file.hpp"
#include "sim/episode.hpp"
#include "sweep/results.hpp"

namespace vomcts {

namespace {

namespace fs = std::filesystem;

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

/// done/total, episodes per second and ETA on one terminal line, redrawn at
/// most 5 times a second. Silent unless enabled (stderr is a terminal).
class Progress {
 public:
  Progress(bool enabled, int total, int already)
      : enabled_(enabled), total_(total), done_(already), start_(Clock::now()) {
    draw(true);
  }
  void tick() {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    ++ran_;
    draw(done_ == total_);
  }
  void finish() {
    if (enabled_ && drawn_) std::fputc('\n', stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  void draw(bool force) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    drawn_ = true;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? ran_ / elapsed : 0.0;
    const double eta = rate > 0 ? (total_ - done_) / rate : -1.0;
    const int width = 30;
    const int filled = total_ > 0 ? width * done_ / total_ : width;
    std::fprintf(stderr, "\r[%s%s] %d/%d %5.1f%%  %.2f eps/s  ETA %s   ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done_, total_,
                 total_ > 0 ? 100.0 * done_ / total_ : 100.0, rate, format_duration(eta).c_str());
    std::fflush(stderr);
  }
  bool enabled_;
  int total_;
  int done_;
  int ran_ = 0;
  bool drawn_ = false;
  Clock::time_point start_;
  Clock::time_point last_{};
  std::mutex mutex_;
};

/// Record file name for a key: its separators become safe characters.
std::string record_file_for(const std::string& key) {
  std::string name = key;
  std::replace(name.begin(), name.end(), '/', '~');
  std::replace(name.begin(), name.end(), ',', '+');
  return "records/" + name + ".json";
}

}  // namespace

std::string sweep_info_json(const Sweep& sweep) {
  nlohmann::json planners = nlohmann::json::array();
  for (const PlannerLabel& p : sweep.planners)
    planners.push_back({{"label", p.label}, {"planner", p.planner_name}, {"has_x", p.has_x}});
  nlohmann::json figures = nlohmann::json::array();
  for (const FigureSet& f : sweep.report.figures) {
    nlohmann::json metrics = nlohmann::json::array();
    for (const MetricId id : f.metrics) metrics.push_back(metric_info(id).name);
    figures.push_back({{"name", f.name},
                       {"title", f.title},
                       {"planners", f.planners},
                       {"no_band", f.no_band},
                       {"metrics", metrics}});
  }
  // Cells per group, so `report` can say how many are missing or failed.
  std::map<std::string, int> groups;
  for (const Cell& c : sweep.cells) ++groups[key_group(c.key)];
  const nlohmann::json info = {
      {"name", sweep.name},
      {"description", sweep.description},
      {"spec", sweep.path},
      {"scenarios", sweep.scenario_names},
      {"planners", planners},
      {"cells", sweep.cells.size()},
      {"groups", groups},
      {"report",
       {{"x", sweep.report.x},
        {"x_label", sweep.report.x_label},
        {"x_log", sweep.report.x_log},
        {"figures", figures}}}};
  return info.dump(2) + "\n";
}

SweepStats run_sweep(const Sweep& sweep, const SweepOptions& options) {
  VOMCTS_CHECK(!options.out_dir.empty(), "sweep: no output folder given");
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  VOMCTS_CHECK(!ec && fs::is_directory(options.out_dir), options.out_dir,
               ": cannot create the output folder: ", ec.message());
  if (sweep.keep_records) fs::create_directories(fs::path(options.out_dir) / "records");

  const std::vector<const Cell*> cells =
      shard_cells(sweep.cells, options.shard_index, options.shard_count);
  RowAppender out((fs::path(options.out_dir) / kEpisodesFile).string());

  SweepStats stats;
  stats.cells = static_cast<int>(cells.size());
  stats.torn_tail_redone = out.existing().torn_tail;
  // Every cell of the spec, for stale rows: views into the cells (10^6 cells
  // must not cost a second copy of their keys).
  std::unordered_map<std::string_view, const Cell*> all_keys;
  all_keys.reserve(sweep.cells.size());
  for (const Cell& c : sweep.cells) all_keys[c.key] = &c;
  // Error rows of this spec's cells: kept (done) unless retried.
  std::vector<std::string> retry;
  for (const RowStub& row : out.existing().rows)
    if (row.failed && options.retry_failed && all_keys.count(row.key)) retry.push_back(row.key);
  out.drop_rows(retry);
  std::unordered_set<std::string_view> done;  // views of the stubs' keys, alive with `out`
  const RowIndex& existing = out.existing();
  for (const RowStub& row : existing.rows) {
    const auto it = all_keys.find(row.key);
    if (it == all_keys.end()) {
      ++stats.stale_rows;
      continue;
    }
    VOMCTS_CHECK(row.config == it->second->config_text(), options.out_dir, "/", kEpisodesFile, ":", row.line,
                 ": cell ", row.key, " was run with other settings (config ", row.config,
                 ", the spec now gives ", it->second->config_text(),
                 "): use another --out folder, or remove that folder's episodes.jsonl");
    VOMCTS_CHECK(row.unfinished.empty(), options.out_dir, "/", kEpisodesFile, ":", row.line, ": cell ", row.key,
                 " has the right key and config but is not a finished episode's row (", row.unfinished,
                 "): remove that line to rerun the cell");
    VOMCTS_CHECK(done.insert(row.key).second, options.out_dir, "/", kEpisodesFile, ":", row.line, ": cell ",
                 row.key, " appears twice");
    if (row.failed) ++stats.failed_before;
  }

  write_file_atomically((fs::path(options.out_dir) / kSweepInfoFile).string(),
                        sweep_info_json(sweep));

  // Seed-major order keeps the mix of planners (and the ETA) steady; results
  // do not depend on it.
  std::vector<const Cell*> pending;
  for (const Cell* c : cells) {
    if (done.count(c->key)) ++stats.already_done;
    else pending.push_back(c);
  }
  std::stable_sort(pending.begin(), pending.end(),
                   [](const Cell* a, const Cell* b) { return a->seed_index < b->seed_index; });

  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min(jobs, static_cast<int>(pending.size())));
  Progress progress(options.progress && ::isatty(STDERR_FILENO), stats.cells, stats.already_done);
  std::atomic<std::size_t> next{0};
  std::atomic<long> written{0};
  std::atomic<bool> failed{false};
  std::atomic<int> failed_cells{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  // A failed cell: an error row and on (or, with fail_fast, the sweep's error).
  // true: the worker stops.
  auto record_failure = [&](const Cell& cell, const std::string& what) {
    const std::string& message = what;
    if (!options.fail_fast) {
      out.append(error_row(cell, message));
      ++failed_cells;
      progress.tick();
      return false;
    }
    const std::lock_guard<std::mutex> lock(failure_mutex);
    if (!failed.exchange(true))
      failure = std::make_exception_ptr(Error(detail::concat(
          "cell ", cell.key, " (seed ", cell.seed, "): ", message, "; rerun it alone: ", rerun_command(cell))));
    return true;
  };

  auto worker = [&] {
    while (!failed.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      const Cell& cell = *pending[i];
      try {
        const CellGroup& g = *cell.group;
        const Params params = cell.params();
        auto planner = make_planner(g.planner_name, params);
        RunOptions ro;
        ro.planner_name = g.planner_name;
        ro.planner_params = params;
        ro.seed = cell.seed;
        ro.max_steps = g.max_steps;
        ro.keep_steps = true;  // per-step planning times go into the row
        const EpisodeRecord record = run_episode(*g.world, *planner, ro);
        std::string record_file;
        if (sweep.keep_records) {
          record_file = record_file_for(cell.key);
          write_record(record, (fs::path(options.out_dir) / record_file).string());
        }
        const nlohmann::json row = episode_row(cell, record, record_file);
        if (options.test_abort_after >= 0 && written.fetch_add(1) >= options.test_abort_after)
          out.append_torn_and_exit(row);
        out.append(row);
        progress.tick();
      } catch (const std::exception& e) {
        if (record_failure(cell, e.what())) return;
      } catch (...) {
        if (record_failure(cell, "an exception that is not a std::exception")) return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  progress.finish();
  if (failure) std::rethrow_exception(failure);
  stats.ran = static_cast<int>(pending.size());
  stats.failed = failed_cells.load();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace vomcts
