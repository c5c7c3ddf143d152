// Velocity obstacles against a brute-force oracle, and hand-built cases.
#include "planners/vo/velocity_obstacles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/rng.hpp"

namespace vomcts {
namespace {

// ---------------------------------------------------------------------------
// The oracle: move the robot along one heading for one step and test each
// inflated disc and wall directly, with none of the arc formulas.

struct Config {
  VoWorld world;
  Vec2 position = Vec2::Zero();
  HeadingWindow window;
  double speed = 0.3;
  double dt = 1.0;
};

bool oracle_safe(const Config& c, double heading) {
  const double reach = std::abs(c.speed) * c.dt;
  const Vec2 u = unit(c.speed < 0.0 ? heading + kPi : heading);
  const Vec2& p = c.position;
  const Vec2 end = p + reach * u;
  for (std::size_t i = 0; i < c.world.x.size(); ++i) {
    const Vec2 centre(c.world.x[i], c.world.y[i]);
    const double r2 = c.world.radius[i];
    const double d = (centre - p).norm();
    const bool endpoint = c.world.geometry == VoGeometry::endpoint;
    if (d < r2 && (c.world.inside_stops || !endpoint)) return false;  // inside: nothing is safe
    if (endpoint) {
      if ((end - centre).norm() < r2) return false;
      // ... and the path must not touch the body disc (unless already in it).
      if (d >= c.world.body[i] && distance_to_segment({p, end}, centre) < c.world.body[i])
        return false;
    } else {
      // Cone: the disc is within reach and the ray along u passes through it.
      if ((centre - p).norm() >= reach + r2) continue;
      const double t = std::max(0.0, (centre - p).dot(u));
      if ((p + t * u - centre).norm() < r2) return false;
    }
  }
  for (const Segment& w : c.world.walls) {
    if (distance_to_segment(w, p) < c.world.wall_clearance) return false;
    if (segment_segment_distance(p, end, w.a, w.b) < c.world.wall_clearance) return false;
  }
  return true;
}

bool in_window(const HeadingWindow& w, double heading) {
  return w.full_circle() || std::abs(angle_diff(heading, w.center)) <= w.half_width;
}

/// Checks the structure of a safe set: sorted by lo, lo in [-pi, pi),
/// disjoint around the circle, inside the window. Returns "" when fine.
std::string structure_error(const std::vector<AngleInterval>& set, const HeadingWindow& w) {
  const double width = w.full_circle() ? kTwoPi : 2.0 * w.half_width;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const AngleInterval& i = set[k];
    if (!(i.lo >= -kPi && i.lo < kPi)) return "lo out of [-pi, pi)";
    if (!(i.hi >= i.lo)) return "hi < lo";
    if (i.length() > width + 1e-9) return "interval longer than the window";
    if (i.length() < std::min(kMinSafeWidth, width) - 1e-15) return "sliver kept";
    if (!w.full_circle() && (!in_window(w, i.lo + 1e-12 * (i.length() > 0)) ||
                             !in_window(w, i.hi - 1e-12 * (i.length() > 0))))
      return "interval outside the window";
    if (k + 1 < set.size() && !(set[k + 1].lo > i.lo)) return "not sorted by lo";
    if (k + 1 < set.size() && !(i.hi < set[k + 1].lo)) return "overlapping intervals";
  }
  if (set.size() >= 2 && !(set.back().hi - kTwoPi < set.front().lo))
    return "last interval wraps onto the first";
  return "";
}

Config random_config(Rng& rng, VoGeometry geometry) {
  Config c;
  c.world.geometry = geometry;
  c.world.inside_stops = rng.bernoulli(0.5);
  c.position = Vec2(rng.uniform(0.0, 10.0), rng.uniform(0.0, 10.0));
  const double kind = rng.uniform();
  c.window.center = rng.uniform(-kPi, kPi);
  c.window.half_width = kind < 0.6   ? 1.9
                        : kind < 0.8 ? rng.uniform(0.0, 4.0)  // includes full circles
                        : kind < 0.9 ? kPi
                                     : rng.uniform(0.0, 0.3);
  const double speed_kind = rng.uniform();
  c.speed = speed_kind < 0.4 ? 0.3 : speed_kind < 0.7 ? -0.1 : rng.uniform(-1.5, 1.5);
  c.world.wall_clearance = rng.uniform(0.05, 0.6);
  const int obstacles = static_cast<int>(rng.below(7));
  for (int i = 0; i < obstacles; ++i) {
    const double r2 = rng.uniform(0.1, 0.9);
    // Mostly within reach of the robot, sometimes with the robot inside.
    const double d = std::max(0.0, r2 + rng.uniform(-0.1, 1.5));
    const double a = rng.uniform(-kPi, kPi);
    c.world.add_obstacle(c.position + d * unit(a), r2, std::max(0.0, r2 - rng.uniform(0.0, 0.4)));
  }
  const int walls = static_cast<int>(rng.below(4));
  for (int i = 0; i < walls; ++i) {
    const Vec2 mid = c.position + rng.uniform(0.0, 2.0) * unit(rng.uniform(-kPi, kPi));
    const double length = rng.uniform() < 0.1 ? 0.0 : rng.uniform(0.0, 4.0);
    const Vec2 half = 0.5 * length * unit(rng.uniform(-kPi, kPi));
    c.world.walls.push_back({mid - half, mid + half});
  }
  if (rng.uniform() < 0.2) {  // the map border
    c.world.walls.push_back({{0, 0}, {10, 0}});
    c.world.walls.push_back({{10, 0}, {10, 10}});
    c.world.walls.push_back({{10, 10}, {0, 10}});
    c.world.walls.push_back({{0, 10}, {0, 0}});
  }
  return c;
}

void check_against_oracle(VoGeometry geometry, std::uint64_t seed) {
  Rng rng(derive_seed(seed, "vo_oracle"));
  SafeSetBuilder builder;
  std::vector<AngleInterval> safe;
#ifdef VOMCTS_SANITIZED
  // ASan + UBSan see the same code paths in a tenth of the configurations
  // (the full sweep took ~230 s there); the normal build runs all 10,000.
  const int configs = 1000;
#else
  const int configs = 10000;
#endif
  const int samples = 3600;
  const double flip_tolerance = 1e-7;  // rad: the oracle itself changes answer this close
  int constrained_count = 0, empty_count = 0, mismatches = 0;
  for (int n = 0; n < configs; ++n) {
    const Config c = random_config(rng, geometry);
    const bool constrained =
        safe_headings(c.world, c.position, c.window, c.speed, c.dt, builder, safe);
    const std::string err = structure_error(safe, c.window);
    ASSERT_EQ(err, "") << "config " << n;
    constrained_count += constrained;
    empty_count += safe.empty();
    bool oracle_saw_unsafe = false;
    for (int k = 0; k < samples; ++k) {
      const double h = -kPi + kTwoPi * (k + 0.5) / samples;
      const bool window = in_window(c.window, h);
      const bool expected = window && oracle_safe(c, h);
      oracle_saw_unsafe = oracle_saw_unsafe || (window && !expected);
      const bool got = set_contains(safe, h);
      if (got == expected) continue;
      // Allowed only where the answer flips within the tolerance: on a
      // forbidden boundary or a window edge.
      const bool boundary =
          oracle_safe(c, h - flip_tolerance) != oracle_safe(c, h + flip_tolerance) ||
          in_window(c.window, h - flip_tolerance) != in_window(c.window, h + flip_tolerance);
      if (!boundary) {
        ++mismatches;
        ADD_FAILURE() << "config " << n << " heading " << h << ": expected "
                      << (expected ? "safe" : "unsafe") << ", got " << (got ? "safe" : "unsafe")
                      << " (speed " << c.speed << ", window " << c.window.center << " +- "
                      << c.window.half_width << ")";
        if (mismatches > 5) return;
      }
    }
    if (oracle_saw_unsafe) {
      EXPECT_TRUE(constrained) << "config " << n;
    }
    if (!constrained) {
      ASSERT_EQ(safe.size(), 1u) << "config " << n;
      const double width = c.window.full_circle() ? kTwoPi : 2.0 * c.window.half_width;
      EXPECT_NEAR(safe.front().length(), width, 1e-12);
    }
  }
  // The random configurations must exercise both outcomes, not trivial ones.
  EXPECT_GT(constrained_count, configs / 2);
  EXPECT_GT(empty_count, configs / 50);
  EXPECT_LT(empty_count, configs / 2);
}

TEST(VoOracle, EndpointGeometryMatchesBruteForce) { check_against_oracle(VoGeometry::endpoint, 1); }
TEST(VoOracle, ConeGeometryMatchesBruteForce) { check_against_oracle(VoGeometry::cone, 2); }

// ---------------------------------------------------------------------------
// Hand-built cases.

Config single_obstacle(const Vec2& robot, double heading, const Vec2& obstacle, double speed,
                       VoGeometry geometry) {
  Config c;
  c.world.geometry = geometry;
  c.position = robot;
  c.window = {heading, 1.9};
  c.speed = speed;
  c.world.add_obstacle(obstacle, 0.2 + 0.3 + 0.2, 0.5);  // r2 = r_i + r_R + v_max,i t_s = 0.7
  return c;
}

std::vector<AngleInterval> run(const Config& c, bool* constrained = nullptr) {
  SafeSetBuilder builder;
  std::vector<AngleInterval> out;
  const bool k = safe_headings(c.world, c.position, c.window, c.speed, c.dt, builder, out);
  if (constrained) *constrained = k;
  return out;
}

TEST(VoCases, ObstacleDeadAheadEndpoint) {
  // d = 0.8, L = 0.3, r2 = 0.7: cos(half) = (0.09 + 0.64 - 0.49) / 0.48 = 0.5.
  const auto safe = run(single_obstacle({5, 5}, 0.0, {5.8, 5}, 0.3, VoGeometry::endpoint));
  ASSERT_EQ(safe.size(), 2u);
  EXPECT_NEAR(safe[0].lo, -1.9, 1e-12);
  EXPECT_NEAR(safe[0].hi, -kPi / 3, 1e-12);
  EXPECT_NEAR(safe[1].lo, kPi / 3, 1e-12);
  EXPECT_NEAR(safe[1].hi, 1.9, 1e-12);
}

TEST(VoCases, ObstacleDeadAheadConeIsWider) {
  const double half = std::asin(0.7 / 0.8);
  const auto safe = run(single_obstacle({5, 5}, 0.0, {5.8, 5}, 0.3, VoGeometry::cone));
  ASSERT_EQ(safe.size(), 2u);
  EXPECT_NEAR(safe[0].hi, -half, 1e-12);
  EXPECT_NEAR(safe[1].lo, half, 1e-12);
  EXPECT_GT(half, kPi / 3);
}

TEST(VoCases, ObstacleDeadAheadLeavesBackwardFree) {
  bool constrained = true;
  const auto safe =
      run(single_obstacle({5, 5}, 0.0, {5.8, 5}, -0.1, VoGeometry::endpoint), &constrained);
  EXPECT_FALSE(constrained);
  ASSERT_EQ(safe.size(), 1u);
  EXPECT_NEAR(safe[0].lo, -1.9, 1e-12);
  EXPECT_NEAR(safe[0].hi, 1.9, 1e-12);
}

TEST(VoCases, ObstacleBehindConstrainsOnlyBackward) {
  // d = 0.75 behind: forward motion never gets near; backing up along
  // heading 0 (moving towards pi) would.
  bool forward_constrained = true, backward_constrained = false;
  const auto fwd =
      run(single_obstacle({5, 5}, 0.0, {4.25, 5}, 0.3, VoGeometry::endpoint), &forward_constrained);
  const auto bwd = run(single_obstacle({5, 5}, 0.0, {4.25, 5}, -0.1, VoGeometry::endpoint),
                       &backward_constrained);
  EXPECT_FALSE(forward_constrained);
  EXPECT_TRUE(backward_constrained);
  // cos(half) = (0.01 + 0.5625 - 0.49) / (2 * 0.1 * 0.75) = 0.55, centred on
  // action heading 0 (motion direction pi).
  const double half = std::acos(0.55);
  ASSERT_EQ(bwd.size(), 2u);
  EXPECT_NEAR(bwd[0].hi, -half, 1e-12);
  EXPECT_NEAR(bwd[1].lo, half, 1e-12);
  EXPECT_EQ(fwd.size(), 1u);
}

TEST(VoCases, EndpointGeometryStillForbidsCuttingThroughAStaticObstacle) {
  // A static obstacle (r2 = r_i + r_R = 0.5) beside the path: the end point
  // (5.3, 5) and the start are 0.5125 m from it, the midpoint only 0.49 m.
  Config c;
  c.position = {5, 5};
  c.window = {0.0, 1.9};
  c.world.add_obstacle({5.15, 5.49}, 0.5, 0.5);
  const auto safe = run(c);
  EXPECT_FALSE(set_contains(safe, 0.0));
  EXPECT_TRUE(set_contains(safe, -0.5));
}

TEST(VoCases, RobotInsideInflatedDiscHasNothingSafeUnderAlgorithm1) {
  for (const VoGeometry g : {VoGeometry::endpoint, VoGeometry::cone}) {
    // d = 0.6 < r2 = 0.7, though the physical discs (0.5) do not touch.
    Config ahead = single_obstacle({5, 5}, 0.0, {5.6, 5}, 0.3, g);
    ahead.world.inside_stops = true;  // implied for cone
    EXPECT_TRUE(run(ahead).empty());
    ahead.speed = -0.1;
    EXPECT_TRUE(run(ahead).empty());
    // Even with the obstacle behind.
    Config behind = single_obstacle({5, 5}, 0.0, {4.4, 5}, 0.3, g);
    behind.world.inside_stops = true;
    EXPECT_TRUE(run(behind).empty());
    if (g == VoGeometry::cone) {  // the cone is undefined inside: always nothing safe
      behind.world.inside_stops = false;
      EXPECT_TRUE(run(behind).empty());
    }
  }
}

TEST(VoCases, EndpointInsideInflatedDiscKeepsTheWayOut) {
  // The code's rule: d = 0.6 < r2 = 0.7, but end points 0.3 m away in
  // directions away from the obstacle leave the disc. cos(half) =
  // (0.09 + 0.36 - 0.49) / 0.36 = -1/9: a forbidden arc wider than a half circle.
  const double half = std::acos(-1.0 / 9.0);
  const auto ahead = run(single_obstacle({5, 5}, 0.0, {5.6, 5}, 0.3, VoGeometry::endpoint));
  ASSERT_EQ(ahead.size(), 2u);
  EXPECT_NEAR(ahead[0].hi, -half, 1e-12);
  EXPECT_NEAR(ahead[1].lo, half, 1e-12);
  const auto behind = run(single_obstacle({5, 5}, 0.0, {4.4, 5}, 0.3, VoGeometry::endpoint));
  ASSERT_EQ(behind.size(), 1u);
  EXPECT_NEAR(behind[0].lo, -(kPi - half), 1e-12);
  EXPECT_NEAR(behind[0].hi, kPi - half, 1e-12);
  const auto deep = run(single_obstacle({5, 5}, 0.0, {5.35, 5}, 0.3, VoGeometry::endpoint));
  EXPECT_TRUE(deep.empty());  // d + L = 0.65 < r2: every end point is inside
}

TEST(VoCases, WallCornerForbidsBothFaces) {
  Config c;
  c.position = {0.5, 0.5};
  c.window = {-3 * kPi / 4, 1.9};  // facing the corner; the window crosses pi
  c.speed = 0.3;
  c.world.wall_clearance = 0.3;
  c.world.walls = {{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}, {{10, 10}, {0, 10}}, {{0, 10}, {0, 0}}};
  // Each face forbids motion whose x (or y) drop exceeds 0.2 m in 0.3 m:
  // half-width acos(2/3) around pi (left wall) and -pi/2 (bottom wall).
  const double half = std::acos(2.0 / 3.0);
  const auto safe = run(c);
  ASSERT_EQ(safe.size(), 2u);
  EXPECT_NEAR(safe[0].lo, -kPi / 2 + half, 1e-12);
  EXPECT_NEAR(safe[0].hi, -3 * kPi / 4 + 1.9, 1e-12);
  EXPECT_NEAR(safe[1].lo, -3 * kPi / 4 - 1.9 + kTwoPi, 1e-12);
  EXPECT_NEAR(safe[1].hi, kPi - half, 1e-12);
}

TEST(VoCases, WallEndIsRoundNotAHalfPlane) {
  // A short wall ending 0.5 m ahead-left: the reference's half-plane would
  // forbid every heading towards its line; the segment forbids only the
  // headings whose path passes within the clearance of the end.
  Config c;
  c.position = {5, 5};
  c.window = {0.0, 1.9};
  c.speed = 0.3;
  c.world.wall_clearance = 0.3;
  c.world.walls = {{{5.5, 5.0}, {5.5, 8.0}}};  // starts level with the robot, 0.5 m ahead
  const auto safe = run(c);
  // Heading straight at the wall's end: 0.3 m leaves the robot 0.2 m from it.
  EXPECT_FALSE(set_contains(safe, 0.0));
  // Heading down-right misses the wall (it starts at y = 5).
  EXPECT_TRUE(set_contains(safe, -1.0));
  // Heading up: parallel to the wall, 0.5 m from it.
  EXPECT_TRUE(set_contains(safe, 1.57));
}

TEST(VoCases, WindowCrossingPi) {
  // Heading pi - 0.2: the window [pi - 2.1, pi + 1.7] crosses pi. An obstacle
  // at direction -pi + 0.1 (just across pi) 0.8 m away.
  const double dir = -kPi + 0.1;
  const Config c = single_obstacle({5, 5}, kPi - 0.2, Vec2(5, 5) + 0.8 * unit(dir), 0.3,
                                   VoGeometry::endpoint);
  const auto safe = run(c);
  ASSERT_EQ(safe.size(), 2u);
  EXPECT_EQ(structure_error(safe, c.window), "");
  EXPECT_FALSE(set_contains(safe, dir));
  EXPECT_FALSE(set_contains(safe, kPi));
  EXPECT_FALSE(set_contains(safe, dir + kPi / 3 - 1e-9));
  EXPECT_TRUE(set_contains(safe, dir + kPi / 3 + 1e-9));
  EXPECT_TRUE(set_contains(safe, dir - kPi / 3 - 1e-9));
  EXPECT_NEAR(set_length(safe), 3.8 - 2 * kPi / 3, 1e-12);
}

TEST(VoCases, FullCircleWindowWrapsTheSafeArc) {
  Config c = single_obstacle({5, 5}, 0.0, {5.8, 5}, 0.3, VoGeometry::endpoint);
  c.window.half_width = 4.0;  // more than pi: the whole circle
  const auto safe = run(c);
  ASSERT_EQ(safe.size(), 1u);
  EXPECT_NEAR(safe[0].lo, kPi / 3, 1e-12);
  EXPECT_NEAR(safe[0].length(), kTwoPi - 2 * kPi / 3, 1e-12);
  EXPECT_TRUE(set_contains(safe, kPi));
  EXPECT_FALSE(set_contains(safe, 0.0));
}

TEST(VoCases, FullCircleWindowWithNothingForbidden) {
  Config c;
  c.position = {5, 5};
  c.window = {1.0, kPi};
  bool constrained = true;
  const auto safe = run(c, &constrained);
  EXPECT_FALSE(constrained);
  ASSERT_EQ(safe.size(), 1u);
  EXPECT_EQ(safe[0].lo, -kPi);
  EXPECT_EQ(safe[0].hi, kPi);
}

TEST(VoCases, ZeroWidthWindowKeepsItsHeadingWhenSafe) {
  Config c = single_obstacle({5, 5}, 0.0, {5.8, 5}, 0.3, VoGeometry::endpoint);
  c.window = {2.0, 0.0};
  auto safe = run(c);
  ASSERT_EQ(safe.size(), 1u);
  EXPECT_NEAR(safe[0].lo, 2.0, 1e-15);
  EXPECT_EQ(safe[0].length(), 0.0);
  c.window = {0.0, 0.0};  // straight at the obstacle
  EXPECT_TRUE(run(c).empty());
}

TEST(VoCases, TouchingForbiddenArcsLeaveNoSliver) {
  // Two obstacles whose forbidden arcs meet exactly at heading 0.
  Config c;
  c.position = {5, 5};
  c.window = {0.0, 1.9};
  const double half = std::acos((0.09 + 0.81 - 0.49) / (2 * 0.3 * 0.9));  // d 0.9, r2 0.7, L 0.3
  c.world.add_obstacle(Vec2(5, 5) + 0.9 * unit(half), 0.7, 0.5);
  c.world.add_obstacle(Vec2(5, 5) + 0.9 * unit(-half), 0.7, 0.5);
  const auto safe = run(c);
  ASSERT_EQ(safe.size(), 2u);
  EXPECT_NEAR(safe[0].hi, -2 * half, 1e-12);
  EXPECT_NEAR(safe[1].lo, 2 * half, 1e-12);
}

TEST(SafeSet, ForbidArcLargerThanCircleForbidsAll) {
  SafeSetBuilder b;
  b.reset({0.0, 1.0});
  b.forbid(3.0, kPi);
  std::vector<AngleInterval> out;
  b.finish(out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(b.constrained());
}

TEST(SafeSet, SpreadHeadingsIsProportionalAndInside) {
  const std::vector<AngleInterval> set = {{-1.0, -0.9}, {0.0, 0.9}, {3.0, 3.3}};  // 0.1, 0.9, 0.3
  std::vector<double> h;
  spread_headings(set, 11, h);
  ASSERT_EQ(h.size(), 11u);
  int counts[3] = {0, 0, 0};
  for (const double x : h)
    for (int k = 0; k < 3; ++k)
      if (interval_contains(set[k], x)) ++counts[k];
  EXPECT_EQ(counts[0] + counts[1] + counts[2], 11);
  // Exact shares 0.85, 7.6, 2.5; each count within one of its share.
  EXPECT_NEAR(counts[0], 0.85, 1.0);
  EXPECT_NEAR(counts[1], 7.6, 1.0);
  EXPECT_NEAR(counts[2], 2.5, 1.0);
  // The interval crossing pi yields headings wrapped into (-pi, pi].
  for (const double x : h) {
    EXPECT_GT(x, -kPi);
    EXPECT_LE(x, kPi);
  }
}

}  // namespace
}  // namespace vomcts
