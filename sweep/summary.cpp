#include "sweep/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <tuple>

#include "core/error.hpp"
#include "core/params.hpp"
#include "sim/atomic_file.hpp"
#include "sweep/results.hpp"

namespace vomcts {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

template <class T>
T field(const json& j, const char* key, const std::string& where) {
  VOMCTS_CHECK(j.contains(key), where, ": missing field '", key, "'");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw Error(detail::concat(where, ": field '", key, "' has the wrong type"));
  }
}

std::string num(double v) { return csv_number(v); }

}  // namespace

std::string csv_field(const std::string& c) {
  if (c.find_first_of(",\"\n") == std::string::npos) return c;
  std::string q = "\"";
  for (const char ch : c) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

MetricSummary summarize_metric(MetricKind kind, const std::vector<double>& values) {
  MetricSummary out;
  out.n = static_cast<int>(values.size());
  if (kind == MetricKind::binary) {
    int k = 0;
    for (double v : values) k += v != 0.0;
    out.mean = out.n > 0 ? static_cast<double>(k) / out.n : std::nan("");
    std::tie(out.ci_low, out.ci_high) = wilson_interval(k, out.n);
  } else {
    const MeanSummary m = summarize(values);
    out.mean = m.mean;
    out.ci_low = m.ci_low;
    out.ci_high = m.ci_high;
  }
  return out;
}

SweepInfo parse_sweep_info(const std::string& text, const std::string& name) {
  const json j = json::parse(text, nullptr, false);
  VOMCTS_CHECK(j.is_object(), name, ": not a JSON object");
  SweepInfo info;
  try {
    info.name = j.value("name", std::string());
    info.scenarios = j.value("scenarios", std::vector<std::string>());
    for (const json& p : j.value("planners", json::array()))
      info.planners.push_back({p.at("label").get<std::string>(), p.at("planner").get<std::string>(),
                               p.value("has_x", false)});
    const json r = j.value("report", json::object());
    info.report.x = r.value("x", std::string());
    info.report.x_label = r.value("x_label", info.report.x);
    info.report.x_log = r.value("x_log", true);
    for (const json& f : r.value("figures", json::array())) {
      FigureSet set{f.at("name").get<std::string>(), f.value("title", f.at("name").get<std::string>()),
                    f.at("planners").get<std::vector<std::string>>(),
                    f.value("no_band", std::vector<std::string>()), {}};
      for (const std::string& m : f.value("metrics", std::vector<std::string>())) {
        const auto id = metric_from_name(m);
        VOMCTS_CHECK(id, name, ": report.figures: unknown metric '", m, "' (known: ", metric_names(), ")");
        // A metric listed twice is drawn once (one figure, one set of data columns).
        if (std::find(set.metrics.begin(), set.metrics.end(), *id) == set.metrics.end()) set.metrics.push_back(*id);
      }
      info.report.figures.push_back(std::move(set));
    }
  } catch (const json::exception& e) {
    throw Error(detail::concat(name, ": ", e.what()));
  }
  return info;
}

SweepInfo read_sweep_info(const std::string& dir) {
  const std::string path = (fs::path(dir) / kSweepInfoFile).string();
  if (!fs::exists(path)) return {};
  return parse_sweep_info(read_text_file(path), path);
}

std::vector<json> read_rows_for_report(const std::string& dir) {
  const std::string path = (fs::path(dir) / kEpisodesFile).string();
  VOMCTS_CHECK(fs::is_regular_file(path), path, ": not found (run `vomcts sweep SPEC --out ", dir,
               "` first)");
  RowsFile f = read_rows(path);
  if (f.torn_tail)
    std::cerr << "vomcts: note: " << path
              << ": the last line is torn (a sweep was killed); left out, the next sweep redoes it\n";
  return std::move(f.rows);
}

std::vector<GroupSummary> summarize_rows(const std::vector<json>& rows, const SweepInfo& info) {
  struct Acc {
    GroupSummary g;
    std::vector<double> returns;
    std::vector<double> plan;  // s, every step
    std::vector<double> goal_steps;
    std::array<std::vector<double>, kMetricCount> metrics;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Acc> groups;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& r = rows[i];
    if (is_error_row(r)) continue;  // a failed cell: counted by group_gaps, not an episode
    const std::string where = detail::concat("row ", i + 1, " (", r.value("key", "?"), ")");
    const std::string scenario = field<std::string>(r, "scenario", where);
    const std::string planner = field<std::string>(r, "planner", where);
    const json grid = r.value("grid", json::object());
    const std::string params = row_grid_key(r);
    Acc& a = groups[{scenario, planner, params}];
    GroupSummary& g = a.g;
    if (g.episodes == 0) {
      g.scenario = scenario;
      g.planner = planner;
      g.planner_name = r.value("planner_name", planner);
      g.params = params;
      if (!info.report.x.empty() && grid.contains(info.report.x))
        if (const auto v = parse_real(grid[info.report.x].get<std::string>())) g.x = *v;
    }
    ++g.episodes;
    const std::string outcome = field<std::string>(r, "outcome", where);
    VOMCTS_CHECK(outcome_from_string(outcome), where, ": unknown outcome '", outcome, "'");
    const int steps = field<int>(r, "steps", where);
    if (outcome == "success") {
      ++g.successes;
      a.goal_steps.push_back(steps);
    }
    if (outcome == "out_of_bounds") ++g.out_of_bounds;
    if (outcome == "timeout") ++g.timeouts;
    if (field<bool>(r, "collided_while_moving", where)) ++g.collisions_moving;
    if (field<bool>(r, "any_collision", where)) ++g.collisions_any;
    a.returns.push_back(field<double>(r, "discounted_return", where));
    g.contacts += field<int>(r, "contacts", where);
    g.contacts_missed_by_step_end += field<int>(r, "contacts_missed_by_step_end", where);
    g.warnings += r.value("warnings", 0);
    for (const json& ns : r.value("planning_ns", json::array())) a.plan.push_back(ns.get<double>() * 1e-9);
    const EpisodeMetrics m = row_metrics(r, where);
    for (std::size_t k = 0; k < kMetricCount; ++k)
      if (m.values[k]) a.metrics[k].push_back(*m.values[k]);
  }

  std::vector<GroupSummary> out;
  for (auto& [key, a] : groups) {
    GroupSummary& g = a.g;
    g.success_ci = wilson_interval(g.successes, g.episodes);
    g.collision_ci = wilson_interval(g.collisions_moving, g.episodes);
    g.discounted_return = summarize(a.returns);
    const MeanSummary plan = summarize(a.plan);
    g.planning_steps = static_cast<long>(a.plan.size());
    g.plan_time_mean = plan.mean;
    g.plan_time_std = plan.std;
    g.plan_time_median = median(a.plan);
    g.steps_to_goal_mean = summarize(a.goal_steps).mean;
    g.steps_to_goal_median = median(a.goal_steps);
    for (const MetricInfo& info : metric_table()) {
      const auto k = static_cast<std::size_t>(info.id);
      g.metrics[k] = summarize_metric(info.kind, a.metrics[k]);
    }
    out.push_back(std::move(g));
  }
  auto rank = [](const std::vector<std::string>& order, const std::string& name) {
    const auto it = std::find(order.begin(), order.end(), name);
    return static_cast<long>(it - order.begin());  // unknown names: order.size()
  };
  std::vector<std::string> planner_order;
  for (const PlannerLabel& p : info.planners) planner_order.push_back(p.label);
  std::sort(out.begin(), out.end(), [&](const GroupSummary& a, const GroupSummary& b) {
    const auto ka = std::make_tuple(rank(info.scenarios, a.scenario), a.scenario,
                                    rank(planner_order, a.planner), a.planner,
                                    a.x.value_or(-HUGE_VAL), a.params);
    const auto kb = std::make_tuple(rank(info.scenarios, b.scenario), b.scenario,
                                    rank(planner_order, b.planner), b.planner,
                                    b.x.value_or(-HUGE_VAL), b.params);
    return ka < kb;
  });
  return out;
}

std::vector<std::string> summary_csv_columns(const SweepInfo& info) {
  const std::string x = info.report.x.empty() ? "x" : info.report.x;
  // The intervals of the two older rates are named after the rate
  // (success_rate_ci95_lo): `<metric>_ci95_lo` belongs to the metric set,
  // whose `collision` is any ending collision, not collision_rate's.
  std::vector<std::string> columns = {
      "scenario", "planner", "planner_name", "params", x, "episodes", "success_rate", "success_rate_ci95_lo",
      "success_rate_ci95_hi", "collision_rate", "collision_rate_ci95_lo", "collision_rate_ci95_hi",
      "any_collision_rate", "out_of_bounds_rate", "timeout_rate", "return_mean", "return_std", "return_ci95_lo",
      "return_ci95_hi", "plan_time_median", "plan_time_mean", "plan_time_std", "steps_to_goal_mean",
      "steps_to_goal_median", "contacts", "contacts_missed_by_step_end", "warnings"};
  // The metric set (docs/metrics.md), after the columns earlier versions wrote.
  for (const MetricInfo& m : metric_table())
    for (const char* part : {"_mean", "_ci95_lo", "_ci95_hi", "_n"}) columns.push_back(m.name + std::string(part));
  // The x column takes the grid parameter's name; one named like another
  // column is written grid_<name> (no other column starts with grid_).
  if (std::count(columns.begin(), columns.end(), x) > 1) columns[kSummaryXColumn] = "grid_" + x;
  return columns;
}

std::string summary_csv(const std::vector<GroupSummary>& groups, const SweepInfo& info) {
  std::string csv;
  for (const std::string& c : summary_csv_columns(info)) {
    if (!csv.empty()) csv += ',';
    csv += csv_field(c);
  }
  csv += "\n";
  for (const GroupSummary& g : groups) {
    const MeanSummary& r = g.discounted_return;
    const std::vector<std::string> cells = {
        g.scenario, g.planner, g.planner_name, g.params, g.x ? num(*g.x) : "",
        std::to_string(g.episodes), num(g.rate(g.successes)), num(g.success_ci.first),
        num(g.success_ci.second), num(g.rate(g.collisions_moving)), num(g.collision_ci.first),
        num(g.collision_ci.second), num(g.rate(g.collisions_any)), num(g.rate(g.out_of_bounds)),
        num(g.rate(g.timeouts)), num(r.mean), num(r.std), num(r.ci_low), num(r.ci_high),
        num(g.plan_time_median), num(g.plan_time_mean), num(g.plan_time_std),
        num(g.steps_to_goal_mean), num(g.steps_to_goal_median), std::to_string(g.contacts),
        std::to_string(g.contacts_missed_by_step_end), std::to_string(g.warnings)};
    std::vector<std::string> all = cells;
    for (const MetricSummary& m : g.metrics)
      for (const std::string& c : {num(m.mean), num(m.ci_low), num(m.ci_high), std::to_string(m.n)})
        all.push_back(c);
    std::string line;
    for (const std::string& c : all) {
      if (!line.empty()) line += ',';
      line += csv_field(c);
    }
    csv += line + "\n";
  }
  return csv;
}

}  // namespace vomcts
