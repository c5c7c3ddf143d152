// `vomcts test FILE_OR_DIR... [--jobs N] [--update]`: runs the `expect:`
// cases of scenario files (docs/regression.md) and prints one line per case,
// then "N passed, M failed". Exit 0 only when every case passed.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "planners/registry.hpp"
#include "plugin/loader.hpp"
#include "sim/atomic_file.hpp"
#include "sim/episode.hpp"
#include "sim/expectation.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

namespace {

struct TestArgs {
  std::vector<std::string> paths;
  int jobs = 1;
  bool update = false;
  std::vector<std::string> plugins;
};

/// A case to run: its file's data is shared by the file's cases.
struct Case {
  std::shared_ptr<const RegressionFile> file;
  const Expectation* expectation = nullptr;
};

struct CaseResult {
  std::string error;        ///< set when the case could not run
  CheckResult check;
  EpisodeSummary summary;
};

/// The scenario files a path stands for: itself, or the *.yaml / *.yml files
/// under a folder (sorted, so the report order is stable).
std::vector<std::string> scenario_files(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  VOMCTS_CHECK(!ec && fs::exists(status), path, ": no such file or directory");
  if (!fs::is_directory(status)) return {path};
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(path, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml")) out.push_back(e.path().string());
  }
  VOMCTS_CHECK(!ec, path, ": cannot list: ", ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

CaseResult run_case(const Case& c) {
  CaseResult res;
  const Expectation& e = *c.expectation;
  try {
    check_planner_blocks(c.file->scenario, {e});  // errors name expect.planner / expect.params
    const PlannerChoice choice = resolve_planner(c.file->scenario, e.planner, e.params);
    auto planner = make_planner(choice.name, choice.params);
    RunOptions options;
    options.planner_name = choice.name;
    options.planner_params = choice.params;
    options.seed = e.seed;
    const EpisodeRecord record = run_episode(c.file->scenario, *planner, options);
    res.check = check_expectation(e, record);
    res.summary = record.summary;
  } catch (const std::exception& err) {
    res.error = err.what();
  }
  return res;
}

/// Runs every case on `jobs` threads; `report(i, result)` is called in case
/// order from this thread as results arrive.
template <typename Report>
void run_all(const std::vector<Case>& cases, int jobs, Report report) {
  std::vector<CaseResult> results(cases.size());
  std::vector<char> done(cases.size(), 0);
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next++) < cases.size();) {
      CaseResult r = run_case(cases[i]);
      std::lock_guard<std::mutex> lock(mutex);
      results[i] = std::move(r);
      done[i] = 1;
      ready.notify_all();
    }
  };
  std::vector<std::thread> threads;
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(jobs), cases.size());
  for (std::size_t t = 0; t < n; ++t) threads.emplace_back(worker);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return done[i] != 0; });
    CaseResult r = std::move(results[i]);
    lock.unlock();
    report(i, r);
  }
  for (std::thread& t : threads) t.join();
}

std::string actual_line(const EpisodeSummary& s) {
  std::string line = detail::concat(to_string(s.outcome), " steps=", s.steps);
  if (s.collision)
    line += detail::concat(" hit=", s.collision->kind == BodyKind::obstacle ? "obstacle " : "wall ",
                           s.collision->body_id, " step=", s.collision->step);
  return line + " hash=" + hash_hex(s.hash);
}

int run_tests(const TestArgs& args) {
  int passed = 0, failed = 0;
  std::vector<Case> cases;
  std::set<std::filesystem::path> seen;  // a file named twice runs once
  for (const std::string& path : args.paths) {
    const bool explicit_file = !std::filesystem::is_directory(path);
    for (const std::string& f : scenario_files(path)) {
      std::error_code ec;
      if (!seen.insert(std::filesystem::weakly_canonical(f, ec)).second) continue;
      try {
        if (args.update) check_replaceable_file(f);  // refused before any case runs
        auto file = std::make_shared<RegressionFile>(load_regression_file(f));
        check_planner_blocks(file->scenario, {});  // each case's planner: reported per case
        VOMCTS_CHECK(!file->cases.empty() || !explicit_file, f, ": no expect: block");
        for (Expectation& e : file->cases) {
          if (e.planner.empty()) e.planner = file->scenario.planner.name;
          VOMCTS_CHECK(!e.planner.empty(), e.planner_at,
                       ": no planner: give expect.planner or a planner: block");
        }
        for (const Expectation& e : file->cases) cases.push_back({file, &e});
      } catch (const Error& err) {
        std::cerr << "vomcts: error: " << one_line(err.what()) << "\n";
        ++failed;
      }
    }
  }
  if (cases.empty() && failed == 0) {
    std::string paths;
    for (const std::string& p : args.paths) paths += (paths.empty() ? "" : ", ") + p;
    throw Error("no expectations (expect: blocks) found in " + paths);
  }

  // Hash edits for --update, per file, for cases whose other expectations hold.
  std::map<std::string, std::vector<ScalarEdit>> edits;  // by path: a stable report order
  std::map<std::string, const RegressionFile*> edited;
  run_all(cases, args.jobs, [&](std::size_t i, const CaseResult& r) {
    const Expectation& e = *cases[i].expectation;
    if (!r.error.empty()) {
      std::cout << "FAIL " << e.label() << ": error: " << one_line(r.error) << "\n";
      ++failed;
      return;
    }
    if (args.update && r.check.hash_differs && r.check.holds_except_hash()) {
      edits[e.file].push_back({e.hash_mark, e.hash_text, hash_hex(r.summary.hash)});
      edited[e.file] = cases[i].file.get();
      std::cout << "PASS " << e.label() << ": " << actual_line(r.summary) << " (hash updated, was "
                << e.hash_text << ")\n";
      ++passed;
      return;
    }
    if (r.check.failures.empty()) {
      std::cout << "PASS " << e.label() << ": " << actual_line(r.summary) << "\n";
      ++passed;
      return;
    }
    std::string what;
    for (const std::string& f : r.check.failures) what += (what.empty() ? "" : "; ") + f;
    std::cout << "FAIL " << e.label() << ": " << what << "\n";
    ++failed;
  });

  for (const auto& [path, file_edits] : edits) {
    const RegressionFile* file = edited.at(path);
    try {
      // Edit the text as it is now, and only if it is still what was tested.
      const std::string now = read_text_file(path, limits::kScenarioFileBytes);
      VOMCTS_CHECK(now == file->text, path, ": changed while the tests ran; not updated");
      write_file_atomically(path, apply_scalar_edits(now, file_edits, path));
      for (const ScalarEdit& ed : file_edits)
        std::cout << "updated " << path << ":" << ed.mark.line + 1 << ": hash " << ed.old_text
                  << " -> " << ed.new_text << "\n";
    } catch (const Error& err) {
      std::cerr << "vomcts: error: " << one_line(err.what()) << "\n";
      const auto n = static_cast<int>(file_edits.size());
      passed -= n;  // their pins were not written: they still fail
      failed += n;
    }
  }
  std::cout << passed << " passed, " << failed << " failed\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_test_command(CLI::App& app, Action& chosen) {
  static TestArgs args;
  auto* cmd = app.add_subcommand("test", "Run the expect: cases of scenario files (regression tests)");
  cmd->add_option("paths", args.paths, "scenario files or folders (every *.yaml below)")->required();
  cmd->add_option("--jobs,-j", args.jobs, "cases run in parallel")->transform(decimal_in(1, 256));
  cmd->add_flag("--update", args.update,
                "rewrite the pinned hash of each case whose other expectations hold");
  add_plugin_option(*cmd, args.plugins);
  cmd->callback([&chosen] {
    chosen = [] {
      load_plugins(args.plugins);
      return run_tests(args);
    };
  });
}

}  // namespace vomcts::cli
