#pragma once
// `vomcts report`: rows of episodes.jsonl aggregated per (scenario, planner,
// grid point) into summary.csv (docs/experiments.md defines every column).
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/metrics.hpp"
#include "sweep/spec.hpp"
#include "sweep/stats.hpp"

namespace vomcts {

/// What the report needs of the spec; stored as DIR/sweep.json by the sweep.
struct SweepInfo {
  std::string name;
  std::vector<std::string> scenarios;
  std::vector<PlannerLabel> planners;
  ReportSpec report;
};

/// Parses sweep.json text; throws vomcts::Error naming `name` and the field.
SweepInfo parse_sweep_info(const std::string& json_text, const std::string& name);
/// DIR/sweep.json, or (when absent) an info with no report settings.
SweepInfo read_sweep_info(const std::string& dir);

/// One metric over a group's episodes: a rate with its Wilson 95% interval
/// (binary metrics) or a mean with its Student-t 95% interval, over the `n`
/// episodes where it is defined.
struct MetricSummary {
  int n = 0;
  double mean = 0.0;     ///< NaN when n = 0
  double ci_low = 0.0;   ///< NaN when undefined (n = 0; n < 2 for a mean)
  double ci_high = 0.0;
};

/// Summarizes one metric's values over episodes, by its kind.
MetricSummary summarize_metric(MetricKind kind, const std::vector<double>& values);

/// One line of summary.csv.
struct GroupSummary {
  std::string scenario;
  std::string planner;       ///< label
  std::string planner_name;
  std::string params;        ///< the grid point, "k=v,k=v" ("" for none)
  std::optional<double> x;   ///< value of the report's x parameter, when numeric and in the grid
  int episodes = 0;
  int successes = 0;
  int collisions_moving = 0;  ///< ended colliding while the action's speed was not 0 (the paper's eta)
  int collisions_any = 0;     ///< ended colliding with an obstacle or interior wall, moving or not
  int out_of_bounds = 0;
  int timeouts = 0;
  std::pair<double, double> success_ci{0, 0};    ///< Wilson 95%
  std::pair<double, double> collision_ci{0, 0};  ///< Wilson 95%, moving collisions
  MeanSummary discounted_return;
  long planning_steps = 0;     ///< steps with a planning time
  double plan_time_median = 0;  ///< s per step, over every step of every episode
  double plan_time_mean = 0;    ///< s per step
  double plan_time_std = 0;     ///< s, over steps
  double steps_to_goal_mean = 0;    ///< successful episodes only (NaN when none)
  double steps_to_goal_median = 0;
  int contacts = 0;
  int contacts_missed_by_step_end = 0;  ///< contacts a step-end centre-distance check would not see
  int warnings = 0;
  std::array<MetricSummary, kMetricCount> metrics{};  ///< by MetricId (docs/metrics.md)

  const MetricSummary& metric(MetricId id) const { return metrics[static_cast<std::size_t>(id)]; }
  double rate(int k) const { return episodes > 0 ? static_cast<double>(k) / episodes : 0.0; }
};

/// Groups rows by (scenario, planner label, grid point), ordered as the spec
/// lists scenarios and planners, grid points by x (else by text). Rows of
/// scenarios or planners the info does not list come last, alphabetically.
std::vector<GroupSummary> summarize_rows(const std::vector<nlohmann::json>& rows,
                                         const SweepInfo& info);

/// summary.csv's column names, each once (docs/experiments.md): the x column
/// (index kSummaryXColumn) is the report's x parameter, "x" when none.
std::vector<std::string> summary_csv_columns(const SweepInfo& info);
inline constexpr std::size_t kSummaryXColumn = 4;

/// The CSV text: a header line, then one line per group. Numbers use %.6g;
/// undefined values (a std of one episode) are empty fields.
std::string summary_csv(const std::vector<GroupSummary>& groups, const SweepInfo& info);

/// RFC 4180: a field holding ',', '"' or a newline is quoted, quotes doubled.
std::string csv_field(const std::string& text);
/// %.6g, or "" for a value that is not finite (undefined).
std::string csv_number(double v);

/// Reads DIR/episodes.jsonl for a report (a torn last line is left out with
/// a note on stderr) and returns its rows.
std::vector<nlohmann::json> read_rows_for_report(const std::string& dir);

}  // namespace vomcts
