#include "sweep/merge.hpp"

#include <filesystem>
#include <map>

#include "core/error.hpp"
#include "sim/atomic_file.hpp"
#include "sweep/results.hpp"

namespace vomcts {

MergeStats merge_runs(const std::vector<std::string>& inputs, const std::string& out) {
  namespace fs = std::filesystem;
  VOMCTS_CHECK(!inputs.empty(), "merge: no input folders");
  // Check every input before creating anything, so a bad call leaves no folder behind.
  for (const std::string& in : inputs)
    VOMCTS_CHECK(fs::is_directory(in) && fs::is_regular_file(fs::path(in) / kEpisodesFile), in,
                 ": not a sweep folder (no ", kEpisodesFile, " in it)");
  fs::create_directories(out);
  const fs::path out_dir = fs::absolute(out).lexically_normal();
  // Holding OUT's row file open locks it against a sweep writing there now.
  RowAppender lock((out_dir / kEpisodesFile).string());

  MergeStats stats;
  std::vector<nlohmann::json> merged;
  std::map<std::string, std::string> config_of;  // key -> config
  std::string info;
  const fs::path info_path = out_dir / kSweepInfoFile;
  if (fs::exists(info_path)) info = read_text_file(info_path.string());
  auto take = [&](const std::vector<nlohmann::json>& rows, const std::vector<int>& lines,
                  const std::string& name, const fs::path& from) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      nlohmann::json row = rows[i];
      const std::string key = row["key"].get<std::string>();
      const std::string config = row.value("config", std::string());
      const auto [it, fresh] = config_of.emplace(key, config);
      if (!fresh) {
        VOMCTS_CHECK(it->second == config, name, ":", lines[i], ": cell ", key,
                     " also appears with other settings (config ", it->second, " vs ", config,
                     "): these folders come from different specs");
        ++stats.duplicates;
        continue;
      }
      if (row.contains("record") && from != out_dir) {
        const fs::path rel = row["record"].get<std::string>();
        fs::create_directories((out_dir / rel).parent_path());
        fs::copy_file(from / rel, out_dir / rel, fs::copy_options::overwrite_existing);
      }
      merged.push_back(std::move(row));
    }
  };
  take(lock.existing().rows, lock.existing().lines, (out_dir / kEpisodesFile).string(), out_dir);

  for (const std::string& in : inputs) {
    const fs::path dir = fs::absolute(in).lexically_normal();
    if (dir == out_dir) continue;  // already taken
    const fs::path rows_path = dir / kEpisodesFile;
    VOMCTS_CHECK(fs::is_regular_file(rows_path), rows_path.string(), ": not found");
    const RowsFile f = read_rows(rows_path.string());
    if (f.torn_tail) ++stats.torn_tails;
    if (fs::exists(dir / kSweepInfoFile)) {
      const std::string other = read_text_file((dir / kSweepInfoFile).string());
      VOMCTS_CHECK(info.empty() || other == info, (dir / kSweepInfoFile).string(),
                   ": differs from the other folders' sweep.json (different specs?)");
      info = other;
    }
    take(f.rows, f.lines, rows_path.string(), dir);
  }
  std::string text;
  for (const nlohmann::json& r : merged) text += r.dump() + "\n";
  write_file_atomically((out_dir / kEpisodesFile).string(), text);
  if (!info.empty()) write_file_atomically(info_path.string(), info);
  stats.rows = static_cast<int>(merged.size());
  return stats;
}

}  // namespace vomcts
