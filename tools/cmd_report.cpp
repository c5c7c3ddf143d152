// `vomcts report DIR [--html]`: summary.csv and the paper-style figures of a
// sweep, and with --html a dashboard page of it (docs/viewer.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "core/error.hpp"
#include "core/params.hpp"
#include "render/web/viewer_data.hpp"
#include "sim/atomic_file.hpp"
#include "sweep/figures.hpp"
#include "sweep/results.hpp"
#include "sweep/summary.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

namespace {

std::string x_cell(const GroupSummary& g) {
  if (g.x) return format_real(*g.x);
  return g.params.empty() ? "-" : g.params;
}

/// "0.62 [0.48, 0.74]", "0.62" without an interval, "-" when undefined.
std::string metric_cell(const MetricSummary& m) {
  if (m.n == 0 || !std::isfinite(m.mean)) return "-";
  char buf[96];
  if (std::isfinite(m.ci_low) && std::isfinite(m.ci_high))
    std::snprintf(buf, sizeof buf, "%.3g [%.3g, %.3g]", m.mean, m.ci_low, m.ci_high);
  else
    std::snprintf(buf, sizeof buf, "%.3g", m.mean);
  return buf;
}

/// The Markdown table with the chosen metrics (`--metrics`), each as its
/// mean or rate with the 95% interval, over the episodes where it is defined.
void print_metric_table(const std::vector<GroupSummary>& groups, const SweepInfo& info,
                        const std::vector<MetricId>& metrics) {
  const std::string x = info.report.x.empty() ? "params" : info.report.x;
  std::string head = "| scenario | planner | " + x + " | n |", rule = "|---|---|---|---|";
  for (const MetricId id : metrics) {
    const MetricInfo& m = metric_info(id);
    head += std::string(" ") + m.name + (std::string(m.unit) == "1" ? "" : std::string(" (") + m.unit + ")") + " |";
    rule += "---|";
  }
  std::printf("%s\n%s\n", head.c_str(), rule.c_str());
  for (const GroupSummary& g : groups) {
    std::string line = "| " + g.scenario + " | " + g.planner + " | " + x_cell(g) + " | " +
                       std::to_string(g.episodes) + " |";
    for (const MetricId id : metrics) {
      line += ' ';  // appended piecewise: gcc 12 warns (-Wrestrict, falsely) on " " + string&&
      line += metric_cell(g.metric(id));
      line += " |";
    }
    std::printf("%s\n", line.c_str());
  }
}

/// A compact Markdown table of the summary, for terminals and docs.
void print_table(const std::vector<GroupSummary>& groups, const SweepInfo& info) {
  const std::string x = info.report.x.empty() ? "params" : info.report.x;
  std::printf("| scenario | planner | %s | n | success | collision (moving) | any collision | invalid action | return mean +- std | plan median s | plan mean s |\n",
              x.c_str());
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const GroupSummary& g : groups) {
    const MetricSummary& invalid = g.metric(MetricId::invalid_action);
    char invalid_cell[32] = "-";  // rows written before the outcome existed
    if (invalid.n > 0) std::snprintf(invalid_cell, sizeof invalid_cell, "%.2f", invalid.mean);
    std::printf("| %s | %s | %s | %d | %.2f | %.2f | %.2f | %s | %.2f +- %.2f | %.4g | %.4g |\n",
                g.scenario.c_str(), g.planner.c_str(), x_cell(g).c_str(), g.episodes, g.rate(g.successes),
                g.rate(g.collisions_moving), g.rate(g.collisions_any), invalid_cell, g.discounted_return.mean,
                std::isfinite(g.discounted_return.std) ? g.discounted_return.std : 0.0,
                g.plan_time_median, g.plan_time_mean);
  }
}
/// "metric thresholds: near_miss 0.2 m, ... (N episodes)" for each distinct
/// set of thresholds the rows were computed with (docs/metrics.md).
void print_metric_settings(const std::vector<nlohmann::json>& rows) {
  std::map<std::string, int> seen;
  for (const nlohmann::json& row : rows) {
    if (is_error_row(row)) continue;  // no episode ran
    std::string text = "not recorded (rows written before thresholds were kept)";
    if (row.contains("metric_settings") && row["metric_settings"].is_object()) {
      text.clear();
      for (const MetricSettingInfo& info : metric_setting_table()) {
        const nlohmann::json& v = row["metric_settings"].value(info.name, nlohmann::json());
        text += (text.empty() ? "" : ", ") + std::string(info.name) + " " +
                (v.is_number() ? format_real(v.get<double>()) : std::string("?")) + " " + info.unit;
      }
    }
    ++seen[text];
  }
  for (const auto& [text, n] : seen) std::printf("metric thresholds: %s (%d episodes)\n", text.c_str(), n);
}
/// The columns of the dashboard's episode table, and the row field each comes from.
const std::vector<std::pair<const char*, const char*>> kEpisodeColumns = {
    {"key", "key"},         {"scenario", "scenario"},           {"planner", "planner"},
    {"params", "grid"},     {"seed", "seed"},                   {"outcome", "outcome"},
    {"steps", "steps"},     {"return", "discounted_return"},    {"min_clearance", "min_clearance"},
    {"path_length", "path_length"}, {"hash", "hash"},           {"record", "record"},
    {"planner_name", "planner_name"}};

/// The sweep as the dashboard page reads it (docs/viewer.md): its info,
/// summary.csv's text, the figures as base64 PNG and one array per episode.
nlohmann::json dashboard_data(const std::string& dir, const std::vector<nlohmann::json>& rows,
                              const std::string& csv_text, const std::vector<std::string>& pngs) {
  using nlohmann::json;
  json columns = json::array();
  for (const auto& [name, field] : kEpisodeColumns) columns.push_back(name);
  json table = json::array();
  for (const json& row : rows) {
    json out = json::array();
    for (const auto& [name, field] : kEpisodeColumns) {
      const json v = row.value(field, json());
      if (std::string(field) == "grid") {
        out.push_back(row_grid_key(row));  // "simulations=10,c=2": the cell's grid values
      } else {
        out.push_back(v.is_number_float() ? json(std::stod(format_real(v.get<double>()))) : v);
      }
    }
    table.push_back(std::move(out));
  }
  json figures = json::array();
  for (const std::string& png : pngs)
    figures.push_back({{"name", std::filesystem::path(png).filename().string()},
                       {"png", web::base64(read_text_file(png))}});
  json info = json::object();
  try {
    info = json::parse(read_text_file((std::filesystem::path(dir) / "sweep.json").string()));
  } catch (const std::exception&) {  // read_sweep_info has checked it; the page only shows names
  }
  return {{"kind", "dashboard"},   {"generator", version_text()}, {"dir", dir},
          {"spec", info.value("spec", std::string())}, {"sweep", info}, {"summary_csv", csv_text},
          {"figures", figures},    {"columns", columns},          {"rows", table}};
}
}  // namespace

namespace {
/// Groups with cells missing (no row yet) or failed (an error row).
void print_group_gaps(const std::string& dir, const std::vector<nlohmann::json>& rows) {
  const std::string info_path = (std::filesystem::path(dir) / kSweepInfoFile).string();
  nlohmann::json expected;
  if (std::filesystem::exists(info_path)) {
    const nlohmann::json info = nlohmann::json::parse(read_text_file(info_path), nullptr, false);
    if (info.is_object()) expected = info.value("groups", nlohmann::json());
  }
  for (const GroupGap& g : group_gaps(expected, rows)) {
    std::cout << "incomplete: " << g.group << ": ";
    if (g.expected > 0) std::cout << g.missing << " of " << g.expected << " cells missing, ";
    std::cout << g.failed << " failed";
    if (g.failed > 0) std::cout << " (error rows: their \"error\" and \"rerun\" fields)";
    std::cout << "\n";
  }
}
}  // namespace

void add_report_command(CLI::App& app, Action& chosen) {
  static std::string dir;
  static std::string figures;
  static bool no_figures = false;
  static std::string metrics;
  static bool html = false;
  auto* cmd = app.add_subcommand("report", "Aggregate a sweep folder: summary.csv and figures (PNG, gnuplot)");
  cmd->add_option("dir", dir, "sweep output folder (holds episodes.jsonl)")->required();
  cmd->add_option("--figures", figures, "figure folder (default: DIR/figures)")->check(non_empty_path());
  cmd->add_flag("--no-figures", no_figures, "write summary.csv only (no gnuplot needed)");
  cmd->add_option("--metrics", metrics,
                  "metrics for the printed table, comma-separated (docs/metrics.md; default: the paper's columns)")
      ->type_name("LIST");
  cmd->add_flag("--html", html,
                "also write DIR/report.html: the summary, the figures and a filterable episode table (docs/viewer.md)");
  cmd->callback([&chosen] {
    chosen = [] {
      namespace fs = std::filesystem;
      const std::vector<MetricId> chosen_metrics =
          metrics.empty() ? std::vector<MetricId>() : parse_metric_list(metrics, "--metrics");
      if (!no_figures) require_gnuplot();  // before writing anything
      const SweepInfo info = read_sweep_info(dir);
      const auto rows = read_rows_for_report(dir);
      // Row errors ("row 3 (key): ...") name the file they are in.
      const auto groups = [&] {
        try {
          return summarize_rows(rows, info);
        } catch (const Error& e) {
          throw Error((fs::path(dir) / kEpisodesFile).string() + ": " + e.what());
        }
      }();
      const std::string csv = (fs::path(dir) / "summary.csv").string();
      const std::string fig_dir = figures.empty() ? (fs::path(dir) / "figures").string() : figures;
      // Both outputs are checked before either is written.
      check_output_file("summary", csv);
      const std::string page = (fs::path(dir) / "report.html").string();
      if (html) check_output_file("--html", page);
      if (!no_figures) check_output_folder("--figures", fig_dir);
      // Figures first: when gnuplot fails, summary.csv is not written and
      // the folders this run created are removed.
      std::vector<std::string> pngs;
      if (!no_figures) {
        const bool existed = fs::exists(fig_dir);
        try {
          pngs = draw_figures(groups, info, fig_dir);
        } catch (...) {
          std::error_code ignored;
          if (!existed) fs::remove_all(fig_dir, ignored);
          throw;
        }
      }
      const std::string csv_text = summary_csv(groups, info);
      // The page is made (figures read, data encoded) before anything is renamed into place.
      const std::string page_text = html ? web::dashboard_html(dashboard_data(dir, rows, csv_text, pngs)) : "";
      write_file_atomically(csv, csv_text);
      if (html) write_file_atomically(page, page_text);
      if (chosen_metrics.empty()) print_table(groups, info);
      else print_metric_table(groups, info, chosen_metrics);
      print_metric_settings(rows);
      const auto failed =
          std::count_if(rows.begin(), rows.end(), [](const nlohmann::json& r) { return is_error_row(r); });
      std::cout << "\n" << rows.size() - static_cast<std::size_t>(failed) << " episodes in " << groups.size() << " groups -> " << csv << "\n";
      print_group_gaps(dir, rows);
      if (!no_figures) std::cout << pngs.size() << " figures -> " << fig_dir << "\n";
      if (html) std::cout << "dashboard -> " << page << " (" << page_text.size() << " bytes)\n";
      return 0;
    };
  });
}

}  // namespace vomcts::cli
