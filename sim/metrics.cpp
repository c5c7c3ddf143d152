#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/params.hpp"
#include "sim/record.hpp"

namespace vomcts {

namespace {

using K = MetricKind;
constexpr bool kHigher = true, kLower = false;

// The order must follow MetricId (checked once in metric_table()).
constexpr std::array<MetricInfo, kMetricCount> kTable = {{
    {MetricId::success, "success", "1", K::binary, kHigher, "reached the goal"},
    {MetricId::collision, "collision", "1", K::binary, kLower,
     "ended in a collision with an obstacle or an interior wall"},
    {MetricId::collision_obstacle, "collision_obstacle", "1", K::binary, kLower,
     "ended in a collision with an obstacle"},
    {MetricId::collision_wall, "collision_wall", "1", K::binary, kLower,
     "ended in a collision with an interior wall"},
    {MetricId::collision_at_fault, "collision_at_fault", "1", K::binary, kLower,
     "ended in a collision the robot was at fault for (its share of the closing speed >= the other's)"},
    {MetricId::timeout, "timeout", "1", K::binary, kLower, "ran out of steps"},
    {MetricId::out_of_bounds, "out_of_bounds", "1", K::binary, kLower, "touched or left the map border"},
    {MetricId::invalid_action, "invalid_action", "1", K::binary, kLower,
     "the world refused the planner's command (non-finite, another model's, or outside the limits under strict_limits)"},
    {MetricId::time_to_goal, "time_to_goal", "s", K::real, kLower, "time of arrival (successful episodes)"},
    {MetricId::path_length, "path_length", "m", K::real, kLower, "length of the executed trajectory"},
    {MetricId::path_length_ratio, "path_length_ratio", "1", K::real, kLower,
     "path length over the straight-line distance from the start to the goal region"},
    {MetricId::spl, "spl", "1", K::real, kHigher,
     "success weighted by (straight-line distance / max(path length, that distance))"},
    {MetricId::acceleration_mean, "acceleration_mean", "m/s^2", K::real, kLower,
     "mean |acceleration| (second differences of positions at step ends)"},
    {MetricId::acceleration_max, "acceleration_max", "m/s^2", K::real, kLower, "max |acceleration|"},
    {MetricId::jerk_mean, "jerk_mean", "m/s^3", K::real, kLower,
     "mean |jerk| (third differences of positions at step ends)"},
    {MetricId::jerk_max, "jerk_max", "m/s^3", K::real, kLower, "max |jerk|"},
    {MetricId::path_irregularity, "path_irregularity", "rad/m", K::real, kLower,
     "total heading change of the trajectory per metre travelled"},
    {MetricId::stalled_time, "stalled_time", "s", K::real, kLower,
     "time spent slower than the stall speed away from the goal"},
    {MetricId::clearance_min, "clearance_min", "m", K::real, kHigher,
     "minimum surface gap to an obstacle at step ends"},
    {MetricId::clearance_mean, "clearance_mean", "m", K::real, kHigher,
     "mean over step ends of the surface gap to the nearest obstacle"},
    {MetricId::near_misses, "near_misses", "steps", K::real, kLower,
     "step ends with obstacle clearance in [0, near_miss)"},
    {MetricId::time_to_collision_min, "time_to_collision_min", "s", K::real, kHigher,
     "minimum time to contact with an obstacle if everyone kept their true velocity"},
    {MetricId::intimate_space_fraction, "intimate_space_fraction", "1", K::real, kLower,
     "fraction of step ends with obstacle clearance below the intimate distance"},
    {MetricId::personal_space_fraction, "personal_space_fraction", "1", K::real, kLower,
     "fraction of step ends with obstacle clearance below the personal distance"},
    {MetricId::planning_time_median, "planning_time_median", "s", K::real, kLower,
     "median planning time per step", true},
    {MetricId::planning_time_p95, "planning_time_p95", "s", K::real, kLower,
     "95th percentile of the planning time per step", true},
    {MetricId::planning_time_max, "planning_time_max", "s", K::real, kLower, "max planning time per step", true},
    {MetricId::speed_jerk_mean, "speed_jerk_mean", "m/s^3", K::real, kLower,
     "mean |second difference of the scalar speed| / dt^2 (jerk along the path)"},
    {MetricId::speed_jerk_max, "speed_jerk_max", "m/s^3", K::real, kLower,
     "max |second difference of the scalar speed| / dt^2"},
    {MetricId::time_to_personal_space_min, "time_to_personal_space_min", "s", K::real, kHigher,
     "minimum time until the robot enters an obstacle's personal space if everyone kept their true velocity"},
    {MetricId::spl_goal_distance, "spl_goal_distance", "1", K::real, kHigher,
     "success weighted by (distance to the goal centre / max(path length, that distance))"},
}};

constexpr bool table_in_order() {
  for (std::size_t i = 0; i < kTable.size(); ++i)
    if (static_cast<std::size_t>(kTable[i].id) != i) return false;
  return true;
}
static_assert(table_in_order(), "kTable must list the metrics in MetricId order");

// The accepted ranges: a near-miss band and the spaces up to 100 m (beyond
// any map of interest), a stall speed up to 10 m/s; 0 switches a metric's
// threshold off (nothing is below 0).
constexpr std::array<MetricSettingInfo, 4> kSettings = {{
    {"near_miss", "m", &MetricSettings::near_miss, 0.0, 100.0,
     "a step end with obstacle clearance in [0, near_miss) counts as a near miss"},
    {"intimate_space", "m", &MetricSettings::intimate_space, 0.0, 100.0,
     "clearance below this is within the intimate space"},
    {"personal_space", "m", &MetricSettings::personal_space, 0.0, 100.0,
     "clearance below this is within the personal space"},
    {"stall_speed", "m/s", &MetricSettings::stall_speed, 0.0, 10.0,
     "slower than this, away from the goal, is stalled"},
}};

/// Below this a displacement has no direction (m).
constexpr double kStillDistance = 1e-9;

}  // namespace

const std::array<MetricInfo, kMetricCount>& metric_table() { return kTable; }

double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  VOMCTS_CHECK(!sorted.empty() && q >= 0.0 && q <= 1.0, "quantile_of_sorted: empty sample or q ", q,
               " outside [0, 1]");
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

const std::array<MetricSettingInfo, 4>& metric_setting_table() { return kSettings; }

const MetricSettingInfo* metric_setting_from_name(std::string_view name) {
  for (const MetricSettingInfo& s : kSettings)
    if (name == s.name) return &s;
  return nullptr;
}

std::string metric_setting_names() {
  std::string out;
  for (const MetricSettingInfo& s : kSettings) out += (out.empty() ? "" : ", ") + std::string(s.name);
  return out;
}

std::string metric_settings_problem(const MetricSettings& s) {
  if (s.intimate_space > s.personal_space)
    return detail::concat("intimate_space (", s.intimate_space, " m) exceeds personal_space (",
                          s.personal_space, " m): the intimate space lies within the personal space");
  return "";
}

void apply_metric_assignment(MetricSettings& s, const std::string& assignment, const std::string& what) {
  const std::size_t eq = assignment.find('=');
  VOMCTS_CHECK(eq != std::string::npos, what, ": expected NAME=VALUE, got '", assignment.substr(0, 64),
               "' (names: ", metric_setting_names(), ")");
  const std::string name = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const MetricSettingInfo* info = metric_setting_from_name(name);
  VOMCTS_CHECK(info, what, ": unknown metric setting '", name.substr(0, 64), "' (known: ",
               metric_setting_names(), ")");
  const std::optional<double> v = parse_real(text);
  VOMCTS_CHECK(v && *v >= info->min && *v <= info->max, what, ": ", name, "=", text.substr(0, 64),
               ": expected a number in [", info->min, ", ", info->max, "] ", info->unit);
  s.*(info->field) = *v;
  const std::string problem = metric_settings_problem(s);
  VOMCTS_CHECK(problem.empty(), what, ": ", problem);
}

const MetricInfo& metric_info(MetricId id) { return kTable[static_cast<std::size_t>(id)]; }

std::optional<MetricId> metric_from_name(std::string_view name) {
  for (const MetricInfo& m : kTable)
    if (name == m.name) return m.id;
  return std::nullopt;
}

std::string metric_names() {
  std::string out;
  for (const MetricInfo& m : kTable) out += (out.empty() ? "" : ", ") + std::string(m.name);
  return out;
}

std::vector<MetricId> parse_metric_list(std::string_view text, const std::string& what) {
  std::vector<MetricId> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string_view name = text.substr(begin, comma - begin);
    const auto id = metric_from_name(name);
    VOMCTS_CHECK(id, what, ": unknown metric '", std::string(name.substr(0, 64)), "' (known: ", metric_names(), ")");
    out.push_back(*id);
    begin = comma + 1;
  }
  return out;
}

std::optional<double> time_to_contact(const Vec2& dp, const Vec2& dv, double contact_distance) {
  // |dp + t dv| = R: a t^2 + 2 b t + c = 0 with a = |dv|^2, b = dp.dv, c = |dp|^2 - R^2.
  const double c = dp.squaredNorm() - contact_distance * contact_distance;
  if (c <= 0.0) return 0.0;
  const double a = dv.squaredNorm(), b = dp.dot(dv);
  if (a <= 0.0 || b >= 0.0) return std::nullopt;  // not closing
  const double disc = b * b - a * c;
  if (disc < 0.0) return std::nullopt;  // the closest approach stays apart
  // The smaller root, written to avoid cancellation: c / (-b + sqrt(disc)).
  return c / (-b + std::sqrt(disc));
}

MetricAccumulator::MetricAccumulator(const WorldInfo& world, const RobotPose& initial,
                                     MetricSettings settings)
    : dt_(world.dt),
      robot_radius_(world.robot_radius),
      goal_(world.goal),
      goal_tolerance_(world.goal_tolerance),
      start_(initial.position),
      settings_(settings),
      last_position_(initial.position),
      last_direction_(initial.heading),
      clearance_min_(std::numeric_limits<double>::infinity()) {}

void MetricAccumulator::add_step(const StepRecord& step) {
  const Vec2 p = step.robot.position;
  const Vec2 d = p - last_position_;
  const double length = d.norm();
  ++steps_;
  path_length_ += length;

  // Differences of the executed trajectory: v_k over step k, a_k = (v_k - v_{k-1}) / dt, ...
  const Vec2 v = d / dt_;
  if (velocity_) {
    const Vec2 a = (v - *velocity_) / dt_;
    accel_sum_ += a.norm();
    accel_max_ = std::max(accel_max_, a.norm());
    ++accel_n_;
    if (acceleration_) {
      const double j = ((a - *acceleration_) / dt_).norm();
      jerk_sum_ += j;
      jerk_max_ = std::max(jerk_max_, j);
      ++jerk_n_;
    }
    acceleration_ = a;
    // The same differences of the scalar speed |v_k|: the path's own (tangential) jerk.
    const double speed_rate = (v.norm() - velocity_->norm()) / dt_;
    if (speed_change_rate_) {
      const double j = std::abs(speed_rate - *speed_change_rate_) / dt_;
      speed_jerk_sum_ += j;
      speed_jerk_max_ = std::max(speed_jerk_max_, j);
      ++speed_jerk_n_;
    }
    speed_change_rate_ = speed_rate;
  }
  velocity_ = v;

  // Heading of the trajectory: the direction of each displacement; a step in
  // place keeps the last one (turning on the spot costs nothing here).
  if (length > kStillDistance) {
    const double direction = std::atan2(d.y(), d.x());
    turning_ += std::abs(angle_diff(direction, last_direction_));
    last_direction_ = direction;
  }
  if (v.norm() < settings_.stall_speed && (p - goal_).norm() > goal_tolerance_) stalled_ += dt_;

  // Obstacles at the step end: clearance (surface gap) and time to contact.
  // An obstacle's velocity is that over the step just ended, so it counts in
  // the time to contact only when the obstacle was there at the step start
  // (at step 0 every recorded velocity is such): one appearing at this step
  // end has none (or, re-entering, the world's stale one) and is left out of
  // this step's time to contact. One that was there and has no velocity
  // means an old record: velocities unknown for the whole episode.
  double nearest = std::numeric_limits<double>::infinity();
  present_now_.clear();
  for (const ObstacleState& o : step.obstacles) {
    const double gap = (o.position - p).norm() - robot_radius_ - o.radius;
    nearest = std::min(nearest, gap);
    present_now_.push_back(o.id);
    const bool was_present =
        steps_ == 1 || std::binary_search(present_before_.begin(), present_before_.end(), o.id);
    if (!o.velocity) {
      if (steps_ > 1 && was_present) velocities_known_ = false;
      continue;
    }
    if (!was_present) continue;
    const Vec2 dp = o.position - p, dv = *o.velocity - v;
    if (const auto t = time_to_contact(dp, dv, robot_radius_ + o.radius))
      ttc_min_ = std::min(ttc_min_.value_or(*t), *t);
    if (const auto t = time_to_contact(dp, dv, robot_radius_ + o.radius + settings_.personal_space))
      ttc_personal_min_ = std::min(ttc_personal_min_.value_or(*t), *t);
  }
  std::sort(present_now_.begin(), present_now_.end());
  present_before_.swap(present_now_);
  if (std::isfinite(nearest)) {
    clearance_min_ = std::min(clearance_min_, nearest);
    clearance_sum_ += nearest;
    ++clearance_n_;
    if (nearest >= 0.0 && nearest < settings_.near_miss) ++near_misses_;
  }
  // A step end with no obstacle present is outside everyone's space.
  if (nearest < settings_.intimate_space) ++intimate_;
  if (nearest < settings_.personal_space) ++personal_;
  planning_.push_back(step.planning_time);
  last_position_ = p;
}

EpisodeMetrics MetricAccumulator::finish(const EpisodeSummary& summary) const {
  EpisodeMetrics m;
  m.settings = settings_;
  auto set = [&m](MetricId id, double v) { m[id] = v; };

  const Outcome o = summary.outcome;
  const bool success = o == Outcome::success;
  const std::optional<ContactEvent>& c = summary.collision;
  set_outcome_metrics(m, o, c ? std::optional(c->kind) : std::nullopt,
                      c ? std::optional(robot_at_fault(*c)) : std::nullopt);
  if (success) set(MetricId::time_to_goal, summary.steps * dt_);

  set(MetricId::path_length, path_length_);
  // The shortest successful path is the straight line to the goal region's edge.
  const double shortest = std::max(0.0, (goal_ - start_).norm() - goal_tolerance_);
  if (shortest > 0.0) {
    set(MetricId::path_length_ratio, path_length_ / shortest);
    set(MetricId::spl, success ? shortest / std::max(path_length_, shortest) : 0.0);
  }
  // Anderson et al.'s and robot_sf's reference: the distance to the goal itself.
  if (const double to_goal = (goal_ - start_).norm(); to_goal > 0.0)
    set(MetricId::spl_goal_distance, success ? to_goal / std::max(path_length_, to_goal) : 0.0);
  if (accel_n_ > 0) {
    set(MetricId::acceleration_mean, accel_sum_ / accel_n_);
    set(MetricId::acceleration_max, accel_max_);
  }
  if (jerk_n_ > 0) {
    set(MetricId::jerk_mean, jerk_sum_ / jerk_n_);
    set(MetricId::jerk_max, jerk_max_);
  }
  if (speed_jerk_n_ > 0) {
    set(MetricId::speed_jerk_mean, speed_jerk_sum_ / speed_jerk_n_);
    set(MetricId::speed_jerk_max, speed_jerk_max_);
  }
  if (path_length_ > 0.0) set(MetricId::path_irregularity, turning_ / path_length_);
  if (steps_ > 0) set(MetricId::stalled_time, stalled_);

  if (clearance_n_ > 0) {
    set(MetricId::clearance_min, clearance_min_);
    set(MetricId::clearance_mean, clearance_sum_ / clearance_n_);
  }
  if (steps_ > 0) {
    set(MetricId::near_misses, near_misses_);
    set(MetricId::intimate_space_fraction, static_cast<double>(intimate_) / steps_);
    set(MetricId::personal_space_fraction, static_cast<double>(personal_) / steps_);
  }
  // Left out when velocities are missing (old records) or nobody present at a
  // step's start and end was ever on a collision course.
  if (velocities_known_ && ttc_min_) set(MetricId::time_to_collision_min, *ttc_min_);
  if (velocities_known_ && ttc_personal_min_) set(MetricId::time_to_personal_space_min, *ttc_personal_min_);

  set_planning_metrics(m, planning_);
  return m;
}

void set_outcome_metrics(EpisodeMetrics& m, Outcome outcome, std::optional<BodyKind> ending_body,
                         std::optional<bool> robot_at_fault) {
  auto flag = [&m](MetricId id, bool b) { m[id] = b ? 1.0 : 0.0; };
  const bool collided = outcome == Outcome::collision;
  flag(MetricId::success, outcome == Outcome::success);
  flag(MetricId::collision, collided);
  flag(MetricId::timeout, outcome == Outcome::timeout);
  flag(MetricId::out_of_bounds, outcome == Outcome::out_of_bounds);
  flag(MetricId::invalid_action, outcome == Outcome::invalid_action);
  if (!collided || ending_body) {
    flag(MetricId::collision_obstacle, collided && *ending_body == BodyKind::obstacle);
    flag(MetricId::collision_wall, collided && *ending_body == BodyKind::wall);
  }
  if (!collided || robot_at_fault) flag(MetricId::collision_at_fault, collided && *robot_at_fault);
}

void set_planning_metrics(EpisodeMetrics& m, std::vector<double> times) {
  if (times.empty()) return;
  std::sort(times.begin(), times.end());
  m[MetricId::planning_time_median] = quantile_of_sorted(times, 0.5);
  m[MetricId::planning_time_p95] = quantile_of_sorted(times, 0.95);
  m[MetricId::planning_time_max] = times.back();
}

EpisodeMetrics metrics_of_record(const EpisodeRecord& record) { return metrics_of_record(record, {}); }

EpisodeMetrics metrics_of_record(const EpisodeRecord& record, const MetricSettings& settings) {
  MetricAccumulator acc(record.world, record.initial_robot, settings);
  for (const StepRecord& s : record.steps) acc.add_step(s);
  EpisodeMetrics m = acc.finish(record.summary);
  if (static_cast<int>(record.steps.size()) != record.summary.steps) {
    // A summary-only record: what needs the trajectory is unknown, not zero.
    for (const MetricInfo& info : kTable)
      if (info.kind != MetricKind::binary && info.id != MetricId::time_to_goal) m[info.id].reset();
  }
  return m;
}

nlohmann::json metrics_json(const EpisodeMetrics& m) {
  nlohmann::json values = nlohmann::json::object();
  for (const MetricInfo& info : kTable)
    if (const auto& v = m[info.id]; v && std::isfinite(*v)) values[info.name] = *v;
  return {{"values", values}, {"settings", metric_settings_json(m.settings)}};
}

nlohmann::json metric_settings_json(const MetricSettings& s) {
  nlohmann::json out = nlohmann::json::object();
  for (const MetricSettingInfo& info : kSettings) out[info.name] = s.*(info.field);
  return out;
}

MetricSettings metric_settings_from_json(const nlohmann::json& j) {
  VOMCTS_CHECK(j.is_object(), "metrics.settings: expected an object, got ", j.dump().substr(0, 64));
  MetricSettings s;
  for (const MetricSettingInfo& info : kSettings) {
    VOMCTS_CHECK(j.contains(info.name) && j.at(info.name).is_number(), "metrics.settings.", info.name,
                 ": expected a number");
    s.*(info.field) = j.at(info.name).get<double>();
  }
  return s;
}

void metric_values_from_json(const nlohmann::json& values, EpisodeMetrics& m) {
  VOMCTS_CHECK(values.is_object(), "metrics: expected an object of name: value");
  for (const auto& [name, v] : values.items()) {
    const auto id = metric_from_name(name);
    if (!id) continue;  // a newer version's metric
    VOMCTS_CHECK(v.is_number(), "metrics.", name, ": expected a number, got ", v.dump());
    m[*id] = v.get<double>();
  }
}

EpisodeMetrics metrics_from_json(const nlohmann::json& j) {
  EpisodeMetrics m;
  metric_values_from_json(j.at("values"), m);
  m.settings = metric_settings_from_json(j.at("settings"));
  return m;
}

}  // namespace vomcts
