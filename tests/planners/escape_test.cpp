// The vo_fallback of the VO planners (planners/vo/escape.hpp) when nothing is
// VO-safe: `stop` stands still (Algorithm 1); `escape` takes the least-unsafe
// actions. Every expected choice is computed here independently of the
// library's closed forms: path clearances by ternary search along the step
// (the distance from a point moving on a line to a disc centre or to a
// segment is convex in time), end points directly from the snapshot.
#include "planners/vo/escape.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/error.hpp"
#include "planners/registry.hpp"
#include "tests/planners/oracle_util.hpp"
#include "tests/planners/snapshot_util.hpp"

namespace vomcts {
namespace {

using test::add_obstacle;
using test::brute_score;
using test::Score;
using test::paper_problem;
using test::snapshot_at;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The candidates escape chooses from: the ordinary action set's moving actions.
std::vector<Action> moving_candidates(const Snapshot& s) {
  std::vector<Action> all, out;
  build_action_set(s.spec().action_space, s.robot, s.spec().dt, all);
  for (const Action& a : all)
    if (a.speed != 0.0) out.push_back(a);
  return out;
}

struct Best {
  Action action;
  double margin = -kInf;
  double runner_up = -kInf;  ///< the next best margin among the other candidates
};

/// The largest margin among moving candidates (only those touching nothing
/// when `admissible_only`).
Best brute_best(const Snapshot& s, bool admissible_only) {
  Best b;
  for (const Action& a : moving_candidates(s)) {
    const Score sc = brute_score(s, a);
    if (admissible_only && !(sc.clearance > 0.0)) continue;
    if (sc.margin > b.margin) {
      b.runner_up = b.margin;
      b.margin = sc.margin;
      b.action = a;
    } else {
      b.runner_up = std::max(b.runner_up, sc.margin);
    }
  }
  return b;
}

VoSettings with(VoFallback f) {
  VoSettings s;
  s.fallback = f;
  return s;
}

VoHeadings vo_of(const Snapshot& s, VoFallback f) {
  VelocityObstacles vo;
  vo.reset(s, with(f));
  VoHeadings h;
  vo.compute(s.robot.position, s.robot.heading, h);
  return h;
}

bool same(const Action& a, const Action& b) {
  return a.speed == b.speed && std::abs(angle_diff(a.heading, b.heading)) < 1e-12;
}

/// Two moving obstacles ahead-left and ahead-right at 0.58 m: every end point
/// at v_max in the turning window and at the backward speed lies in an
/// inflated disc (0.7 m), so nothing is VO-safe.
Snapshot pincer(const ProblemSpec& problem) {
  Snapshot s = snapshot_at(problem, {5, 5}, 0.0);
  add_obstacle(s, Vec2(5, 5) + 0.58 * unit(0.6));
  add_obstacle(s, Vec2(5, 5) + 0.58 * unit(-0.6));
  return s;
}

TEST(Escape, NothingSafeEscapeTakesTheLargestWorstCaseClearance) {
  const auto problem = paper_problem();
  const Snapshot s = pincer(*problem);
  ASSERT_FALSE(vo_of(s, VoFallback::stop).any_safe());
  const Best best = brute_best(s, true);
  const double still = brute_score(s, {0.0, 0.0}).margin;
  ASSERT_GT(best.margin, still + 1e-3);             // escaping beats standing still
  ASSERT_GT(best.margin, best.runner_up + 1e-4);    // and one action is clearly best
  const VoHeadings h = vo_of(s, VoFallback::escape);
  ASSERT_EQ(h.escape.size(), 1u);
  EXPECT_TRUE(same(h.escape[0], best.action))
      << "(" << h.escape[0].speed << ", " << h.escape[0].heading << ")";
  EXPECT_NEAR(h.escape_margin, best.margin, 1e-9);
  EXPECT_TRUE(vo_of(s, VoFallback::stop).escape.empty());
}

TEST(Escape, NeverTradesAPossibleCollisionForACertainOne) {
  // The pincer with a wall 0.32 m behind the robot (paper.yaml seed 15 met
  // this against a border). The moves with a larger margin than standing
  // still all come within r_R of the wall: the largest-margin move would
  // back into it. Every move that touches nothing is worse than standing
  // still, so escape stands still.
  auto problem = paper_problem();
  problem->walls.push_back({{4.68, 3.0}, {4.68, 7.0}});
  const Snapshot s = pincer(*problem);
  ASSERT_FALSE(vo_of(s, VoFallback::stop).any_safe());
  const double still = brute_score(s, {0.0, 0.0}).margin;
  const Best unrestricted = brute_best(s, false);
  ASSERT_GT(unrestricted.margin, still + 1e-3);
  ASSERT_LE(brute_score(s, unrestricted.action).clearance, 0.0);
  ASSERT_LT(brute_best(s, true).margin, still - 1e-3);
  const VoHeadings h = vo_of(s, VoFallback::escape);
  EXPECT_TRUE(h.escape.empty());
  EXPECT_NEAR(h.escape_margin, still, 1e-9);
  // The wall 0.45 m behind: backing straight away touches nothing and is best.
  auto farther = paper_problem();
  farther->walls.push_back({{4.55, 3.0}, {4.55, 7.0}});
  const Snapshot f = pincer(*farther);
  ASSERT_FALSE(vo_of(f, VoFallback::stop).any_safe());
  const Best best = brute_best(f, true);
  ASSERT_GT(best.margin, best.runner_up + 1e-4);
  const VoHeadings hf = vo_of(f, VoFallback::escape);
  ASSERT_EQ(hf.escape.size(), 1u);
  EXPECT_TRUE(same(hf.escape[0], best.action));
  EXPECT_GT(brute_score(f, hf.escape[0]).clearance, 0.0);
}

/// A robot somewhere in the map (sometimes near a border or the interior
/// wall at x = 3) with 1-6 obstacles 0.52-1.1 m away, of random speed limits
/// (some static); with `static_only`, 3-8 static ones 0.505-0.75 m away;
/// and 0-4 more 0.8-1.6 m away.
Snapshot crowded(const ProblemSpec& problem, Rng& rng, bool static_only) {
  const bool near_border = rng.uniform() < 0.3;
  const bool near_wall = !near_border && rng.uniform() < 0.3;
  const double x = near_border ? rng.uniform(0.32, 0.8)
                   : near_wall ? rng.uniform(3.32, 3.8)
                               : rng.uniform(1.5, 8.5);
  const Vec2 p(x, rng.uniform(1.5, 8.5));
  Snapshot s = snapshot_at(problem, p, rng.uniform(-kPi, kPi));
  const int n = static_cast<int>(rng.below(6)) + (static_only ? 3 : 1);
  for (int i = 0; i < n; ++i) {
    const double speed = static_only || rng.uniform() < 0.25 ? 0.0 : rng.uniform(0.0, 0.3);
    const double d = static_only ? rng.uniform(0.505, 0.75) : rng.uniform(0.52, 1.1);
    add_obstacle(s, p + d * unit(rng.uniform(-kPi, kPi)), 0.2, speed);
  }
  // Farther ones, which escape's filter of binding obstacles must weigh right.
  const int far = static_cast<int>(rng.below(5));
  for (int i = 0; i < far; ++i)
    add_obstacle(s, p + rng.uniform(0.8, 1.6) * unit(rng.uniform(-kPi, kPi)), 0.2,
                 static_only ? 0.0 : rng.uniform(0.0, 0.3));
  return s;
}

/// Checks escape's choice on `s` (nothing VO-safe) against the brute force:
/// the offered actions touch nothing and have the largest margin, or,
/// when none is offered, no move that touches nothing beats standing still.
void expect_least_unsafe(const Snapshot& s) {
  const VoHeadings h = vo_of(s, VoFallback::escape);
  ASSERT_FALSE(h.any_safe());
  const double still = brute_score(s, {0.0, s.robot.heading}).margin;
  const double best = std::max(still, brute_best(s, true).margin);
  EXPECT_NEAR(h.escape_margin, best, 1e-7);
  if (h.escape.empty()) {
    EXPECT_GE(still, best - 1e-7);
    return;
  }
  EXPECT_LT(still, best + 1e-7);
  for (const Action& a : h.escape) {
    const Score sc = brute_score(s, a);
    EXPECT_GT(sc.clearance, -1e-9);
    EXPECT_GE(sc.margin, best - 1e-7) << "(" << a.speed << ", " << a.heading << ")";
  }
}

TEST(Escape, MatchesTheBruteForceOnRandomCrowds) {
  auto problem = paper_problem();
  problem->walls.push_back({{3.0, 3.0}, {3.0, 7.0}});  // an interior wall some robots are near
  Rng gen(derive_seed(11, "escape_crowds"));
  int checked = 0, moved = 0, tried = 0;
  while (checked < 400 && ++tried < 200000) {
    const Snapshot s = crowded(*problem, gen, false);
    if (vo_of(s, VoFallback::stop).any_safe()) continue;
    if (!(brute_score(s, {0.0, 0.0}).clearance > 0.0)) continue;  // already touching
    SCOPED_TRACE("crowd " + std::to_string(checked));
    expect_least_unsafe(s);
    ++checked;
    moved += !vo_of(s, VoFallback::escape).escape.empty();
  }
  std::printf("[ counts   ] %d crowds with nothing safe, escape moved in %d\n", checked, moved);
  ASSERT_EQ(checked, 400);
  EXPECT_GT(moved, 40);          // the cases where escape matters are exercised
  EXPECT_LT(moved, checked);     // and so are those where standing still is best
}

TEST(Escape, StandsStillAmongStaticObstacles) {
  // Zero inflation: standing still keeps the current clearance as margin,
  // and every move's path starts there, so no move beats it. Escape is then
  // stop, which cannot collide with anything static.
  auto problem = paper_problem();
  problem->walls.push_back({{3.0, 3.0}, {3.0, 7.0}});
  Rng gen(derive_seed(12, "escape_static"));
  int checked = 0, tried = 0;
  while (checked < 200 && ++tried < 400000) {
    const Snapshot s = crowded(*problem, gen, true);
    if (vo_of(s, VoFallback::stop).any_safe()) continue;
    if (!(brute_score(s, {0.0, 0.0}).clearance > 0.0)) continue;
    SCOPED_TRACE("static crowd " + std::to_string(checked));
    expect_least_unsafe(s);
    EXPECT_TRUE(vo_of(s, VoFallback::escape).escape.empty());
    ++checked;
  }
  ASSERT_EQ(checked, 200);
}

TEST(Escape, PositiveMarginIsExactlyVoSafe) {
  // The margin is what the endpoint VO thresholds at zero: for v_max and the
  // backward speed, a heading of the window is VO-safe iff its margin is > 0.
  auto problem = paper_problem();
  problem->walls.push_back({{3.0, 3.0}, {3.0, 7.0}});
  Rng gen(derive_seed(13, "escape_vo"));
  int compared = 0;
  for (int n = 0; n < 2000; ++n) {
    const Snapshot s = crowded(*problem, gen, gen.uniform() < 0.3);
    if (!(brute_score(s, {0.0, 0.0}).clearance > 0.0)) continue;
    VelocityObstacles vo;
    vo.reset(s, VoSettings{});
    VoHeadings h;
    vo.compute(s.robot.position, s.robot.heading, h);
    for (int k = 0; k < 50; ++k) {
      const double heading = wrap_angle(s.robot.heading + gen.uniform(-1.9, 1.9));
      for (const bool forward : {true, false}) {
        const Action a{forward ? h.forward_speed : h.backward_speed, heading};
        const double margin = escape_score(vo.world(), s.robot.position, a, s.spec().dt).margin;
        if (std::abs(margin) < 1e-7) continue;  // on a boundary
        EXPECT_EQ(set_contains(forward ? h.forward : h.backward, heading), margin > 0.0)
            << "snapshot " << n << " (" << a.speed << ", " << heading << ") margin " << margin;
        if (k < 5) {
          EXPECT_NEAR(margin, brute_score(s, a).margin, 1e-7);
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 100000);
}

TEST(Escape, BindingObstaclesDecideEveryScore) {
  // keep_binding() leaves out what cannot matter: every action within reach
  // scores the same margin, and a clearance of the same sign, without them.
  auto problem = paper_problem();
  problem->walls.push_back({{3.0, 3.0}, {3.0, 7.0}});
  Rng gen(derive_seed(14, "escape_binding"));
  int dropped = 0;
  for (int n = 0; n < 3000; ++n) {
    Snapshot s = crowded(*problem, gen, gen.uniform() < 0.3);
    VelocityObstacles vo;
    vo.reset(s, VoSettings{});
    const VoWorld& world = vo.world();
    const double reach = gen.uniform(0.05, 0.6);
    VoWorld binding;
    keep_binding(world, s.robot.position, reach, binding);
    dropped += static_cast<int>(world.x.size() - binding.x.size() + world.walls.size() -
                                binding.walls.size());
    for (int k = 0; k < 40; ++k) {
      const Action a{gen.uniform(-reach, reach), gen.uniform(-kPi, kPi)};
      const EscapeScore all = escape_score(world, s.robot.position, a, 1.0);
      const EscapeScore kept = escape_score(binding, s.robot.position, a, 1.0);
      ASSERT_EQ(all.margin, kept.margin) << "snapshot " << n;
      ASSERT_EQ(all.clearance > 0.0, kept.clearance > 0.0) << "snapshot " << n;
    }
  }
  EXPECT_GT(dropped, 3000);  // the filter does leave things out
}

Params planner_params(const std::string& name, const char* fallback) {
  Params p = default_params(name);
  if (p.has("simulations")) p.set("simulations", "40");
  p.set("vo_fallback", fallback);
  return p;
}

TEST(Escape, PlannersStopOrEscapeAsTold) {
  const auto problem = paper_problem();
  const Snapshot s = pincer(*problem);
  const Best best = brute_best(s, true);
  for (const char* name : {"vo_planner", "mcts_vo_tree", "mcts_vo2"}) {
    SCOPED_TRACE(name);
    Rng r1(5), r2(5);
    const PlanResult stop = make_planner(name, planner_params(name, "stop"))->plan(s, r1);
    EXPECT_EQ(stop.action.speed, 0.0);
    EXPECT_EQ(stop.stats.scalars.at("nothing_safe"), 1.0);
    EXPECT_EQ(stop.stats.scalars.at("escape_actions"), 0.0);
    const PlanResult escape = make_planner(name, planner_params(name, "escape"))->plan(s, r2);
    EXPECT_TRUE(same(escape.action, best.action))
        << "(" << escape.action.speed << ", " << escape.action.heading << ")";
    EXPECT_EQ(escape.stats.scalars.at("nothing_safe"), 1.0);
    EXPECT_EQ(escape.stats.scalars.at("escape_actions"), 1.0);
    EXPECT_NEAR(escape.stats.scalars.at("escape_margin"), best.margin, 1e-9);
    if (std::string(name) != "vo_planner") {
      // What the tree sees at the root: the least-unsafe action alone.
      ASSERT_EQ(escape.stats.root_actions.size(), 1u);
      EXPECT_EQ(escape.stats.scalars.at("safe_actions"), 0.0);  // it is not VO-safe
      ASSERT_EQ(stop.stats.root_actions.size(), 11u);
    }
  }
}

TEST(Escape, UnknownFallbackIsAnError) {
  Params p = default_params("vo_planner");
  EXPECT_ANY_THROW(p.set("vo_fallback", "run"));
  EXPECT_THROW(vo_fallback_from_string("run"), Error);
}

}  // namespace
}  // namespace vomcts
