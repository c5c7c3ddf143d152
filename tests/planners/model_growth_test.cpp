// `model_growth` (beyond the paper, off by default): the MCTS model's obstacle
// discs grow with the simulated step, r_R + r_i + v_max,i min(k t_s, cap).
// With 0 the model and the search are exactly the static ones; with a cap the
// k-th step is terminal inside the grown disc; negative values are refused.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "planners/mcts/mcts.hpp"
#include "planners/mcts/model.hpp"
#include "planners/registry.hpp"
#include "tests/planners/snapshot_util.hpp"

namespace vomcts {
namespace {

using test::add_obstacle;
using test::paper_problem;
using test::random_snapshot_with_close_obstacles;
using test::snapshot_at;

const char* const kMctsPlanners[] = {"mcts", "mcts_vo_tree", "mcts_vo_rollout", "mcts_vo2"};

std::unique_ptr<Planner> make_with_growth(const std::string& name, const char* growth,
                                          int simulations) {
  Params p = default_params(name);
  p.set("simulations", std::to_string(simulations));
  if (growth) p.set("model_growth", growth);
  return make_planner(name, p);
}

/// Every root statistic and the chosen action, exactly.
bool same_plan(const PlanResult& a, const PlanResult& b) {
  if (a.action.speed != b.action.speed || a.action.heading != b.action.heading) return false;
  if (a.stats.root_actions.size() != b.stats.root_actions.size()) return false;
  for (std::size_t i = 0; i < a.stats.root_actions.size(); ++i) {
    const RootActionStat& x = a.stats.root_actions[i];
    const RootActionStat& y = b.stats.root_actions[i];
    if (x.q != y.q || x.visits != y.visits || x.action.speed != y.action.speed ||
        x.action.heading != y.action.heading)
      return false;
  }
  return a.stats.scalars == b.stats.scalars;
}

TEST(ModelGrowth, ZeroIsTheStaticModelStepForStep) {
  // A model built without the option against one built with growth 0 and a
  // deep table bound: every step outcome equal at every k, on random states.
  const auto problem = paper_problem();
  Rng gen(derive_seed(21, "growth_snapshots"));
  for (int n = 0; n < 20; ++n) {
    const Snapshot s = random_snapshot_with_close_obstacles(*problem, gen);
    PlanningModel plain, zero;
    plain.build(s, 5.0);
    zero.build(s, 5.0, 0.0, 100);
    for (int trial = 0; trial < 200; ++trial) {
      const Vec2 p(gen.uniform(0.0, 10.0), gen.uniform(0.0, 10.0));
      const Action a{gen.uniform(-0.1, 0.3), gen.uniform(-kPi, kPi)};
      const int k = static_cast<int>(gen.below(101));
      Vec2 p1 = p, p2 = p;
      double h1 = 0.0, h2 = 0.0;
      const StepOutcome o1 = plain.step(p1, h1, a, k);
      const StepOutcome o2 = zero.step(p2, h2, a, k);
      EXPECT_EQ(o1.reward, o2.reward);
      EXPECT_EQ(o1.terminal, o2.terminal);
      EXPECT_EQ(plain.collides(p, k), plain.collides(p));  // no growth: k does not matter
    }
  }
}

TEST(ModelGrowth, ZeroGivesTheSameSearchAsWithoutTheOption) {
  // Same snapshot and seed: a planner built from the defaults (no model_growth
  // given) and one given model_growth=0 agree on every root statistic; a
  // positive growth changes some of them (so the comparison can fail).
  const auto problem = paper_problem();
  for (const char* name : kMctsPlanners) {
    Rng gen(derive_seed(5, "growth_snapshots"));
    int differs_with_growth = 0;
    for (int n = 0; n < 12; ++n) {
      const Snapshot s = random_snapshot_with_close_obstacles(*problem, gen);
      const auto plain = make_with_growth(name, nullptr, 60);
      const auto zero = make_with_growth(name, "0", 60);
      const auto grown = make_with_growth(name, "3", 60);
      Rng r1(n), r2(n), r3(n);
      const PlanResult a = plain->plan(s, r1);
      const PlanResult b = zero->plan(s, r2);
      const PlanResult c = grown->plan(s, r3);
      EXPECT_TRUE(same_plan(a, b)) << name << " snapshot " << n;
      differs_with_growth += !same_plan(a, c);
    }
    EXPECT_GT(differs_with_growth, 0) << name;
  }
}

TEST(ModelGrowth, TheKthStepIsTerminalInsideTheGrownDisc) {
  // Robot standing (speed 0) at distance d from an obstacle (r_i 0.2,
  // v_max 0.2 m/s; r_R 0.3; t_s 1 s): step k is a collision exactly when
  // d <= 0.5 + 0.2 min(k, cap).
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(s, {5, 5});
  const Action stand{0.0, 0.0};
  for (const double cap : {0.0, 1.0, 2.0, 2.5, 3.0}) {
    PlanningModel model;
    model.build(s, 5.0, cap, 100);
    for (const double d : {0.45, 0.6, 0.75, 0.85, 0.95, 1.05, 1.15}) {
      for (int k = 1; k <= 6; ++k) {
        Vec2 p(5.0 + d, 5.0);
        double h = 0.0;
        const StepOutcome o = model.step(p, h, stand, k);
        const bool inside = d <= 0.5 + 0.2 * std::min(static_cast<double>(k), cap);
        EXPECT_EQ(o.terminal, inside) << "cap " << cap << " d " << d << " k " << k;
        if (inside) {
          EXPECT_EQ(o.reward, -100.0);
        }
      }
    }
  }
}

TEST(ModelGrowth, RootActionsEndingInTheGrownDiscAreTerminal) {
  // An obstacle 0.95 m ahead: forward actions whose end point lies within
  // r_R + r_i + v_max t_s = 0.7 m of it (but outside 0.5 m) are worth -100
  // with growth 1 and not with growth 0.
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  const Vec2 obstacle(5.95, 5);
  add_obstacle(s, obstacle);
  int grown_only = 0;
  for (const char* growth : {"0", "1"}) {
    const auto planner = make_with_growth("mcts", growth, 2000);
    Rng rng(3);
    const PlanResult r = planner->plan(s, rng);
    const double radius = growth[0] == '0' ? 0.5 : 0.7;
    for (const RootActionStat& a : r.stats.root_actions) {
      ASSERT_GT(a.visits, 0);
      const double d = (s.robot.position + a.action.speed * unit(a.action.heading) - obstacle).norm();
      if (d <= radius) {
        EXPECT_EQ(a.q, -100.0) << growth << ": " << a.action.speed << " " << a.action.heading;
      } else {
        EXPECT_GT(a.q, -100.0) << growth << ": " << a.action.speed << " " << a.action.heading;
      }
      if (growth[0] == '1') grown_only += d > 0.5 && d <= 0.7;
    }
  }
  EXPECT_GT(grown_only, 2);
}

TEST(ModelGrowth, EveryMctsPlannerDeclaresItOffByDefaultAndRefusesNegatives) {
  for (const char* name : kMctsPlanners) {
    Params p = default_params(name);
    ASSERT_TRUE(p.has("model_growth")) << name;
    EXPECT_EQ(p.real("model_growth"), 0.0) << name;
    EXPECT_THROW(p.set("model_growth", "-0.5"), Error) << name;
    p.set("model_growth", "2.5");
    EXPECT_EQ(p.real("model_growth"), 2.5);
  }
}

}  // namespace
}  // namespace vomcts
