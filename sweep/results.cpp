#include "sweep/results.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/version.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts {

namespace {

/// What every row of a cell carries, finished or failed: the cell (key,
/// config, labels, plugin, grid, params, seed).
nlohmann::json cell_fields(const Cell& cell) {
  nlohmann::json row;
  const CellGroup& g = *cell.group;
  row["key"] = cell.key;
  row["config"] = cell.config_text();
  row["scenario"] = g.scenario;
  row["planner"] = g.planner;
  row["planner_name"] = g.planner_name;
  if (!g.plugin_file.empty()) {
    row["plugin"] = g.plugin_file;
    row["plugin_hash"] = g.plugin_hash;
  }
  row["grid"] = cell.grid();
  row["params"] = cell.params().values();
  row["seed"] = cell.seed;
  return row;
}

}  // namespace

nlohmann::json episode_row(const Cell& cell, const EpisodeRecord& record,
                           const std::string& record_file) {
  using nlohmann::json;
  const EpisodeSummary& s = record.summary;
  json row = cell_fields(cell);
  row["outcome"] = to_string(s.outcome);
  row["steps"] = s.steps;
  row["discounted_return"] = s.discounted_return;
  row["undiscounted_return"] = s.undiscounted_return;
  row["collided_while_moving"] = s.collided_while_moving;
  row["any_collision"] = s.any_collision;
  if (s.collision) {
    const ContactEvent& c = *s.collision;
    row["collision"] = {{"body", c.kind == BodyKind::wall ? "wall" : "obstacle"},
                        {"body_id", c.body_id},
                        {"step", c.step},
                        {"time", c.time},
                        {"robot_moving", c.robot_moving},
                        {"missed_by_step_end", c.missed_by_step_end}};
  } else {
    row["collision"] = nullptr;
  }
  row["contacts"] = s.contacts;
  row["contacts_missed_by_step_end"] = s.contacts_missed_by_step_end;
  row["path_length"] = s.path_length;
  row["min_clearance"] = s.min_clearance;
  row["mean_planning_time"] = s.mean_planning_time;
  row["max_planning_time"] = s.max_planning_time;
  json ns = json::array();
  for (const StepRecord& st : record.steps) ns.push_back(std::llround(st.planning_time * 1e9));
  row["planning_ns"] = ns;
  row["warnings"] = s.warnings;
  row["metrics"] = metrics_json(s.metrics).at("values");
  row["metric_settings"] = metric_settings_json(s.metrics.settings);
  row["hash"] = hash_hex(s.hash);
  row["version"] = record.version;
  if (!record_file.empty()) row["record"] = record_file;
  return row;
}

nlohmann::json error_row(const Cell& cell, const std::string& message) {
  nlohmann::json row = cell_fields(cell);
  row["outcome"] = kErrorOutcome;
  row["error"] = message;
  row["rerun"] = rerun_command(cell);
  row["version"] = kVersion;
  return row;
}

bool is_error_row(const nlohmann::json& row) {
  const auto outcome = row.find("outcome");
  const auto error = row.find("error");
  return outcome != row.end() && *outcome == kErrorOutcome && error != row.end() && error->is_string();
}

std::string row_field_problem(const nlohmann::json& row) {
  using T = nlohmann::json::value_t;
  // What report, merge and compare take from a row, by type; a field absent
  // here is left to the reader that needs it (which names it when missing).
  static const std::vector<std::pair<const char*, std::vector<T>>> kTypes = {
      {"config", {T::string}},
      {"scenario", {T::string}},
      {"planner", {T::string}},
      {"planner_name", {T::string}},
      {"plugin", {T::string}},
      {"plugin_hash", {T::string}},
      {"record", {T::string}},
      {"outcome", {T::string}},
      {"hash", {T::string}},
      {"error", {T::string}},
      {"rerun", {T::string}},
      {"grid", {T::object}},
      {"steps", {T::number_unsigned}},
      {"contacts", {T::number_unsigned}},
      {"contacts_missed_by_step_end", {T::number_unsigned}},
      {"warnings", {T::number_unsigned}},
      {"collided_while_moving", {T::boolean}},
      {"any_collision", {T::boolean}},
      {"discounted_return", {T::number_float, T::number_integer, T::number_unsigned}},
      {"undiscounted_return", {T::number_float, T::number_integer, T::number_unsigned}},
      {"path_length", {T::number_float, T::number_integer, T::number_unsigned}},
      {"collision", {T::null, T::object}},
      {"metrics", {T::object}},
      {"planning_ns", {T::array}},
  };
  for (const auto& [name, types] : kTypes) {
    const auto it = row.find(name);
    if (it != row.end() && std::find(types.begin(), types.end(), it->type()) == types.end())
      return detail::concat("field '", name, "' has the wrong type (", it->type_name(), ": ",
                            it->dump().substr(0, 64), ")");
  }
  if (const auto it = row.find("seed"); it != row.end()) {
    if (!it->is_number_unsigned() || it->get<std::uint64_t>() > static_cast<std::uint64_t>(limits::kMaxSeed))
      return detail::concat("field 'seed' is not a whole number in [0, ", limits::kMaxSeed, "]: ",
                            it->dump().substr(0, 64));
  }
  if (const auto it = row.find("planning_ns"); it != row.end())
    for (const nlohmann::json& ns : *it)
      if (!ns.is_number() || ns.get<double>() < 0.0)
        return "field 'planning_ns' holds " + ns.dump().substr(0, 64) + " (want non-negative numbers)";
  return "";
}

std::string unfinished_row_problem(const nlohmann::json& row) {
  using T = nlohmann::json::value_t;
  // Rows of every version have had these (metrics came later and are optional).
  static const std::vector<std::pair<const char*, std::vector<T>>> kFields = {
      {"seed", {T::number_unsigned}},
      {"outcome", {T::string}},
      {"steps", {T::number_unsigned, T::number_integer}},
      {"discounted_return", {T::number_float, T::number_integer, T::number_unsigned}},
      {"undiscounted_return", {T::number_float, T::number_integer, T::number_unsigned}},
      {"collision", {T::null, T::object}},
      {"path_length", {T::number_float, T::number_integer, T::number_unsigned}},
      {"planning_ns", {T::array}},
      {"hash", {T::string}},
  };
  for (const auto& [name, types] : kFields) {
    if (!row.contains(name)) return detail::concat("field '", name, "' missing");
    if (std::find(types.begin(), types.end(), row.at(name).type()) == types.end())
      return detail::concat("field '", name, "' has the wrong type (", row.at(name).type_name(), ")");
  }
  if (!outcome_from_string(row.at("outcome").get<std::string>()))
    return "field 'outcome' is not an outcome: '" + row.at("outcome").get<std::string>().substr(0, 64) + "'";
  return "";
}

EpisodeMetrics row_metrics(const nlohmann::json& row, const std::string& where) {
  using nlohmann::json;
  EpisodeMetrics m;
  try {
    if (row.contains("metrics")) {
      metric_values_from_json(row.at("metrics"), m);
      return m;
    }
    const auto outcome = outcome_from_string(row.at("outcome").get<std::string>());
    VOMCTS_CHECK(outcome, "unknown outcome ", row.at("outcome").dump());
    std::optional<BodyKind> body;
    if (const json& c = row.value("collision", json()); c.is_object())
      body = c.at("body").get<std::string>() == "wall" ? BodyKind::wall : BodyKind::obstacle;
    set_outcome_metrics(m, *outcome, body, std::nullopt);  // the row kept no contact shares
    if (row.contains("path_length")) m[MetricId::path_length] = row.at("path_length").get<double>();
    std::vector<double> times;
    for (const json& ns : row.value("planning_ns", json::array())) times.push_back(ns.get<double>() * 1e-9);
    set_planning_metrics(m, std::move(times));
  } catch (const json::exception& e) {
    throw Error(detail::concat(where, ": ", e.what()));
  } catch (const Error& e) {
    throw Error(detail::concat(where, ": ", e.what()));
  }
  return m;
}

std::string key_group(const std::string& key) {
  const std::size_t slash = key.rfind('/');
  return slash == std::string::npos ? key : key.substr(0, slash);
}

std::vector<GroupGap> group_gaps(const nlohmann::json& expected_groups,
                                 const std::vector<nlohmann::json>& rows) {
  std::map<std::string, GroupGap> groups;
  if (expected_groups.is_object())
    for (const auto& [group, cells] : expected_groups.items())
      if (cells.is_number_unsigned()) {
        GroupGap& g = groups[group];
        g.group = group;
        g.expected = g.missing = cells.get<int>();
      }
  for (const nlohmann::json& row : rows) {
    const auto it = groups.find(key_group(row["key"].get<std::string>()));
    GroupGap* g = it != groups.end() ? &it->second : nullptr;
    if (g && g->missing > 0) --g->missing;
    if (!is_error_row(row)) continue;
    if (!g) {
      g = &groups[key_group(row["key"].get<std::string>())];
      g->group = key_group(row["key"].get<std::string>());
    }
    ++g->failed;
  }
  std::vector<GroupGap> out;
  for (auto& [name, g] : groups)
    if (g.missing > 0 || g.failed > 0) out.push_back(g);
  return out;
}

std::string row_grid_key(const nlohmann::json& row) {
  std::string out;
  const nlohmann::json grid = row.value("grid", nlohmann::json::object());  // items() needs it alive
  for (const auto& [k, v] : grid.items())
    out += (out.empty() ? "" : ",") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  return out;
}

namespace {

/// Reads the rows of an episodes.jsonl text or file, line by line, handing
/// each valid row to `take(row, line)`; returns the valid prefix's length
/// and whether the last line was torn. One set of rules for every reader.
class RowLines {
 public:
  explicit RowLines(std::string name) : name_(std::move(name)) {}

  /// Refuses the next line once it is longer than a row may be.
  void check_length(std::size_t bytes) const {
    VOMCTS_CHECK(bytes <= limits::kSweepRowBytes, name_, ":", line_ + 1, ": a row longer than ",
                 limits::kSweepRowBytes, " bytes: the file is damaged (or not a sweep's rows)");
  }

  /// false when the line was the torn tail (reading stops).
  template <class Take>
  bool add(std::string_view text, bool complete, bool last, Take&& take) {
    check_length(text.size());
    ++line_;
    nlohmann::json row = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
    const bool valid = complete && row.is_object() && row.contains("key") && row["key"].is_string();
    if (!valid) {
      if (last) {
        torn_tail = true;
        return false;
      }
      throw Error(detail::concat(name_, ":", line_,
                                 ": not a sweep row (a JSON object with a \"key\"); the file is "
                                 "damaged: move it away or repair that line"));
    }
    take(std::move(row), line_);
    valid_bytes += text.size() + 1;
    return true;
  }

  std::uintmax_t valid_bytes = 0;
  bool torn_tail = false;

 private:
  std::string name_;
  int line_ = 0;
};

template <class Take>
void read_row_lines(const std::string& text, RowLines& lines, Take&& take) {
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t nl = text.find('\n', begin);
    const bool complete = nl != std::string::npos;
    const std::size_t end = complete ? nl : text.size();
    const bool last = !complete || nl + 1 == text.size();
    if (!lines.add(std::string_view(text).substr(begin, end - begin), complete, last, take)) break;
    begin = end + 1;
  }
}

/// false: `path` does not exist (no rows). Streamed in chunks: a complete
/// line is held back until more bytes show it is not the file's last.
template <class Take>
bool read_row_file(const std::string& path, RowLines& lines, Take&& take) {
  if (!std::filesystem::exists(path)) return false;
  std::string held;     // the last complete line, not yet handed on
  bool holding = false;
  std::string partial;  // bytes after the last newline
  bool stopped = false;
  read_file_chunks(path, std::numeric_limits<std::size_t>::max(), [&](std::string_view chunk) {
    while (!stopped && !chunk.empty()) {
      if (holding) {  // more bytes follow it: it is not the last line
        holding = false;
        stopped = !lines.add(held, true, false, take);
        if (stopped) return;
      }
      const std::size_t nl = chunk.find('\n');
      lines.check_length(partial.size() + std::min(nl, chunk.size()));  // before holding it
      if (nl == std::string_view::npos) {
        partial.append(chunk);
        return;
      }
      partial.append(chunk.substr(0, nl));
      held.swap(partial);
      partial.clear();
      holding = true;
      chunk.remove_prefix(nl + 1);
    }
  });
  if (stopped) return true;
  if (holding && !lines.add(held, true, partial.empty(), take)) return true;
  if (!partial.empty()) lines.add(partial, false, true, take);
  return true;
}

/// Whole rows, read by `read(lines, take)` (a text or a file).
template <class Read>
RowsFile collect_rows(const std::string& name, Read&& read) {
  RowsFile f;
  RowLines lines(name);
  std::unordered_map<std::string, int> line_of;  // key -> line, for rows that appear twice
  read(lines, [&](nlohmann::json&& row, int line) {
    const std::string problem = row_field_problem(row);
    VOMCTS_CHECK(problem.empty(), name, ":", line, ": ", problem);
    const auto [it, fresh] = line_of.emplace(row["key"].get<std::string>(), line);
    VOMCTS_CHECK(fresh, name, ":", line, ": cell ", it->first, " appears twice (also line ", it->second,
                 "): the file is damaged; remove one of the two lines");
    f.rows.push_back(std::move(row));
    f.lines.push_back(line);
  });
  f.valid_bytes = lines.valid_bytes;
  f.torn_tail = lines.torn_tail;
  return f;
}

}  // namespace

RowsFile parse_rows(const std::string& text, const std::string& name) {
  return collect_rows(name, [&](RowLines& lines, auto&& take) { read_row_lines(text, lines, take); });
}

RowsFile read_rows(const std::string& path) {
  return collect_rows(path, [&](RowLines& lines, auto&& take) { read_row_file(path, lines, take); });
}

RowIndex read_row_index(const std::string& path) {
  RowIndex index;
  RowLines lines(path);
  read_row_file(path, lines, [&](nlohmann::json&& row, int line) {
    RowStub stub;
    stub.key = row["key"].get<std::string>();
    if (const auto it = row.find("config"); it != row.end() && it->is_string()) stub.config = it->get<std::string>();
    stub.failed = is_error_row(row);
    if (!stub.failed) stub.unfinished = unfinished_row_problem(row);
    stub.line = line;
    index.rows.push_back(std::move(stub));
  });
  index.valid_bytes = lines.valid_bytes;
  index.torn_tail = lines.torn_tail;
  return index;
}

RowAppender::RowAppender(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  VOMCTS_CHECK(fd_ >= 0, path, ": cannot open for appending: ", std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw Error(detail::concat(path, ": another vomcts process is writing this folder (the file "
                                     "is locked); wait for it or choose another --out"));
  }
  try {
    existing_ = read_row_index(path);
  } catch (...) {
    ::close(fd_);
    throw;
  }
  if (existing_.torn_tail && ::ftruncate(fd_, static_cast<off_t>(existing_.valid_bytes)) != 0) {
    const int err = errno;
    ::close(fd_);
    throw Error(detail::concat(path, ": cannot cut off the torn last line: ", std::strerror(err)));
  }
}

RowAppender::~RowAppender() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void RowAppender::write_all(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    VOMCTS_CHECK(n > 0, path_, ": write failed: ", std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

void RowAppender::drop_rows(const std::vector<std::string>& keys) {
  if (keys.empty()) return;
  const std::unordered_set<std::string> drop(keys.begin(), keys.end());
  const std::string tmp = path_ + ".retry.tmp";
  const int fd = ::open(tmp.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  VOMCTS_CHECK(fd >= 0, tmp, ": cannot create: ", std::strerror(errno));
  const int old_fd = fd_;
  RowIndex kept;
  try {
    VOMCTS_CHECK(::flock(fd, LOCK_EX | LOCK_NB) == 0, tmp, ": another vomcts process holds it");
    fd_ = fd;  // write_all writes here
    RowLines lines(path_);
    read_row_file(path_, lines, [&](nlohmann::json&& row, int) {
      if (drop.count(row["key"].get<std::string>())) return;
      const std::string line = row.dump() + "\n";
      write_all(line);
      RowStub stub;
      stub.key = row["key"].get<std::string>();
      if (const auto it = row.find("config"); it != row.end() && it->is_string()) stub.config = it->get<std::string>();
      stub.failed = is_error_row(row);
      if (!stub.failed) stub.unfinished = unfinished_row_problem(row);
      stub.line = static_cast<int>(kept.rows.size()) + 1;
      kept.valid_bytes += line.size();
      kept.rows.push_back(std::move(stub));
    });
    VOMCTS_CHECK(::fsync(fd) == 0, tmp, ": fsync failed: ", std::strerror(errno));
    VOMCTS_CHECK(::rename(tmp.c_str(), path_.c_str()) == 0, path_, ": cannot replace: ", std::strerror(errno));
  } catch (...) {
    fd_ = old_fd;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(old_fd);  // the new file is locked and in place
  existing_ = std::move(kept);
}

void RowAppender::append(const nlohmann::json& row) {
  const std::string line = row.dump() + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  write_all(line);
}

void RowAppender::append_torn_and_exit(const nlohmann::json& row) {
  const std::string line = row.dump() + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  write_all(line.substr(0, line.size() / 2));
  std::_Exit(137);
}

std::vector<nlohmann::json> comparable_rows(std::vector<nlohmann::json> rows) {
  for (nlohmann::json& r : rows) {
    for (const char* f : {"mean_planning_time", "max_planning_time", "planning_ns", "version", "record"})
      r.erase(f);
    if (r.contains("metrics") && r["metrics"].is_object())
      for (const MetricInfo& m : metric_table())
        if (m.wall_clock) r["metrics"].erase(m.name);
  }
  std::sort(rows.begin(), rows.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a["key"].get<std::string>() < b["key"].get<std::string>();
  });
  return rows;
}

}  // namespace vomcts
