// The VO parameters of the planners (issue 3): safety_margin, obstacle_range
// and vo_geometry, from a snapshot (VelocityObstacles::reset builds the VO
// world the way every planner does), in the MCTS model, and through the
// planner interface by name. Each test would fail with the parameter's term
// deleted; vo_test.cpp checks the arc formulas on VO worlds built by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "planners/mcts/model.hpp"
#include "planners/vo/velocity_obstacles.hpp"
#include "tests/planners/snapshot_util.hpp"

namespace vomcts {
namespace {

using test::add_obstacle;
using test::make;
using test::paper_problem;
using test::snapshot_at;

/// Headings across the inside of the robot's turning window (rad), 0.5 mrad apart.
std::vector<double> window_headings(const Snapshot& s) {
  std::vector<double> out;
  const int n = 7600;
  for (int k = 0; k < n; ++k)
    out.push_back(wrap_angle(s.robot.heading + s.max_turn() * (2.0 * (k + 0.5) / n - 1.0)));
  return out;
}

VoHeadings vo_of(const Snapshot& s, const VoSettings& settings) {
  VelocityObstacles vo;
  vo.reset(s, settings);
  VoHeadings h;
  vo.compute(s.robot.position, s.robot.heading, h);
  return h;
}

VoSettings with_margin(double margin) {
  VoSettings v;
  v.safety_margin = margin;
  return v;
}

VoSettings with_range(double range) {
  VoSettings v;
  v.obstacle_range = range;
  return v;
}

VoSettings with_geometry(VoGeometry g) {
  VoSettings v;
  v.geometry = g;
  return v;
}

/// Sampled headings where `set` disagrees with the geometry: `clearance(h)`
/// (m) is how far the step along h stays beyond what it must keep, safe when
/// positive. Headings within 1e-4 m of the boundary (kVoSlack) are left out.
template <typename Clearance>
int disagreements(const Snapshot& s, const std::vector<AngleInterval>& set,
                  const Clearance& clearance) {
  int n = 0;
  for (const double h : window_headings(s)) {
    const double c = clearance(h);
    n += std::abs(c) > 1e-4 && set_contains(set, h) != (c > 0.0);
  }
  return n;
}

/// The robot at (5, 5) facing 0, an obstacle (r 0.2 m, up to 0.2 m/s) 0.8 m
/// dead ahead: inflated radius r2 = 0.7, one step's reach 0.3.
Snapshot dead_ahead(const ProblemSpec& problem) {
  Snapshot s = snapshot_at(problem, {5, 5}, 0.0);
  add_obstacle(s, {5.8, 5});
  return s;
}

/// The root actions of planner `name` (defaults plus `sets`) on `s`.
std::vector<RootActionStat> root_actions(const std::string& name, const Snapshot& s,
                                         const std::vector<std::string>& sets, std::uint64_t seed) {
  Rng rng(derive_seed(seed, "planner", 0));
  return make(name, sets)->plan(s, rng).stats.root_actions;
}

/// Every heading safe in `inner` is safe in `outer`, and some heading safe in
/// `outer` is not in `inner`; returns how many sampled headings only `outer` keeps.
int expect_strict_subset(const Snapshot& s, const std::vector<AngleInterval>& inner,
                         const std::vector<AngleInterval>& outer) {
  int only_outer = 0, only_inner = 0;
  for (const double h : window_headings(s)) {
    only_inner += set_contains(inner, h) && !set_contains(outer, h);
    only_outer += set_contains(outer, h) && !set_contains(inner, h);
  }
  EXPECT_EQ(only_inner, 0);
  EXPECT_GT(only_outer, 0);
  EXPECT_LT(set_length(inner), set_length(outer));
  return only_outer;
}

// ---------------------------------------------------------------------------
// safety_margin

TEST(VoSafetyMargin, ShrinksTheSafeSetAroundAMovingObstacle) {
  // Dead ahead at d = 0.8: without margin the one-step end points (reach
  // 0.3) clear the inflated disc r2 = 0.2 + 0.3 + 0.2 = 0.7 outside +-pi/3;
  // a 0.1 m margin (r2 = 0.8) forbids up to +-1.38 rad.
  const auto problem = paper_problem();
  const Snapshot s = dead_ahead(*problem);
  const double margin = 0.1;
  const VoHeadings bare = vo_of(s, with_margin(0.0));
  const VoHeadings kept = vo_of(s, with_margin(margin));
  expect_strict_subset(s, kept.forward, bare.forward);
  // Against the geometry: safe exactly when the end point is at least
  // r2 + margin from the centre (away from the boundary by more than the slack).
  const Vec2 c(5.8, 5);
  const double r2 = 0.7;
  const auto end = [&](double h) { return (s.robot.position + 0.3 * unit(h) - c).norm(); };
  EXPECT_EQ(disagreements(s, bare.forward, [&](double h) { return end(h) - r2; }), 0);
  EXPECT_EQ(disagreements(s, kept.forward, [&](double h) { return end(h) - r2 - margin; }), 0);
  EXPECT_TRUE(set_contains(bare.forward, 1.2));  // end 0.74 m from the centre
  EXPECT_FALSE(set_contains(kept.forward, 1.2));
}

TEST(VoSafetyMargin, WidensTheBodyAStaticObstacleMustNotCut) {
  // A static obstacle (r2 = r_i + r_R = 0.5) 0.59 m to the left of the
  // middle of the path along 0: the path clears it without margin; with
  // 0.1 m the path's middle comes too close, though its start and end
  // (0.609 m away) stay clear of 0.5 + 0.1.
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  const Vec2 c(5.15, 5.59);
  add_obstacle(s, c, 0.2, 0.0);
  const VoHeadings bare = vo_of(s, with_margin(0.0));
  const VoHeadings kept = vo_of(s, with_margin(0.1));
  EXPECT_TRUE(set_contains(bare.forward, 0.0));
  EXPECT_FALSE(set_contains(kept.forward, 0.0));
  EXPECT_GT((s.robot.position - c).norm(), 0.6);
  EXPECT_GT((s.robot.position + 0.3 * unit(0.0) - c).norm(), 0.6);
  expect_strict_subset(s, kept.forward, bare.forward);
}

TEST(VoSafetyMargin, AddsToTheWallClearance) {
  // 0.75 m above the bottom border, facing it: with clearance r_R = 0.3 no
  // step of 0.3 m gets near (nothing constrains); with a 0.2 m margin the
  // robot must keep 0.5 m, so the headings whose end point drops below
  // y = 0.5 (sin h < -5/6) are forbidden.
  const auto problem = paper_problem();
  const Snapshot s = snapshot_at(*problem, {5, 0.75}, -kPi / 2);
  const VoHeadings bare = vo_of(s, with_margin(0.0));
  const VoHeadings kept = vo_of(s, with_margin(0.2));
  EXPECT_FALSE(bare.constrained);
  EXPECT_TRUE(kept.constrained);
  expect_strict_subset(s, kept.forward, bare.forward);
  const Segment bottom{{0, 0}, {10, 0}};
  const Vec2 p = s.robot.position;
  EXPECT_EQ(disagreements(s, kept.forward, [&](double h) {
              return segment_segment_distance(p, p + 0.3 * unit(h), bottom.a, bottom.b) - 0.5;
            }),
            0);
  EXPECT_FALSE(set_contains(kept.forward, -kPi / 2));
  EXPECT_TRUE(set_contains(bare.forward, -kPi / 2));
}

TEST(VoSafetyMargin, ReachesThePlannersByName) {
  // mcts_vo_tree with the margin offers only headings safe with it.
  const auto problem = paper_problem();
  const Snapshot s = dead_ahead(*problem);
  const VoHeadings kept = vo_of(s, with_margin(0.1));
  const VoHeadings bare = vo_of(s, with_margin(0.0));
  for (const char* margin : {"0", "0.1"}) {
    const std::string set = std::string("safety_margin=") + margin;
    int outside_kept = 0;
    for (const RootActionStat& a : root_actions("mcts_vo_tree", s, {"simulations=60", set}, 1)) {
      if (a.action.speed != kept.forward_speed) continue;
      EXPECT_TRUE(set_contains(bare.forward, a.action.heading, 1e-12));
      outside_kept += !set_contains(kept.forward, a.action.heading, 1e-12);
    }
    if (std::string(margin) == "0") {
      EXPECT_GT(outside_kept, 0) << "the case must tell the margins apart";
    } else {
      EXPECT_EQ(outside_kept, 0);
    }
  }
}

// ---------------------------------------------------------------------------
// obstacle_range

TEST(VoObstacleRange, ObstaclesBeyondItDoNotConstrainTheVoSet) {
  // Dead ahead at 0.8 m (within one step's reach of its inflated disc):
  // left out by a 0.75 m range, counted by a 0.85 m one.
  const auto problem = paper_problem();
  Snapshot s = dead_ahead(*problem);
  const VoHeadings out = vo_of(s, with_range(0.75));
  const VoHeadings in = vo_of(s, with_range(0.85));
  EXPECT_FALSE(out.constrained);
  EXPECT_TRUE(set_contains(out.forward, 0.0));
  EXPECT_TRUE(in.constrained);
  EXPECT_FALSE(set_contains(in.forward, 0.0));
  // mcts_vo_tree by name: a full-speed root action towards the obstacle only
  // when the range leaves it out (then the ordinary set, with heading 0;
  // its top speed is linspace's v_max, which may differ from it in the last bit).
  for (const char* range : {"0.75", "0.85"}) {
    const std::string set = std::string("obstacle_range=") + range;
    int towards = 0;
    for (const RootActionStat& a : root_actions("mcts_vo_tree", s, {"simulations=30", set}, 4))
      towards += a.action.speed > 0.25 && std::abs(a.action.heading) < 1.0;  // full speed
    EXPECT_EQ(towards > 0, std::string(range) == "0.75") << range;
  }
  // The VO world holds only the obstacles in range, centre to centre.
  add_obstacle(s, {5, 9.5});  // 4.5 m
  add_obstacle(s, {0.5, 0.0});  // 6.7 m
  VelocityObstacles vo;
  vo.reset(s, with_range(5.0));
  EXPECT_EQ(vo.world().x.size(), 2u);
  vo.reset(s, with_range(7.0));
  EXPECT_EQ(vo.world().x.size(), 3u);
}

TEST(VoObstacleRange, ObstaclesBeyondItAreNotInTheMctsModel) {
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(s, {5.6, 5});     // 0.6 m
  add_obstacle(s, {5.0, 9.5});   // 4.5 m
  add_obstacle(s, {0.5, 0.0});   // 6.7 m
  PlanningModel model;
  model.build(s, 0.55);
  EXPECT_EQ(model.obstacle_count(), 0u);
  EXPECT_FALSE(model.collides({5.6, 5}));
  model.build(s, 5.0);
  EXPECT_EQ(model.obstacle_count(), 2u);
  EXPECT_TRUE(model.collides({5.6, 5}));
  EXPECT_TRUE(model.collides({5.0, 9.5}));
  EXPECT_FALSE(model.collides({0.5, 0.0}));
  model.build(s, 7.0);
  EXPECT_EQ(model.obstacle_count(), 3u);
  EXPECT_TRUE(model.collides({0.5, 0.0}));
}

TEST(VoObstacleRange, ReachesTheMctsSearchByName) {
  // The case of Mcts.CollidingActionsAreTerminalAtMinus100: root actions
  // ending within 0.5 m of the obstacle 0.6 m ahead are terminal at -100,
  // unless the range leaves the obstacle out of the model.
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(s, {5.6, 5});
  for (const char* range : {"0.55", "1"}) {
    const auto planner = make("mcts", {"simulations=2000", std::string("obstacle_range=") + range});
    Rng rng(3);
    const PlanResult r = planner->plan(s, rng);
    int hitting = 0, terminal = 0;
    for (const RootActionStat& a : r.stats.root_actions) {
      const Vec2 end = s.robot.position + a.action.speed * unit(a.action.heading);
      hitting += (end - Vec2(5.6, 5)).norm() <= 0.5;
      terminal += a.q == -100.0;
    }
    EXPECT_GT(hitting, 3) << range;
    EXPECT_EQ(terminal, std::string(range) == "1" ? hitting : 0) << range;
  }
}

// ---------------------------------------------------------------------------
// vo_geometry through the planners

/// An obstacle 0.95 m from the robot, 0.65 rad left of the goal direction:
/// the end-point VO forbids goal direction + [0.16, 1.14] rad, the cone
/// (half-width asin(0.7 / 0.95) = 0.83) goal direction + [-0.18, 1.48].
/// Headings within 0.1 rad of the goal direction are end-point safe and cone unsafe.
Snapshot cone_matters_snapshot(const ProblemSpec& problem) {
  const double to_goal = kPi / 4;  // from (5, 5) to (9, 9)
  Snapshot s = snapshot_at(problem, {5, 5}, to_goal);
  add_obstacle(s, s.robot.position + 0.95 * unit(to_goal + 0.65));
  return s;
}

TEST(VoGeometryParam, VoPlannerConeAvoidsWhatTheEndpointAllows) {
  const auto problem = paper_problem();
  const Snapshot s = cone_matters_snapshot(*problem);
  const VoHeadings endpoint = vo_of(s, with_geometry(VoGeometry::endpoint));
  const VoHeadings cone = vo_of(s, with_geometry(VoGeometry::cone));
  ASSERT_TRUE(set_contains(endpoint.forward, kPi / 4));
  ASSERT_FALSE(set_contains(cone.forward, kPi / 4));
  const auto by_endpoint = make("vo_planner", {"vo_geometry=endpoint", "half_width=0.1"});
  const auto by_cone = make("vo_planner", {"vo_geometry=cone", "half_width=0.1"});
  for (int n = 0; n < 20; ++n) {
    SCOPED_TRACE(n);
    Rng ra(derive_seed(5, "planner", n)), rb(derive_seed(5, "planner", n));
    const Action e = by_endpoint->plan(s, ra).action;
    const Action c = by_cone->plan(s, rb).action;
    test::expect_valid_action(s, e);
    test::expect_valid_action(s, c);
    // The end-point planner heads for the goal; that heading is inside the cone.
    EXPECT_LE(std::abs(angle_diff(e.heading, kPi / 4)), 0.1 + 1e-12);
    EXPECT_TRUE(set_contains(endpoint.forward, e.heading, 1e-12));
    EXPECT_FALSE(set_contains(cone.forward, e.heading));
    // The cone planner's action differs and is safe under both geometries.
    EXPECT_NE(c.heading, e.heading);
    EXPECT_EQ(c.speed, cone.forward_speed);
    EXPECT_TRUE(set_contains(cone.forward, c.heading, 1e-12)) << c.heading;
    EXPECT_TRUE(set_contains(endpoint.forward, c.heading, 1e-12)) << c.heading;
  }
}

/// Root actions of mcts_vo_tree outside the safe sets of `vo` (by their speed).
int root_actions_outside(const PlanResult& r, const VoHeadings& vo) {
  int outside = 0;
  for (const RootActionStat& a : r.stats.root_actions) {
    const Action& x = a.action;
    const bool safe = !vo.constrained                ? true
                      : x.speed == vo.forward_speed  ? set_contains(vo.forward, x.heading, 1e-12)
                      : x.speed == vo.backward_speed ? set_contains(vo.backward, x.heading, 1e-12)
                                                     : x.speed == 0.0 && !vo.any_safe();
    outside += !safe;
  }
  return outside;
}

TEST(VoGeometryParam, MctsVoTreeRootActionsAreConeSafe) {
  const auto problem = paper_problem();
  std::vector<Snapshot> cases = {cone_matters_snapshot(*problem)};
  Rng gen(derive_seed(11, "random_snapshots"));
  for (int n = 0; n < 30; ++n)
    cases.push_back(test::random_snapshot_with_close_obstacles(*problem, gen));
  const auto cone_tree = make("mcts_vo_tree", {"simulations=50", "vo_geometry=cone"});
  const auto endpoint_tree = make("mcts_vo_tree", {"simulations=50", "vo_geometry=endpoint"});
  int endpoint_outside_cone = 0;
  for (std::size_t n = 0; n < cases.size(); ++n) {
    SCOPED_TRACE(n);
    const Snapshot& s = cases[n];
    const VoHeadings cone = vo_of(s, with_geometry(VoGeometry::cone));
    Rng ra(derive_seed(2, "planner", n)), rb(derive_seed(2, "planner", n));
    const PlanResult by_cone = cone_tree->plan(s, ra);
    ASSERT_FALSE(by_cone.stats.root_actions.empty());
    EXPECT_EQ(root_actions_outside(by_cone, cone), 0);
    const int e = root_actions_outside(endpoint_tree->plan(s, rb), cone);
    if (n == 0) { EXPECT_GT(e, 0) << "the hand-built case must tell the geometries apart"; }
    endpoint_outside_cone += e;
  }
  EXPECT_GT(endpoint_outside_cone, 0);
}

}  // namespace
}  // namespace vomcts
