#include "sweep/results.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts {

nlohmann::json episode_row(const Cell& cell, const EpisodeRecord& record,
                           const std::string& record_file) {
  using nlohmann::json;
  const EpisodeSummary& s = record.summary;
  json row;
  row["key"] = cell.key;
  row["config"] = cell.config;
  row["scenario"] = cell.scenario;
  row["planner"] = cell.planner;
  row["planner_name"] = cell.planner_name;
  if (!cell.plugin_file.empty()) {
    row["plugin"] = cell.plugin_file;
    row["plugin_hash"] = cell.plugin_hash;
  }
  row["grid"] = cell.grid;
  row["params"] = cell.params->values();
  row["seed"] = cell.seed;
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

std::string row_grid_key(const nlohmann::json& row) {
  std::string out;
  const nlohmann::json grid = row.value("grid", nlohmann::json::object());  // items() needs it alive
  for (const auto& [k, v] : grid.items())
    out += (out.empty() ? "" : ",") + k + "=" + (v.is_string() ? v.get<std::string>() : v.dump());
  return out;
}

RowsFile parse_rows(const std::string& text, const std::string& name) {
  RowsFile f;
  std::size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {
    ++line;
    const std::size_t nl = text.find('\n', begin);
    const bool complete = nl != std::string::npos;
    const std::size_t end = complete ? nl : text.size();
    const bool last = !complete || nl + 1 == text.size();
    nlohmann::json row = nlohmann::json::parse(text.begin() + static_cast<std::ptrdiff_t>(begin),
                                               text.begin() + static_cast<std::ptrdiff_t>(end),
                                               nullptr, false);
    const bool valid = complete && row.is_object() && row.contains("key") && row["key"].is_string();
    if (!valid) {
      if (last) {
        f.torn_tail = true;
        break;
      }
      throw Error(detail::concat(name, ":", line,
                                 ": not a sweep row (a JSON object with a \"key\"); the file is "
                                 "damaged: move it away or repair that line"));
    }
    f.rows.push_back(std::move(row));
    f.lines.push_back(line);
    begin = end + 1;
    f.valid_bytes = begin;
  }
  return f;
}

RowsFile read_rows(const std::string& path) {
  if (!std::filesystem::exists(path)) return {};
  return parse_rows(read_text_file(path, std::size_t{4} << 30), path);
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
    existing_ = read_rows(path);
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
