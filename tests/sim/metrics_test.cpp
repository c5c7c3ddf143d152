// The metric set (sim/metrics.hpp, docs/metrics.md) on hand-built
// trajectories whose values are known in closed form, on episodes the loop
// runs, and on records written before the metrics existed.
#include "sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "planners/registry.hpp"
#include "sim/episode.hpp"
#include "core/error.hpp"
#include "sim/record.hpp"
#include "sim/scenario.hpp"

namespace vomcts {
namespace {

constexpr double kPi = std::numbers::pi;

/// A record of a robot at `positions` (step ends) from `start`, dt 1 s,
/// radius 0.3 m, goal tolerance 0.3 m; no obstacles unless added.
EpisodeRecord trajectory(const Vec2& start, double heading, const std::vector<Vec2>& positions,
                         const Vec2& goal, Outcome outcome) {
  EpisodeRecord r;
  r.world.dt = 1.0;
  r.world.robot_radius = 0.3;
  r.world.goal = goal;
  r.world.goal_tolerance = 0.3;
  r.initial_robot = {start, heading, 0.0};
  for (std::size_t k = 0; k < positions.size(); ++k) {
    StepRecord s;
    s.step = static_cast<int>(k);
    s.time = static_cast<double>(k);
    s.robot.position = positions[k];
    s.planning_time = 0.001 * static_cast<double>(k + 1);
    r.steps.push_back(s);
  }
  r.summary.outcome = outcome;
  r.summary.steps = static_cast<int>(positions.size());
  return r;
}

double value(const EpisodeMetrics& m, MetricId id) {
  EXPECT_TRUE(m[id].has_value()) << metric_info(id).name;
  return m[id].value_or(std::nan(""));
}

TEST(MetricTable, NamesAreUniqueAndFindable) {
  for (const MetricInfo& m : metric_table()) {
    ASSERT_EQ(metric_from_name(m.name), m.id);
    EXPECT_STRNE(m.unit, "");
  }
  EXPECT_FALSE(metric_from_name("speed_of_light"));
  EXPECT_NE(metric_names().find("spl"), std::string::npos);
}

TEST(MetricTable, DocsGiveEveryMetricAUnitAndASource) {
  // docs/metrics.md: one table row per metric (or per mean/max pair) whose
  // first cell names it, with its unit and a non-empty source column.
  std::ifstream in(std::string(VOMCTS_SOURCE_DIR) + "/docs/metrics.md");
  std::map<std::string, std::vector<std::string>> rows;  // metric name -> the row's cells
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|' && line[i - 1] != '\\') {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    for (std::size_t b = cells[0].find('`'); b != std::string::npos; b = cells[0].find('`', b + 1)) {
      const std::size_t e = cells[0].find('`', b + 1);
      if (e == std::string::npos) break;
      rows[cells[0].substr(b + 1, e - b - 1)] = cells;
      b = e;
    }
  }
  for (const MetricInfo& m : metric_table()) {
    SCOPED_TRACE(m.name);
    const auto it = rows.find(m.name);
    ASSERT_NE(it, rows.end()) << "no row in docs/metrics.md";
    ASSERT_EQ(it->second.size(), 5u);
    EXPECT_EQ(it->second[1], std::string(" ") + m.unit + " ");
    EXPECT_NE(it->second[3].find_first_not_of(' '), std::string::npos) << "no source";
  }
}

TEST(Metrics, StraightLineAtConstantSpeed) {
  // 0.3 m/s along x for 10 s, ending on the edge of the goal region: the
  // shortest successful path exactly.
  std::vector<Vec2> p;
  for (int k = 1; k <= 10; ++k) p.emplace_back(0.3 * k, 0.0);
  const EpisodeMetrics m = metrics_of_record(trajectory({0, 0}, 0.0, p, {3.3, 0.0}, Outcome::success));
  EXPECT_EQ(value(m, MetricId::success), 1.0);
  EXPECT_EQ(value(m, MetricId::collision), 0.0);
  EXPECT_EQ(value(m, MetricId::collision_at_fault), 0.0);
  EXPECT_EQ(value(m, MetricId::time_to_goal), 10.0);
  EXPECT_NEAR(value(m, MetricId::path_length), 3.0, 1e-12);
  EXPECT_NEAR(value(m, MetricId::path_length_ratio), 1.0, 1e-12);
  EXPECT_NEAR(value(m, MetricId::spl), 1.0, 1e-12);
  EXPECT_NEAR(value(m, MetricId::acceleration_max), 0.0, 1e-12);
  EXPECT_NEAR(value(m, MetricId::jerk_mean), 0.0, 1e-12);
  EXPECT_NEAR(value(m, MetricId::jerk_max), 0.0, 1e-12);
  EXPECT_NEAR(value(m, MetricId::path_irregularity), 0.0, 1e-12);
  EXPECT_EQ(value(m, MetricId::stalled_time), 0.0);
  // Planning times 1..10 ms: median 5.5, p95 at rank 8.55 of 0..9, max 10.
  EXPECT_NEAR(value(m, MetricId::planning_time_median), 0.0055, 1e-15);
  EXPECT_NEAR(value(m, MetricId::planning_time_p95), 0.00955, 1e-15);
  EXPECT_NEAR(value(m, MetricId::planning_time_max), 0.010, 1e-15);
  // No obstacles: nothing to measure clearance or time to collision against.
  EXPECT_FALSE(m[MetricId::clearance_min]);
  EXPECT_FALSE(m[MetricId::time_to_collision_min]);
  EXPECT_EQ(value(m, MetricId::near_misses), 0.0);
  EXPECT_EQ(value(m, MetricId::personal_space_fraction), 0.0);
}

TEST(Metrics, DetourLowersSplAndFailureZeroesIt) {
  // 3 m along y, then 3 m along x, one right angle: path 6 m.
  const std::vector<Vec2> p = {{0, 1.5}, {0, 3.0}, {1.5, 3.0}, {3.0, 3.0}};
  // goal (3, 3.3): shortest = |(3, 3.3)| - 0.3.
  const double shortest = std::hypot(3.0, 3.3) - 0.3;
  const EpisodeMetrics ok = metrics_of_record(trajectory({0, 0}, kPi / 2, p, {3.0, 3.3}, Outcome::success));
  EXPECT_NEAR(value(ok, MetricId::path_length_ratio), 6.0 / shortest, 1e-12);
  EXPECT_NEAR(value(ok, MetricId::spl), shortest / 6.0, 1e-12);
  EXPECT_NEAR(value(ok, MetricId::path_irregularity), (kPi / 2) / 6.0, 1e-12);
  // The turn: v goes from (0, 1.5) to (1.5, 0) in one step; a and jerk follow.
  EXPECT_NEAR(value(ok, MetricId::acceleration_max), 1.5 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(value(ok, MetricId::acceleration_mean), 1.5 * std::sqrt(2.0) / 3.0, 1e-12);
  EXPECT_NEAR(value(ok, MetricId::jerk_max), 1.5 * std::sqrt(2.0), 1e-12);
  const EpisodeMetrics failed = metrics_of_record(trajectory({0, 0}, kPi / 2, p, {3.0, 3.3}, Outcome::timeout));
  EXPECT_EQ(value(failed, MetricId::spl), 0.0);
  EXPECT_FALSE(failed[MetricId::time_to_goal]);
  EXPECT_EQ(value(failed, MetricId::timeout), 1.0);
}

TEST(Metrics, SquareTurnsTwoPiOverItsLength) {
  // A 1 m square, 0.25 m per step, starting while facing -y: the first side
  // turns pi/2, each of the three corners pi/2.
  std::vector<Vec2> p;
  const Vec2 dirs[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  Vec2 at(0, 0);
  for (const Vec2& d : dirs)
    for (int k = 0; k < 4; ++k) p.push_back(at += 0.25 * d);
  const EpisodeMetrics m = metrics_of_record(trajectory({0, 0}, -kPi / 2, p, {5, 5}, Outcome::timeout));
  EXPECT_NEAR(value(m, MetricId::path_length), 4.0, 1e-12);
  EXPECT_NEAR(value(m, MetricId::path_irregularity), 2.0 * kPi / 4.0, 1e-12);
}

/// The robot stays at the origin; one obstacle (r 0.2) comes closer each step:
/// surface gaps 2.0, 1.0, 0.3, 0.1 m.
EpisodeRecord approaching_obstacle() {
  EpisodeRecord r = trajectory({0, 0}, 0.0, {{0, 0}, {0, 0}, {0, 0}, {0, 0}}, {5, 5}, Outcome::timeout);
  const double gaps[] = {2.0, 1.0, 0.3, 0.1};
  for (int k = 0; k < 4; ++k) {
    ObstacleState o;
    o.id = 7;
    o.radius = 0.2;
    o.position = {0.5 + gaps[k], 0.0};
    r.steps[static_cast<std::size_t>(k)].obstacles.push_back(o);
  }
  return r;
}

TEST(Metrics, NearMissPersonalSpaceAndStalling) {
  const EpisodeRecord r = approaching_obstacle();
  const EpisodeMetrics m = metrics_of_record(r);
  EXPECT_NEAR(value(m, MetricId::clearance_min), 0.1, 1e-12);
  EXPECT_NEAR(value(m, MetricId::clearance_mean), (2.0 + 1.0 + 0.3 + 0.1) / 4, 1e-12);
  EXPECT_EQ(value(m, MetricId::near_misses), 1.0);
  EXPECT_EQ(value(m, MetricId::intimate_space_fraction), 0.5);
  EXPECT_EQ(value(m, MetricId::personal_space_fraction), 0.75);
  EXPECT_EQ(value(m, MetricId::stalled_time), 4.0);
  EXPECT_FALSE(m[MetricId::path_irregularity]);  // no distance travelled: undefined, not 0
  // Velocities missing (as in old records): no time to collision.
  EXPECT_FALSE(m[MetricId::time_to_collision_min]);
}

TEST(Metrics, ConstantVelocityApproach) {
  // Robot at 0.3 m/s along +x; obstacle (r 0.2) ahead at 0.2 m/s towards it.
  EpisodeRecord r = trajectory({0, 0}, 0.0, {{0.3, 0.0}, {0.6, 0.0}}, {9, 9}, Outcome::timeout);
  for (int k = 0; k < 2; ++k) {
    ObstacleState o;
    o.radius = 0.2;
    o.position = {5.3 - 0.2 * k, 0.0};
    o.velocity = Vec2(-0.2, 0.0);
    r.steps[static_cast<std::size_t>(k)].obstacles.push_back(o);
  }
  // Step 2 ends with a gap of 4.5 - 0.5 = 4.0 m closing at 0.5 m/s: 8 s.
  EXPECT_NEAR(value(metrics_of_record(r), MetricId::time_to_collision_min), 8.0, 1e-12);

  EXPECT_NEAR(*time_to_contact({5, 0}, {-1, 0}, 1.0), 4.0, 1e-12);
  EXPECT_EQ(*time_to_contact({0.5, 0}, {1, 0}, 1.0), 0.0);        // touching now
  EXPECT_FALSE(time_to_contact({5, 0}, {1, 0}, 1.0));             // moving apart
  EXPECT_FALSE(time_to_contact({5, 2}, {-1, 0}, 1.0));            // passes 2 m off, needs 1
  EXPECT_NEAR(*time_to_contact({5, 0.6}, {-1, 0}, 1.0), 5.0 - 0.8, 1e-12);  // grazes at x = 0.8
}

/// An obstacle (r 0.2) moving at -0.2 m/s along x towards a robot standing at
/// the origin, present at the step ends listed (absent at the others), with a
/// velocity where the world would record one; 5 step ends.
EpisodeRecord obstacle_present_at(const std::vector<int>& present_steps, bool with_velocities) {
  EpisodeRecord r = trajectory({0, 0}, 0.0, std::vector<Vec2>(5, Vec2(0, 0)), {9, 9}, Outcome::timeout);
  for (const int k : present_steps) {
    ObstacleState o;
    o.id = 3;
    o.radius = 0.2;
    o.position = {4.5 - 0.2 * k, 0.0};
    if (with_velocities) o.velocity = Vec2(-0.2, 0.0);
    r.steps[static_cast<std::size_t>(k)].obstacles.push_back(o);
  }
  return r;
}

TEST(Metrics, ObstacleAppearingWithoutVelocityIsLeftOutOfThatStepOnly) {
  // Appears at step end 1 (no velocity there: it was not present at the step
  // start, as a recorded pedestrian's first appearance), then moves with one.
  EpisodeRecord r = obstacle_present_at({1, 2, 3, 4}, true);
  r.steps[1].obstacles.front().velocity.reset();
  // Step end 4: gap 4.5 - 0.8 - 0.5 = 3.2 m closing at 0.2 m/s: 16 s.
  EXPECT_NEAR(value(metrics_of_record(r), MetricId::time_to_collision_min), 16.0, 1e-9);
  // A velocity at a step end where the obstacle was absent at the step start
  // (the world's stale one after a re-entry) is not that step's: left out.
  EpisodeRecord gap = obstacle_present_at({0, 2}, true);
  gap.steps[2].obstacles.front().velocity = Vec2(-10.0, 0.0);  // would give (4.1 - 0.5) / 10 s
  EXPECT_NEAR(value(metrics_of_record(gap), MetricId::time_to_collision_min), (4.5 - 0.5) / 0.2, 1e-9);
  // Present at consecutive step ends without velocities: a record written
  // before they were kept; the metric is left out, not guessed.
  EXPECT_FALSE(metrics_of_record(obstacle_present_at({1, 2, 3}, false))[MetricId::time_to_collision_min]);
  // Never present at two consecutive step ends and none recorded: nothing to say either way.
  EXPECT_FALSE(metrics_of_record(obstacle_present_at({0, 2, 4}, false))[MetricId::time_to_collision_min]);
}

/// ../shared/datasets beside the checkout, or "" (the caller skips).
std::string datasets_dir() {
  const std::filesystem::path p = std::filesystem::path(VOMCTS_SOURCE_DIR) / ".." / "shared" / "datasets";
  return std::filesystem::is_directory(p) ? p.string() : "";
}

TEST(Metrics, TimeToCollisionAmongRecordedPedestrians) {
  // Recorded people appear at step ends with no velocity; the metric used to
  // be dropped for the whole episode then (issue 31: dwa, eth, seed 1).
  if (datasets_dir().empty()) GTEST_SKIP() << VOMCTS_SOURCE_DIR << "/../shared/datasets is absent";
  const Scenario s = load_scenario(std::string(VOMCTS_SOURCE_DIR) + "/scenarios/eth.yaml");
  auto planner = make_planner("dwa", default_params("dwa"));
  RunOptions o;
  o.seed = 1;
  const EpisodeRecord rec = run_episode(s, *planner, o);
  bool appears_without_velocity = false;
  for (const StepRecord& st : rec.steps)
    for (const ObstacleState& ob : st.obstacles) appears_without_velocity |= !ob.velocity;
  EXPECT_TRUE(appears_without_velocity) << "the case this test is about";
  ASSERT_TRUE(rec.summary.metrics[MetricId::time_to_collision_min]);
  EXPECT_GE(*rec.summary.metrics[MetricId::time_to_collision_min], 0.0);
  // The saved record gives the same.
  EXPECT_EQ(metrics_of_record(record_from_json(to_json(rec)))[MetricId::time_to_collision_min],
            rec.summary.metrics[MetricId::time_to_collision_min]);
}

TEST(Metrics, CollisionKindsAndFault) {
  EpisodeRecord r = trajectory({0, 0}, 0.0, {{0.3, 0.0}}, {9, 9}, Outcome::collision);
  ContactEvent c;
  c.kind = BodyKind::obstacle;
  c.robot_share = 0.2;
  c.obstacle_share = 0.8;
  r.summary.collision = c;
  EpisodeMetrics m = metrics_of_record(r);
  EXPECT_EQ(value(m, MetricId::collision), 1.0);
  EXPECT_EQ(value(m, MetricId::collision_obstacle), 1.0);
  EXPECT_EQ(value(m, MetricId::collision_wall), 0.0);
  EXPECT_EQ(value(m, MetricId::collision_at_fault), 0.0);
  r.summary.collision->kind = BodyKind::wall;
  r.summary.collision->robot_share = 1.0;
  r.summary.collision->obstacle_share = 0.0;
  m = metrics_of_record(r);
  EXPECT_EQ(value(m, MetricId::collision_wall), 1.0);
  EXPECT_EQ(value(m, MetricId::collision_at_fault), 1.0);
}

const std::string kSource = VOMCTS_SOURCE_DIR;

TEST(MetricSettings, ThresholdsMoveTheCountsNotTheEpisode) {
  // The same trajectory with wider bands: gaps 2.0, 1.0, 0.3, 0.1 m.
  const EpisodeRecord r = approaching_obstacle();
  MetricSettings wide;
  apply_metric_assignment(wide, "near_miss=0.5", "--metric");
  apply_metric_assignment(wide, "personal_space=2.5", "--metric");
  apply_metric_assignment(wide, "intimate_space=1.5", "--metric");
  apply_metric_assignment(wide, "stall_speed=0", "--metric");
  const EpisodeMetrics m = metrics_of_record(r, wide);
  EXPECT_EQ(value(m, MetricId::near_misses), 2.0);
  EXPECT_EQ(value(m, MetricId::intimate_space_fraction), 0.75);
  EXPECT_EQ(value(m, MetricId::personal_space_fraction), 1.0);
  EXPECT_EQ(value(m, MetricId::stalled_time), 0.0);
  EXPECT_EQ(metric_settings_from_json(metrics_json(m).at("settings")), wide);

  auto error_of = [](const std::string& assignment) {
    MetricSettings s;
    try {
      apply_metric_assignment(s, assignment, "--metric");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("near_mis=0.3").find("unknown metric setting 'near_mis'"), std::string::npos);
  EXPECT_NE(error_of("near_miss=-1").find("expected a number in [0, 100] m"), std::string::npos);
  EXPECT_NE(error_of("near_miss=nan").find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("intimate_space=2").find("exceeds personal_space (1.2 m)"), std::string::npos)
      << error_of("intimate_space=2");
  EXPECT_NE(error_of("near_miss").find("expected NAME=VALUE"), std::string::npos);
}

TEST(MetricSettings, ScenarioBlockIsStrictAndKeepsTheHash) {
  const std::string base = "robot: {start: [1, 1], goal: [9, 9]}\n"
                           "obstacles: [{position: [5, 5.4], radius: 0.3, behaviour: static}]\n";
  const Scenario plain = parse_scenario(base, "plain.yaml");
  EXPECT_EQ(plain.metrics, MetricSettings{});
  const Scenario set = parse_scenario(base + "metrics: {near_miss: 2, personal_space: 3}\n", "set.yaml");
  EXPECT_EQ(set.metrics.near_miss, 2.0);
  EXPECT_EQ(set.metrics.personal_space, 3.0);
  EXPECT_EQ(set.metrics.intimate_space, MetricSettings{}.intimate_space);
  auto error_of = [&](const std::string& block) {
    try {
      parse_scenario(base + block, "bad.yaml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("metrics: {near_mis: 1}\n").find("bad.yaml:3:11: metrics.near_mis: unknown key"),
            std::string::npos) << error_of("metrics: {near_mis: 1}\n");
  EXPECT_NE(error_of("metrics: {stall_speed: -1}\n").find("bad.yaml:3:24: metrics.stall_speed"), std::string::npos)
      << error_of("metrics: {stall_speed: -1}\n");
  EXPECT_NE(error_of("metrics: {intimate_space: 2}\n").find("exceeds personal_space"), std::string::npos);
  EXPECT_NE(error_of("metrics: [1]\n").find("bad.yaml:3:10: metrics: expected a mapping"), std::string::npos)
      << error_of("metrics: [1]\n");

  // Thresholds change metric values only: same trajectory, same hash.
  auto planner = make_planner("straight", default_params("straight"));
  RunOptions o;
  o.seed = 1;
  const EpisodeRecord a = run_episode(plain, *planner, o);
  const EpisodeRecord b = run_episode(set, *planner, o);
  EXPECT_EQ(a.summary.hash, b.summary.hash);
  EXPECT_EQ(b.summary.metrics.settings, set.metrics);
  EXPECT_LT(value(a.summary.metrics, MetricId::near_misses), value(b.summary.metrics, MetricId::near_misses));
  EXPECT_FALSE(a.scenario.contains("metrics"));  // defaults: the record's scenario as before
  EXPECT_EQ(b.scenario.at("metrics").at("near_miss"), 2.0);
}

TEST(Metrics, EpisodeLoopAndRecordAgreeAndRoundTrip) {
  // The loop folds steps as it runs; a saved record's steps give the same numbers.
  const Scenario s = load_scenario(kSource + "/scenarios/paper.yaml");
  auto planner = make_planner("vo_planner", default_params("vo_planner"));
  RunOptions o;
  o.seed = 2;
  const EpisodeRecord rec = run_episode(s, *planner, o);
  const EpisodeMetrics again = metrics_of_record(rec);
  for (const MetricInfo& info : metric_table())
    EXPECT_EQ(rec.summary.metrics[info.id], again[info.id]) << info.name;
  // True velocities are recorded, so time to collision is known.
  ASSERT_FALSE(rec.steps.empty());
  EXPECT_TRUE(rec.steps.back().obstacles.front().velocity);
  EXPECT_FALSE(rec.initial_obstacles.front().velocity);
  EXPECT_TRUE(rec.summary.metrics[MetricId::time_to_collision_min]);
  const EpisodeRecord back = record_from_json(to_json(rec));
  for (const MetricInfo& info : metric_table())
    EXPECT_EQ(back.summary.metrics[info.id], rec.summary.metrics[info.id]) << info.name;
  EXPECT_EQ(back.steps.back().obstacles.front().velocity, rec.steps.back().obstacles.front().velocity);
  EXPECT_EQ(episode_hash(back), rec.summary.hash);
}

TEST(Metrics, OldRecordsStillReadWithMetricsFromTheirSteps) {
  int read = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSource + "/tests/data/v0/records")) {
    const EpisodeRecord r = read_record(e.path().string());
    const EpisodeMetrics& m = r.summary.metrics;
    SCOPED_TRACE(e.path().filename().string());
    EXPECT_EQ(episode_hash(r), r.summary.hash);
    EXPECT_NEAR(value(m, MetricId::path_length), r.summary.path_length, 1e-9);
    // Walls count in the old min_clearance, not in clearance_min: never smaller.
    EXPECT_GE(value(m, MetricId::clearance_min), r.summary.min_clearance - 1e-12);
    EXPECT_FALSE(m[MetricId::time_to_collision_min]);  // no velocities then: left out, not guessed
    EXPECT_EQ(value(m, MetricId::success), r.summary.outcome == Outcome::success ? 1.0 : 0.0);
    EXPECT_EQ(m[MetricId::time_to_goal].has_value(), r.summary.outcome == Outcome::success);
    ++read;
  }
  EXPECT_EQ(read, 3);
}

TEST(Metrics, SummaryOnlyRecordLeavesTrajectoryMetricsOut) {
  EpisodeRecord r = trajectory({0, 0}, 0.0, {{0.3, 0.0}, {0.6, 0.0}}, {0.9, 0.0}, Outcome::success);
  r.steps.clear();  // as a record kept without its steps
  const EpisodeMetrics m = metrics_of_record(r);
  EXPECT_EQ(value(m, MetricId::success), 1.0);
  EXPECT_EQ(value(m, MetricId::time_to_goal), 2.0);
  EXPECT_FALSE(m[MetricId::path_length]);
  EXPECT_FALSE(m[MetricId::spl]);
  EXPECT_FALSE(m[MetricId::planning_time_median]);
}

}  // namespace
}  // namespace vomcts
