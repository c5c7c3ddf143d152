#pragma once
// The per-episode metrics of social navigation, defined once: the table below
// names each one (docs/metrics.md gives its formula, units and source), and
// the record summary, sweep rows, summary.csv, the report's figures and
// `vomcts compare` all iterate it. Every metric is computed from what the
// record keeps: the executed trajectory (robot positions at step ends, so it
// holds for any robot model), the obstacles' true states at step ends, the
// planning times and the ending contact.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.hpp"

namespace vomcts {

enum class Outcome;
enum class BodyKind;
struct EpisodeRecord;
struct EpisodeSummary;
struct StepRecord;
struct WorldInfo;
struct RobotPose;

/// Every metric, in table order (the order of columns and of docs/metrics.md).
enum class MetricId : int {
  success,
  collision,
  collision_obstacle,
  collision_wall,
  collision_at_fault,
  timeout,
  out_of_bounds,
  invalid_action,
  time_to_goal,
  path_length,
  path_length_ratio,
  spl,
  acceleration_mean,
  acceleration_max,
  jerk_mean,
  jerk_max,
  path_irregularity,
  stalled_time,
  clearance_min,
  clearance_mean,
  near_misses,
  time_to_collision_min,
  intimate_space_fraction,
  personal_space_fraction,
  planning_time_median,
  planning_time_p95,
  planning_time_max,
  // The field's second common forms (docs/metrics.md), after the columns
  // earlier versions wrote: none changes another metric's value.
  speed_jerk_mean,
  speed_jerk_max,
  time_to_personal_space_min,
  spl_goal_distance,
};
inline constexpr std::size_t kMetricCount = static_cast<std::size_t>(MetricId::spl_goal_distance) + 1;

/// How a metric's values aggregate over episodes.
enum class MetricKind {
  binary,  ///< 0 or 1 per episode: a rate over episodes, Wilson 95% interval, McNemar in compare
  real,    ///< a real number per episode: mean with a Student-t 95% interval
};

struct MetricInfo {
  MetricId id;
  const char* name;     ///< column / CLI name, e.g. "spl"
  const char* unit;     ///< "1" for rates and ratios
  MetricKind kind;
  bool higher_is_better;
  const char* summary;  ///< one line: what it measures (the formula is in docs/metrics.md)
  bool wall_clock = false;  ///< measured on the wall clock: differs between identical runs
};

/// The table, indexed by MetricId.
const std::array<MetricInfo, kMetricCount>& metric_table();
const MetricInfo& metric_info(MetricId id);
/// The metric called `name`, if any.
std::optional<MetricId> metric_from_name(std::string_view name);
/// "a, b, c": every metric name, for error messages.
std::string metric_names();
/// "spl,jerk_mean" -> their ids; throws vomcts::Error naming `what` and an unknown or empty name.
std::vector<MetricId> parse_metric_list(std::string_view text, const std::string& what);

/// The thresholds metrics use, each default written once (here). Set from a
/// scenario's `metrics:` block and `vomcts run/replay --metric NAME=VALUE`;
/// the record keeps the values used. They change metric values only, never
/// the episode (its trajectory and hash).
struct MetricSettings {
  double near_miss = 0.2;        ///< m: a step end with obstacle clearance in [0, this) is a near miss
  double intimate_space = 0.45;  ///< m: clearance below this is within intimate space (Hall 1966)
  double personal_space = 1.2;   ///< m: clearance below this is within personal space (Hall 1966)
  double stall_speed = 0.01;     ///< m/s: slower than this (and not at the goal) is stalled

  bool operator==(const MetricSettings&) const = default;
};

/// One setting of MetricSettings, by name: the scenario block, the CLI and
/// the JSON all go through this table.
struct MetricSettingInfo {
  const char* name;   ///< "near_miss": key in `metrics:`, name in --metric
  const char* unit;   ///< "m", "m/s"
  double MetricSettings::*field;
  double min, max;    ///< accepted range, inclusive
  const char* summary;
};
const std::array<MetricSettingInfo, 4>& metric_setting_table();
/// The setting called `name`, or nullptr.
const MetricSettingInfo* metric_setting_from_name(std::string_view name);
/// "near_miss, intimate_space, ...": for error messages.
std::string metric_setting_names();
/// Empty when `s` is consistent, else what is wrong (intimate_space must not
/// exceed personal_space: intimate space lies within personal space).
std::string metric_settings_problem(const MetricSettings& s);
/// Applies "name=value" (the --metric option) to `s`; throws vomcts::Error
/// naming `what`, the setting, the value and the accepted range.
void apply_metric_assignment(MetricSettings& s, const std::string& assignment, const std::string& what);

/// One episode's metric values; a metric the record cannot support (an old
/// record without obstacle velocities, time to goal of a failed episode) is
/// absent, never guessed.
struct EpisodeMetrics {
  std::array<std::optional<double>, kMetricCount> values{};
  MetricSettings settings;

  const std::optional<double>& operator[](MetricId id) const { return values[static_cast<std::size_t>(id)]; }
  std::optional<double>& operator[](MetricId id) { return values[static_cast<std::size_t>(id)]; }
};

/// Folds an episode's steps, one at a time, into its metrics: the episode
/// loop feeds it as it runs (sweeps keep no steps), and metrics_of_record()
/// feeds it a saved record's steps, so both give the same numbers.
class MetricAccumulator {
 public:
  MetricAccumulator(const WorldInfo& world, const RobotPose& initial, MetricSettings settings = {});
  void add_step(const StepRecord& step);
  /// The metrics given the episode's summary (outcome, ending contact, path length).
  EpisodeMetrics finish(const EpisodeSummary& summary) const;

 private:
  double dt_;
  double robot_radius_;
  Vec2 goal_;
  double goal_tolerance_;
  Vec2 start_;
  MetricSettings settings_;

  Vec2 last_position_;
  double last_direction_;           // rad: heading of the last moving displacement (initially the robot's heading)
  std::optional<Vec2> velocity_;    // m/s over the last step
  std::optional<Vec2> acceleration_;
  std::optional<double> speed_change_rate_;  // m/s^2, (|v_k| - |v_(k-1)|) / dt over the last step
  int steps_ = 0;
  double path_length_ = 0.0;
  double turning_ = 0.0;            // rad, total |heading change|
  double accel_sum_ = 0.0, accel_max_ = 0.0;
  int accel_n_ = 0;
  double jerk_sum_ = 0.0, jerk_max_ = 0.0;
  int jerk_n_ = 0;
  double speed_jerk_sum_ = 0.0, speed_jerk_max_ = 0.0;  // m/s^3, |second difference of the speed| / dt^2
  int speed_jerk_n_ = 0;
  double stalled_ = 0.0;            // s
  double clearance_min_ = 0.0, clearance_sum_ = 0.0;
  int clearance_n_ = 0;
  int near_misses_ = 0, intimate_ = 0, personal_ = 0;
  std::optional<double> ttc_min_;
  std::optional<double> ttc_personal_min_;  // s, to the personal-space boundary
  /// False once an obstacle present at the previous step end has no velocity:
  /// a record written before velocities were kept (new records omit one only
  /// where the obstacle was absent at the step start, its first appearance).
  bool velocities_known_ = true;
  std::vector<int> present_before_;  // sorted ids of the obstacles at the previous step end (none before step 0)
  std::vector<int> present_now_;     // this step end's, swapped into present_before_ (no allocation per step)
  std::vector<double> planning_;    // s per step
};

/// The metrics of a record with its steps (old records included); a record
/// kept without its steps has only the outcome metrics and time to goal.
EpisodeMetrics metrics_of_record(const EpisodeRecord& record);
/// Same with other thresholds (`vomcts replay --metric`).
EpisodeMetrics metrics_of_record(const EpisodeRecord& record, const MetricSettings& settings);

/// Sets the outcome metrics (success ... out_of_bounds). The collision kinds
/// and fault need the ending body and fault; when a collision's are unknown
/// (nullopt, as in sweep rows written before the metric set) those stay absent.
void set_outcome_metrics(EpisodeMetrics& m, Outcome outcome, std::optional<BodyKind> ending_body,
                         std::optional<bool> robot_at_fault);
/// Sets the planning-time metrics from per-step times (s); none when empty.
void set_planning_metrics(EpisodeMetrics& m, std::vector<double> times);

/// The q-quantile (0 <= q <= 1) of a sorted, non-empty sample, linear between
/// order statistics (Hyndman & Fan type 7, numpy's and R's default).
double quantile_of_sorted(const std::vector<double>& sorted, double q);

/// Time until two discs at relative position `dp` (m) and relative velocity
/// `dv` (m/s) first touch, keeping their velocities, when their radii sum to
/// `contact_distance` (m): 0 when already touching, nullopt when they never do.
std::optional<double> time_to_contact(const Vec2& dp, const Vec2& dv, double contact_distance);

/// {"near_miss": 0.2, ...}: every setting.
nlohmann::json metric_settings_json(const MetricSettings& s);
/// Reads metric_settings_json() output; throws vomcts::Error on a missing or non-number setting.
MetricSettings metric_settings_from_json(const nlohmann::json& j);

/// {"name": value, ...} for the present values, and the settings used.
nlohmann::json metrics_json(const EpisodeMetrics& m);
/// Reads metrics_json() output; unknown names are ignored (a newer record), missing ones stay absent.
EpisodeMetrics metrics_from_json(const nlohmann::json& j);
/// Reads the "values" object alone into `m` (sweep rows carry only values).
void metric_values_from_json(const nlohmann::json& values, EpisodeMetrics& m);

}  // namespace vomcts
