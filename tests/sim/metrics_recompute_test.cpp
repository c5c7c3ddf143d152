// Every metric recomputed from a record's trajectory by a second,
// straightforward implementation written here from docs/metrics.md (whole
// arrays, no streaming, the textbook quadratic root), on episodes of several
// scenes and planners and on records written before the metric set. It
// shares no code with sim/metrics.cpp, so a change to a definition there (or
// a metric added to the table without a definition here) fails this test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "planners/registry.hpp"
#include "sim/episode.hpp"
#include "sim/metrics.hpp"
#include "sim/record.hpp"
#include "sim/scenario.hpp"

namespace vomcts {
namespace {

using Values = std::map<std::string, double>;  // metric name -> value; absent when undefined

double norm(const Vec2& v) { return std::sqrt(v.x() * v.x() + v.y() * v.y()); }

/// Smallest t >= 0 with |dp + t dv| = R, 0 when already within R, none when never.
std::optional<double> first_touch(const Vec2& dp, const Vec2& dv, double R) {
  if (norm(dp) <= R) return 0.0;
  const double a = dv.dot(dv), b = 2.0 * dp.dot(dv), c = dp.dot(dp) - R * R;
  if (a == 0.0) return std::nullopt;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return std::nullopt;
  const double t = (-b - std::sqrt(disc)) / (2.0 * a);
  if (t < 0.0) return std::nullopt;  // both roots behind: moving apart
  return t;
}

/// Linear between order statistics (numpy's default).
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * q;
  const auto lo = static_cast<std::size_t>(h);
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

Values recompute(const EpisodeRecord& r) {
  const MetricSettings& th = r.summary.metrics.settings;
  const double dt = r.world.dt, radius = r.world.robot_radius, tol = r.world.goal_tolerance;
  const Vec2 goal = r.world.goal;
  const std::size_t N = r.steps.size();
  std::vector<Vec2> P{r.initial_robot.position};
  for (const StepRecord& s : r.steps) P.push_back(s.robot.position);

  Values out;
  const Outcome o = r.summary.outcome;
  const bool success = o == Outcome::success, collided = o == Outcome::collision;
  out["success"] = success;
  out["collision"] = collided;
  out["timeout"] = o == Outcome::timeout;
  out["out_of_bounds"] = o == Outcome::out_of_bounds;
  out["invalid_action"] = o == Outcome::invalid_action;
  const std::optional<ContactEvent>& c = r.summary.collision;
  if (!collided || c) {  // a collision whose contact the record lacks: kind and fault unknown
    out["collision_obstacle"] = collided && c->kind == BodyKind::obstacle;
    out["collision_wall"] = collided && c->kind == BodyKind::wall;
    out["collision_at_fault"] =
        collided && (c->kind == BodyKind::wall || (c->robot_share > 0.0 && c->robot_share >= c->obstacle_share));
  }
  if (success) out["time_to_goal"] = static_cast<double>(N) * dt;

  double L = 0.0;
  for (std::size_t k = 1; k <= N; ++k) L += norm(P[k] - P[k - 1]);
  out["path_length"] = L;
  const double to_goal = norm(goal - P[0]), l = std::max(0.0, to_goal - tol);
  if (l > 0.0) {
    out["path_length_ratio"] = L / l;
    out["spl"] = success ? l / std::max(L, l) : 0.0;
  }
  if (to_goal > 0.0) out["spl_goal_distance"] = success ? to_goal / std::max(L, to_goal) : 0.0;

  // V[k] over step k (k = 1..N), A[k] for k >= 2, J[k] for k >= 3; index 0 unused.
  std::vector<Vec2> V(N + 1, Vec2::Zero()), A(N + 1, Vec2::Zero());
  std::vector<double> acc, jerk, speed_jerk;
  for (std::size_t k = 1; k <= N; ++k) V[k] = (P[k] - P[k - 1]) / dt;
  for (std::size_t k = 2; k <= N; ++k) {
    A[k] = (V[k] - V[k - 1]) / dt;
    acc.push_back(norm(A[k]));
  }
  for (std::size_t k = 3; k <= N; ++k) {
    jerk.push_back(norm(A[k] - A[k - 1]) / dt);
    speed_jerk.push_back(std::abs(norm(V[k]) - 2.0 * norm(V[k - 1]) + norm(V[k - 2])) / (dt * dt));
  }
  if (!acc.empty()) out["acceleration_mean"] = mean_of(acc), out["acceleration_max"] = max_of(acc);
  if (!jerk.empty()) out["jerk_mean"] = mean_of(jerk), out["jerk_max"] = max_of(jerk);
  if (!speed_jerk.empty()) out["speed_jerk_mean"] = mean_of(speed_jerk), out["speed_jerk_max"] = max_of(speed_jerk);

  // Heading change per metre: directions of displacements, a still step keeps the last.
  double turning = 0.0, theta = r.initial_robot.heading, stalled = 0.0;
  for (std::size_t k = 1; k <= N; ++k) {
    const Vec2 d = P[k] - P[k - 1];
    if (norm(d) > 1e-9) {
      const double next = std::atan2(d.y(), d.x());
      turning += std::abs(std::atan2(std::sin(next - theta), std::cos(next - theta)));
      theta = next;
    }
    if (norm(V[k]) < th.stall_speed && norm(P[k] - goal) > tol) stalled += dt;
  }
  if (L > 0.0) out["path_irregularity"] = turning / L;

  // Obstacles at step ends.
  std::vector<double> gaps;  // per step end with an obstacle present
  int near = 0, intimate = 0, personal = 0;
  std::optional<double> ttc, ttc_personal;
  bool velocities_known = true;
  for (std::size_t k = 0; k < N; ++k) {
    const StepRecord& s = r.steps[k];
    std::set<int> before;
    if (k > 0)
      for (const ObstacleState& ob : r.steps[k - 1].obstacles) before.insert(ob.id);
    double d = std::numeric_limits<double>::infinity();
    for (const ObstacleState& ob : s.obstacles) {
      d = std::min(d, norm(ob.position - s.robot.position) - radius - ob.radius);
      // A velocity is over the step just ended: usable when the obstacle was
      // there at its start (always at step 0).
      const bool was_there = k == 0 || before.count(ob.id);
      if (!ob.velocity) {
        if (k > 0 && was_there) velocities_known = false;
        continue;
      }
      if (!was_there) continue;
      const Vec2 dp = ob.position - s.robot.position, dv = *ob.velocity - V[k + 1];
      if (const auto t = first_touch(dp, dv, radius + ob.radius)) ttc = std::min(ttc.value_or(*t), *t);
      if (const auto t = first_touch(dp, dv, radius + ob.radius + th.personal_space))
        ttc_personal = std::min(ttc_personal.value_or(*t), *t);
    }
    if (std::isfinite(d)) {
      gaps.push_back(d);
      if (d >= 0.0 && d < th.near_miss) ++near;
    }
    if (d < th.intimate_space) ++intimate;
    if (d < th.personal_space) ++personal;
  }
  if (N > 0) {
    out["stalled_time"] = stalled;
    out["near_misses"] = near;
    out["intimate_space_fraction"] = static_cast<double>(intimate) / static_cast<double>(N);
    out["personal_space_fraction"] = static_cast<double>(personal) / static_cast<double>(N);
  }
  if (!gaps.empty()) out["clearance_min"] = *std::min_element(gaps.begin(), gaps.end()), out["clearance_mean"] = mean_of(gaps);
  if (velocities_known && ttc) out["time_to_collision_min"] = *ttc;
  if (velocities_known && ttc_personal) out["time_to_personal_space_min"] = *ttc_personal;

  std::vector<double> plan;
  for (const StepRecord& s : r.steps) plan.push_back(s.planning_time);
  if (!plan.empty()) {
    out["planning_time_median"] = percentile(plan, 0.5);
    out["planning_time_p95"] = percentile(plan, 0.95);
    out["planning_time_max"] = max_of(plan);
  }
  return out;
}

/// Every metric of the table: present in both or in neither, and equal.
void expect_same(const EpisodeMetrics& m, const Values& expected, const std::string& what) {
  std::set<std::string> named;
  for (const MetricInfo& info : metric_table()) {
    named.insert(info.name);
    const auto it = expected.find(info.name);
    const std::optional<double>& got = m[info.id];
    ASSERT_EQ(got.has_value(), it != expected.end()) << what << ": " << info.name;
    if (!got) continue;
    EXPECT_NEAR(*got, it->second, 1e-9 * std::max(1.0, std::abs(it->second))) << what << ": " << info.name;
  }
  for (const auto& [name, v] : expected) EXPECT_TRUE(named.count(name)) << what << ": no metric " << name;
}

const std::string kSource = VOMCTS_SOURCE_DIR;

struct Case {
  const char* scenario;
  const char* planner;
  std::uint64_t seed;
  std::map<std::string, std::string> settings;
  bool needs_datasets = false;
};

TEST(MetricsRecomputed, EpisodesOfSeveralScenesAgreeWithASecondImplementation) {
  const Case cases[] = {
      {"paper.yaml", "vo_planner", 2, {}},
      {"paper.yaml", "mcts_vo_tree", 1, {{"simulations", "20"}}},
      {"paper_unicycle.yaml", "dwa", 3, {}},
      {"crowd_orca.yaml", "dwa", 1, {}},
      {"eth.yaml", "dwa", 1, {}, true},
  };
  const bool datasets = std::filesystem::is_directory(kSource + "/../shared/datasets");
  int checked = 0;
  std::set<std::string> defined;  // metrics some episode defines
  for (const Case& c : cases) {
    if (c.needs_datasets && !datasets) {
      std::cout << c.scenario << ": ../shared/datasets absent, skipped\n";
      continue;
    }
    const std::string what = std::string(c.scenario) + " " + c.planner + " seed " + std::to_string(c.seed);
    SCOPED_TRACE(what);
    const Scenario s = load_scenario(kSource + "/scenarios/" + c.scenario);
    Params params = default_params(c.planner);
    for (const auto& [k, v] : c.settings) params.set(k, v);
    auto planner = make_planner(c.planner, params);
    RunOptions o;
    o.seed = c.seed;
    const EpisodeRecord rec = run_episode(s, *planner, o);
    const Values expected = recompute(rec);
    expect_same(rec.summary.metrics, expected, what + " (episode loop)");
    expect_same(metrics_of_record(record_from_json(to_json(rec))), expected, what + " (saved record)");
    for (const auto& [name, v] : expected) defined.insert(name);
    ++checked;
  }
  EXPECT_GE(checked, 4);
  // The cases reach every metric but the rarer outcomes and the wall clock's.
  for (const char* name : {"time_to_collision_min", "time_to_personal_space_min", "time_to_goal", "spl",
                           "spl_goal_distance", "speed_jerk_mean", "jerk_mean", "clearance_min"})
    EXPECT_TRUE(defined.count(name)) << name << " is defined in none of the cases";
}

TEST(MetricsRecomputed, RecordsWrittenBeforeTheMetricSet) {
  int read = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/tests/data/v0/records")) {
    const EpisodeRecord r = read_record(e.path().string());
    expect_same(r.summary.metrics, recompute(r), e.path().filename().string());
    ++read;
  }
  EXPECT_EQ(read, 3);
}

}  // namespace
}  // namespace vomcts
