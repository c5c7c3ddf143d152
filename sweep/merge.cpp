#include "sweep/merge.hpp"

#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "sim/atomic_file.hpp"
#include "sweep/results.hpp"
#include "sweep/summary.hpp"

namespace vomcts {

namespace {

namespace fs = std::filesystem;

/// Everything a merge will write, gathered and checked before anything is.
struct MergePlan {
  std::vector<nlohmann::json> rows;
  std::vector<std::pair<fs::path, fs::path>> record_copies;  ///< from -> to
  std::string info;                                          ///< sweep.json text, "" when none
  std::size_t out_rows = 0;  ///< rows OUT's own episodes.jsonl held when planned
  MergeStats stats;
};

/// A row's `record` as a path inside a sweep folder: relative, and without
/// a ".." or "." step, so a copy to OUT/record stays inside OUT (a row is an
/// input: "../victim.txt" must not overwrite a file beside --out).
/// Throws naming `where`.
fs::path contained_record(const std::string& record, const std::string& where) {
  const fs::path rel(record);
  bool plain = !record.empty() && rel.is_relative() && !rel.has_root_name();
  for (const fs::path& part : rel)
    plain = plain && part != ".." && part != "." && !part.empty();
  VOMCTS_CHECK(plain, where, ": record '", record.substr(0, 200),
               "' is not a path inside the sweep folder (relative, without . or ..)");
  return rel;
}

/// Reads and checks every input (and OUT's own rows, when it has some)
/// without creating or changing anything.
MergePlan plan_merge(const std::vector<std::string>& inputs, const fs::path& out_dir) {
  MergePlan plan;
  std::map<std::string, std::pair<std::string, std::size_t>> taken;  // key -> config, index in rows
  auto take = [&](const RowsFile& f, const std::string& name, const fs::path& from) {
    if (f.torn_tail) ++plan.stats.torn_tails;
    for (std::size_t i = 0; i < f.rows.size(); ++i) {
      const nlohmann::json& row = f.rows[i];
      const std::string key = row["key"].get<std::string>();
      const std::string config = row.value("config", std::string());
      const auto [it, fresh] = taken.emplace(key, std::make_pair(config, plan.rows.size()));
      // A cell that failed in one folder and ran in another: the episode's row wins.
      const bool replaces_error = !fresh && is_error_row(plan.rows[it->second.second]) && !is_error_row(row);
      if (!fresh) {
        VOMCTS_CHECK(it->second.first == config, name, ":", f.lines[i], ": cell ", key,
                     " also appears with other settings (config ", it->second.first, " vs ", config,
                     "): these folders come from different specs");
        ++plan.stats.duplicates;
        if (!replaces_error) continue;
      }
      if (row.contains("record") && from != out_dir) {
        const fs::path rel =
            contained_record(row["record"].get<std::string>(), detail::concat(name, ":", f.lines[i]));
        fs::path step = out_dir;
        for (const fs::path& part : rel)
          VOMCTS_CHECK(!fs::is_symlink(step /= part), name, ":", f.lines[i], ": ", step.string(),
                       " is a symbolic link: merge writes records only into folders and files of its own");
        VOMCTS_CHECK(fs::is_regular_file(from / rel), name, ":", f.lines[i], ": record ",
                     (from / rel).string(), " not found");
        plan.record_copies.emplace_back(from / rel, out_dir / rel);
      }
      if (replaces_error) plan.rows[it->second.second] = row;
      else plan.rows.push_back(row);
    }
  };
  auto take_info = [&](const fs::path& dir) {
    if (!fs::exists(dir / kSweepInfoFile)) return;
    const std::string other = read_text_file((dir / kSweepInfoFile).string());
    VOMCTS_CHECK(plan.info.empty() || other == plan.info, (dir / kSweepInfoFile).string(),
                 ": differs from the other folders' sweep.json (different specs?)");
    plan.info = other;
  };
  if (fs::is_regular_file(out_dir / kEpisodesFile)) {
    const RowsFile own = read_rows((out_dir / kEpisodesFile).string());
    plan.out_rows = own.rows.size();
    take(own, (out_dir / kEpisodesFile).string(), out_dir);
    take_info(out_dir);
  }
  for (const std::string& in : inputs) {
    const fs::path dir = fs::absolute(in).lexically_normal();
    if (dir == out_dir) continue;  // already taken
    const fs::path rows_path = dir / kEpisodesFile;
    take(read_rows(rows_path.string()), rows_path.string(), dir);
    take_info(dir);
  }
  // The checks `vomcts report` makes of every row (outcome, counts, types):
  // a merge must not produce a folder that report then refuses.
  try {
    summarize_rows(plan.rows, SweepInfo{});
  } catch (const Error& e) {
    throw Error(detail::concat("merge: the merged rows would not report: ", e.what()));
  }
  return plan;
}

}  // namespace

MergeStats merge_runs(const std::vector<std::string>& inputs, const std::string& out) {
  VOMCTS_CHECK(!inputs.empty(), "merge: no input folders");
  for (const std::string& in : inputs)
    VOMCTS_CHECK(fs::is_directory(in) && fs::is_regular_file(fs::path(in) / kEpisodesFile), in,
                 ": not a sweep folder (no ", kEpisodesFile, " in it)");
  const fs::path out_dir = fs::absolute(out).lexically_normal();
  VOMCTS_CHECK(!fs::exists(out_dir) || fs::is_directory(out_dir), out, ": exists and is not a folder");
  // Read and check everything first: a merge that fails leaves no trace.
  MergePlan plan = plan_merge(inputs, out_dir);

  const bool made_out = !fs::exists(out_dir);
  std::vector<fs::path> made_files;
  try {
    fs::create_directories(out_dir);
    // Holding OUT's row file open locks it against a sweep writing there now;
    // its rows must still be the ones planned with.
    const bool had_rows = fs::exists(out_dir / kEpisodesFile);
    RowAppender lock((out_dir / kEpisodesFile).string());
    if (!had_rows) made_files.push_back(out_dir / kEpisodesFile);
    VOMCTS_CHECK(lock.existing().rows.size() == plan.out_rows, (out_dir / kEpisodesFile).string(),
                 ": changed while merging (a sweep writing there?)");
    for (const auto& [from, to] : plan.record_copies) {
      if (!fs::exists(to)) made_files.push_back(to);
      fs::create_directories(to.parent_path());
      fs::copy_file(from, to, fs::copy_options::overwrite_existing);
      // A record merge writes is its own file: not the source's mode (read-only, executable...).
      fs::permissions(to, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                              fs::perms::others_read);
    }
    std::string text;
    for (const nlohmann::json& r : plan.rows) text += r.dump() + "\n";
    write_file_atomically((out_dir / kEpisodesFile).string(), text);
    if (!plan.info.empty()) write_file_atomically((out_dir / kSweepInfoFile).string(), plan.info);
  } catch (...) {
    std::error_code ignored;
    if (made_out) {
      fs::remove_all(out_dir, ignored);
    } else {
      for (const fs::path& f : made_files) fs::remove(f, ignored);
    }
    throw;
  }
  plan.stats.rows = static_cast<int>(plan.rows.size());
  return plan.stats;
}

}  // namespace vomcts
