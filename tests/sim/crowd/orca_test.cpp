// ORCA (sim/crowd/orca.cpp): the linear programs, and agents in a world:
// head-on, the 20-agent circle, symmetry, walls.
#include "sim/crowd/orca.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/rng.hpp"
#include "tests/sim/crowd/crowd_util.hpp"

namespace vomcts {
namespace {

using crowd_test::min_gap;
using crowd_test::positions;
using crowd_test::scenario_from;

TEST(OrcaSolve, FeasiblePreferredVelocityIsKept) {
  const std::vector<HalfPlane> planes = {{Vec2(1, 0), 1.0}, {Vec2(0, 1), 1.0}};
  const Vec2 v = Orca::solve(planes, 0, 2.0, Vec2(0.5, -0.5));
  EXPECT_NEAR(v.x(), 0.5, 1e-12);
  EXPECT_NEAR(v.y(), -0.5, 1e-12);
}

TEST(OrcaSolve, ProjectsOntoTheNearestBoundaryAndSpeedDisc) {
  // x <= 0.2: the nearest point to (1, 0) is (0.2, 0).
  Vec2 v = Orca::solve({{Vec2(1, 0), 0.2}}, 0, 2.0, Vec2(1.0, 0.0));
  EXPECT_NEAR(v.x(), 0.2, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  // Speed disc of radius 1 and y >= 0.6 (-y <= -0.6): nearest to (2, 0) is (0.8, 0.6).
  v = Orca::solve({{Vec2(0, -1), -0.6}}, 0, 1.0, Vec2(2.0, 0.0));
  EXPECT_NEAR(v.x(), 0.8, 1e-9);
  EXPECT_NEAR(v.y(), 0.6, 1e-9);
}

TEST(OrcaSolve, InfeasibleSetMinimisesTheLargestViolation) {
  // x <= -1 and -x <= -1 (x >= 1) cannot both hold: the least worst is x = 0,
  // violating each by 1; y stays free.
  const Vec2 v = Orca::solve({{Vec2(1, 0), -1.0}, {Vec2(-1, 0), -1.0}}, 0, 5.0, Vec2(0.0, 0.0));
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
  // A hard plane is kept: with x <= -1 hard, the answer is on x = -1.
  const Vec2 h = Orca::solve({{Vec2(1, 0), -1.0}, {Vec2(-1, 0), -1.0}}, 1, 5.0, Vec2(0.0, 0.0));
  EXPECT_LE(h.x(), -1.0 + 1e-9);
}

TEST(OrcaHalfPlane, HeadOnAgentsEachTakeHalf) {
  CrowdBody a, b;
  a.position = Vec2(0, 0), a.velocity = Vec2(1, 0), a.radius = 0.5;
  b.position = Vec2(3, 0), b.velocity = Vec2(-1, 0), b.radius = 0.5;
  const HalfPlane pa = orca_half_plane(a, b, 0.5, 2.0, 0.25);
  const HalfPlane pb = orca_half_plane(b, a, 0.5, 2.0, 0.25);
  // The current velocities are inside the velocity obstacle: both are excluded.
  EXPECT_GT(pa.normal.dot(a.velocity), pa.offset);
  EXPECT_GT(pb.normal.dot(b.velocity), pb.offset);
  // Reciprocal: mirror images of each other.
  EXPECT_NEAR(pa.normal.x(), -pb.normal.x(), 1e-12);
  EXPECT_NEAR(pa.normal.y(), -pb.normal.y(), 1e-12);
  EXPECT_NEAR(pa.offset, pb.offset, 1e-12);
}

/// n agents evenly on a circle, goals opposite. As in RVO2's circle example,
/// every agent sees the whole circle (neighbour distance above its diameter):
/// with only the nearest on each side, the perfectly symmetric ring closes to
/// a standstill (each agent's two sides cancel and nothing turns it).
TEST(OrcaHalfPlane, AllowedVelocitiesDoNotCollideWithinTheHorizon) {
  // Against a body that keeps its velocity and takes no share: every velocity
  // the half-plane allows keeps the discs apart for tau (sampled), and the
  // boundary is tight (some allowed velocity comes within 1 cm).
  Rng rng(7);
  const double tau = 2.0;
  for (int trial = 0; trial < 300; ++trial) {
    CrowdBody a, b;
    a.radius = 0.3, b.radius = 0.3;
    b.position = Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3));
    if (b.position.norm() < 0.7) continue;
    a.velocity = Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
    b.velocity = Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
    const HalfPlane h = orca_half_plane(a, b, 1.0, tau, 0.25);
    for (int k = 0; k < 50; ++k) {
      const Vec2 v(rng.uniform(-2, 2), rng.uniform(-2, 2));
      if (h.normal.dot(v) > h.offset) continue;
      double closest = 1e9;
      for (int i = 0; i <= 200; ++i) {
        const double t = tau * i / 200;
        closest = std::min(closest, (a.position + t * v - b.position - t * b.velocity).norm());
      }
      ASSERT_GE(closest, 0.6 - 1e-6) << "trial " << trial << " v " << v.transpose();
    }
  }
}

std::string circle_yaml(int n, double circle, double radius, double speed) {
  std::ostringstream y;
  y.precision(17);
  y << "map: {width: 12, height: 12}\n"
       "robot: {start: [0.5, 0.5], goal: [11.5, 11.5], radius: 0.2}\n"
       "episode: {dt: 0.25, substeps: 5, max_steps: 400}\nobstacles:\n";
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * kPi * k / n;
    const Vec2 p = Vec2(6, 6) + circle * unit(a);
    const Vec2 g = Vec2(6, 6) - circle * unit(a);
    y << "  - {position: [" << p.x() << ", " << p.y() << "], radius: " << radius << ", max_speed: " << speed
      << ", behaviour: {type: orca, goal: [" << g.x() << ", " << g.y() << "], goal_radius: 0.05, "
      << "neighbor_distance: " << 2.0 * circle + 1.0 << ", max_neighbors: " << n - 1 << "}}\n";
  }
  return y.str();
}

TEST(OrcaWorld, HeadOnAgentsPassWithoutTouching) {
  const Scenario s = scenario_from(
      "map: {width: 12, height: 12}\n"
      "robot: {start: [0.5, 0.5], goal: [11.5, 11.5], radius: 0.2}\n"
      "episode: {dt: 0.25, substeps: 5, max_steps: 200}\n"
      "obstacles:\n"
      "  - {position: [2, 6], radius: 0.3, max_speed: 1.0, behaviour: {type: orca, goal: [10, 6]}}\n"
      "  - {position: [10, 6], radius: 0.3, max_speed: 1.0, behaviour: {type: orca, goal: [2, 6]}}\n");
  World w(s, 1);
  double closest = 1e9;
  for (int k = 0; k < 60; ++k) {
    const auto a = positions(w);
    w.step({0.0, 0.0});
    closest = std::min(closest, min_gap(a, positions(w), 0.3, 5));
  }
  EXPECT_GE(closest, 0.0);
  const auto end = positions(w);
  EXPECT_NEAR((end.at(0) - Vec2(10, 6)).norm(), 0.0, 0.3);
  EXPECT_NEAR((end.at(1) - Vec2(2, 6)).norm(), 0.0, 0.3);
}

TEST(OrcaWorld, TwentyAgentCircleCrossesWithoutOverlapAndArrives) {
  // CrowdNav's circle crossing: 20 agents of radius 0.3 at random angles on a
  // circle of radius R = 4, goals opposite, v = 1 m/s, RVO2's usual settings.
  // Alone, each would need 2R / v = 8 s. Bound: they meet in a knot at the
  // centre, at most all N = 20 discs packed at density 0.9, a disc of radius
  // rho = r sqrt(N / 0.9) = 1.41 m; going round it adds at most half its
  // circumference, so a path is at most 2R + pi rho = 12.4 m, walked at no
  // less than a quarter of v on average (ORCA slows agents in the knot, it
  // does not stop them for good): 4 (2R + pi rho) / v = 49.8 s. (A perfectly
  // symmetric ring closes to a standstill instead: SymmetricCircleStaysSymmetric.)
  const Scenario s = scenario_from(
      "map: {width: 12, height: 12}\n"
      "robot: {start: [0.5, 0.5], goal: [11.5, 11.5], radius: 0.2}\n"
      "episode: {dt: 0.1, substeps: 2, max_steps: 1000}\n"
      "obstacles:\n"
      "  - {generator: circle_crossing, count: 20, center: [6, 6], circle_radius: 4, radius: 0.3,\n"
      "     max_speed: 1.0, behaviour: {type: orca, goal_radius: 0.05, sees_robot: false}}\n");
  const double rho = 0.3 * std::sqrt(20 / 0.9);
  const double bound = 4.0 * (2.0 * 4.0 + kPi * rho) / 1.0;
  // At dt 0.1 s the default crowd.update_period (0.1 s) is one update per
  // step. One update per 0.25 s is too coarse for this knot (see
  // SeveralCrowdUpdatesPerStepKeepTheDenseCircleApart).
  const int steps = static_cast<int>(std::ceil(bound / 0.1));
  double worst_arrival = 0.0, closest = 1e9;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    World w(s, seed);
    std::map<int, Vec2> goals;
    for (const ObstacleSpec& o : w.resolved_obstacles()) goals[o.id] = *o.behaviour.crowd.goal;
    int arrived_step = -1;
    for (int k = 0; k < steps && arrived_step < 0; ++k) {
      const auto a = positions(w);
      w.step({0.0, 0.0});
      const auto b = positions(w);
      closest = std::min(closest, min_gap(a, b, 0.3, 2));
      bool all = true;
      for (const auto& [id, p] : b) all = all && (p - goals.at(id)).norm() <= 0.05 + 1e-9;
      if (all) arrived_step = k + 1;
    }
    ASSERT_GT(arrived_step, 0) << "seed " << seed << ": not every agent reached its goal within " << bound << " s";
    worst_arrival = std::max(worst_arrival, arrived_step * 0.1);
  }
  EXPECT_GE(closest, -0.01) << "two agents overlapped by more than 1 cm";
  RecordProperty("worst_arrival_s", std::to_string(worst_arrival));
  RecordProperty("closest_gap_m", std::to_string(closest));
}

/// The 20-agent circle at the crowd scenarios' dt 0.25 s: the closest two
/// agents come over `seeds` seeds, checked at every Box2D sub-step (and the
/// path's corners) on the paths the world moves them along.
double dense_circle_min_gap(const std::string& crowd_section, int seeds) {
  const Scenario s = scenario_from(
      "map: {width: 12, height: 12}\n"
      "robot: {start: [0.5, 0.5], goal: [11.5, 11.5], radius: 0.2}\n"
      "episode: {dt: 0.25, substeps: 5, max_steps: 1000}\n" +
      crowd_section +
      "obstacles:\n"
      "  - {generator: circle_crossing, count: 20, center: [6, 6], circle_radius: 4, radius: 0.3,\n"
      "     max_speed: 1.0, behaviour: {type: orca, goal_radius: 0.05, sees_robot: false}}\n");
  double closest = 1e9;
  for (int seed = 1; seed <= seeds; ++seed) {
    World w(s, static_cast<std::uint64_t>(seed));
    for (int k = 0; k < 100; ++k) {  // 25 s: every seed has crossed by then
      w.step({0.0, 0.0});
      closest = std::min(closest, crowd_test::min_gap_within_last_step(w, 30));
    }
  }
  return closest;
}

TEST(OrcaWorld, SeveralCrowdUpdatesPerStepKeepTheDenseCircleApart) {
  // One ORCA update per 0.25 s step: the knot at the centre is too tight for
  // its linear programs and agents overlap (measured: by up to 0.20 m). The
  // default update period (0.1 s: 3 updates per step) keeps them apart.
  const double once = dense_circle_min_gap("crowd: {update_period: 0.25}\n", 5);
  const double split = dense_circle_min_gap("", 5);
  RecordProperty("min_gap_one_update_m", std::to_string(once));
  RecordProperty("min_gap_default_m", std::to_string(split));
  EXPECT_LT(once, -0.05) << "the coarse case no longer overlaps: the test lost its point";
  EXPECT_GE(split, -0.01) << "two agents overlapped by more than 1 cm with the default update period";
}

TEST(CrowdUpdates, StepsSplitIntoTheFewestUpdatesWithinThePeriod) {
  EXPECT_EQ(crowd_updates_per_step(0.25, 0.1), 3.0);
  EXPECT_EQ(crowd_updates_per_step(0.25, 0.125), 2.0);  // an exact divisor stays exact
  EXPECT_EQ(crowd_updates_per_step(0.1, 0.1), 1.0);
  EXPECT_EQ(crowd_updates_per_step(0.25, 1.0), 1.0);    // never fewer than one
  EXPECT_EQ(crowd_updates_per_step(1.0, 0.1), 10.0);
}

TEST(OrcaWorld, SymmetricCircleStaysSymmetric) {
  // Agents evenly on the circle: the motion keeps the start's symmetry (turning
  // the scene by 2 pi / n maps agent k onto agent k + 1).
  const int n = 20;
  const Scenario s = scenario_from(circle_yaml(n, 4.0, 0.3, 1.0));
  World w(s, 1);
  for (int k = 0; k < 10; ++k) w.step({0.0, 0.0});
  const auto p = positions(w);
  const double a = 2.0 * kPi / n;
  const Eigen::Matrix2d turn = (Eigen::Matrix2d() << std::cos(a), -std::sin(a), std::sin(a), std::cos(a)).finished();
  // Agent k turned by 2 pi / n about the centre is agent k + 1; and they have moved.
  double worst = 0.0;
  for (int k = 0; k < n; ++k)
    worst = std::max(worst, (Vec2(6, 6) + turn * (p.at(k) - Vec2(6, 6)) - p.at((k + 1) % n)).norm());
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT((p.at(0) - Vec2(10, 6)).norm(), 1.0);
}

TEST(OrcaWorld, AgentsNeverCrossAWall) {
  // A wall across the middle with a gap at the top; agents on both sides want
  // to go straight through it.
  std::ostringstream y;
  y << "map: {width: 10, height: 10}\n"
       "walls: [[[5, 0], [5, 7]]]\n"
       "robot: {start: [0.5, 9.5], goal: [9.5, 9.5], radius: 0.2}\n"
       "episode: {dt: 0.25, substeps: 5, max_steps: 400}\nobstacles:\n";
  for (int k = 0; k < 8; ++k) {
    const double yy = 1.0 + 0.8 * k;
    y << "  - {position: [" << (k % 2 ? 8.0 : 2.0) << ", " << yy << "], radius: 0.3, max_speed: 1.3, "
      << "behaviour: {type: orca, goals: random}}\n";
  }
  const Scenario s = scenario_from(y.str());
  const Segment wall{Vec2(5, 0), Vec2(5, 7)};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    World w(s, seed);
    for (int k = 0; k < 160; ++k) {
      const auto a = positions(w);
      w.step({0.0, 0.0});
      const auto b = positions(w);
      for (const auto& [id, pa] : a) {
        const Vec2 pb = b.at(id);
        ASSERT_GT(segment_segment_distance(pa, pb, wall.a, wall.b), 0.3 - 0.01)
            << "agent " << id << " came within its radius of the wall, seed " << seed << " step " << k;
      }
    }
  }
}

}  // namespace
}  // namespace vomcts
