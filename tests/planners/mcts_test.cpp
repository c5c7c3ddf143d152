// MCTS variants and vo_planner on hand-made snapshots: valid actions (also on
// degenerate snapshots), determinism, statistics, the model's terminal
// values, and no heap allocation that grows with the number of simulations.
#include "planners/mcts/mcts.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "planners/registry.hpp"
#include "planners/vo/velocity_obstacles.hpp"
#include "tests/planners/snapshot_util.hpp"
#include "planners/stat_keys.hpp"

// Counts heap allocations while `g_counting` is set (this test binary only).
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// Replaces every plain and nothrow form of the global allocation functions, so that each
// allocation and its release go through the same pair (sanitizers check that).
// GCC's mismatch warning does not know these are the allocation functions.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
void* counted_alloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_alloc(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace vomcts {
namespace {

using test::add_obstacle;
using test::paper_problem;
using test::random_snapshot_with_close_obstacles;
using test::snapshot_at;

const char* const kPlanners[] = {"mcts", "mcts_vo_tree", "mcts_vo_rollout", "mcts_vo2",
                                 "vo_planner"};

bool vo_in_tree(const std::string& name) { return name == "mcts_vo_tree" || name == "mcts_vo2"; }
bool vo_in_rollout(const std::string& name) {
  return name == "mcts_vo_rollout" || name == "mcts_vo2";
}

const char* const kFallbacks[] = {"stop", "escape"};

std::unique_ptr<Planner> make(const std::string& name, int simulations = 20,
                              const char* fallback = "stop") {
  Params p = default_params(name);
  if (p.has("simulations")) p.set("simulations", std::to_string(simulations));
  p.set("vo_fallback", fallback);
  return make_planner(name, p);
}

VoSettings vo_settings(const char* fallback) {
  VoSettings s;
  s.fallback = vo_fallback_from_string(fallback);
  return s;
}

/// The action must come from the action set the planner is defined over.
void expect_valid(const std::string& name, const Snapshot& s, const Action& a,
                  const VoSettings& settings = VoSettings{}) {
  if (name == "vo_planner") {
    VelocityObstacles vo;
    vo.reset(s, settings);
    VoHeadings h;
    vo.compute(s.robot.position, s.robot.heading, h);
    if (!h.forward.empty()) {
      EXPECT_EQ(a.speed, h.forward_speed);
      EXPECT_TRUE(set_contains(h.forward, a.heading, 1e-12)) << a.heading;
    } else if (!h.backward.empty()) {
      EXPECT_EQ(a.speed, h.backward_speed);
      EXPECT_TRUE(set_contains(h.backward, a.heading, 1e-12)) << a.heading;
    } else if (!h.escape.empty()) {
      EXPECT_TRUE(contains_action(h.escape, a)) << "(" << a.speed << ", " << a.heading << ")";
    } else {
      EXPECT_EQ(a.speed, 0.0);
    }
    return;
  }
  std::vector<Action> set;
  if (vo_in_tree(name)) {
    set = vo_action_set(s, settings);
  } else {
    build_action_set(s.spec().action_space, s.robot, s.spec().dt, set);
  }
  EXPECT_TRUE(contains_action(set, a)) << name << ": (" << a.speed << ", " << a.heading << ")";
}

TEST(Planners, ReturnActionsOfTheirActionSetOnRandomSnapshots) {
  const auto problem = paper_problem();
  for (const char* fallback : kFallbacks) {
    Rng gen(derive_seed(3, "random_snapshots"));
    for (const char* name : kPlanners) {
      SCOPED_TRACE(std::string(name) + " " + fallback);
      const auto planner = make(name, 20, fallback);
      for (int n = 0; n < 150; ++n) {
        const Snapshot s = random_snapshot_with_close_obstacles(*problem, gen);
        Rng rng(derive_seed(5, "planner", static_cast<std::uint64_t>(n)));
        expect_valid(name, s, planner->plan(s, rng).action, vo_settings(fallback));
      }
    }
  }
}

/// Degenerate snapshots: no obstacles, boxed in, inside an inflated disc,
/// goal behind a wall, facing a border, a full-circle and a zero turning
/// window, the text action set (no backward speed).
std::vector<Snapshot> degenerate_snapshots(std::vector<std::unique_ptr<ProblemSpec>>& problems) {
  std::vector<Snapshot> out;
  problems.push_back(paper_problem());
  const ProblemSpec& paper = *problems.back();
  out.push_back(snapshot_at(paper, {5, 5}, 0.7));  // nothing around
  Snapshot boxed = snapshot_at(paper, {5, 5}, 0.0);
  for (int k = 0; k < 8; ++k) add_obstacle(boxed, Vec2(5, 5) + 0.55 * unit(k * kPi / 4));
  out.push_back(boxed);
  Snapshot inside = snapshot_at(paper, {5, 5}, 0.0);
  add_obstacle(inside, {5.6, 5});
  out.push_back(inside);
  Snapshot deep = snapshot_at(paper, {5, 5}, 0.0);
  add_obstacle(deep, {5.3, 5.1});  // every end point inside the inflated disc
  out.push_back(deep);
  out.push_back(snapshot_at(paper, {0.32, 5}, kPi));  // nose to the left border

  problems.push_back(paper_problem());
  problems.back()->walls.push_back({{2.5, 6.5}, {6.5, 2.5}});  // between (4, 4) and the goal
  out.push_back(snapshot_at(*problems.back(), {4, 4}, kPi / 4));
  out.push_back(snapshot_at(*problems.back(), {4.2, 4.2}, kPi / 4));  // at the wall

  Snapshot spin = snapshot_at(paper, {5, 5}, 1.0);
  spin.robot.max_turn_rate = 4.0;  // the window is the whole circle
  add_obstacle(spin, {5.8, 5});
  out.push_back(spin);
  Snapshot rail = snapshot_at(paper, {5, 5}, 0.0);
  rail.robot.max_turn_rate = 0.0;  // one heading only
  add_obstacle(rail, {5.8, 5});
  out.push_back(rail);

  problems.push_back(paper_problem());
  problems.back()->action_space.kind = ActionSetKind::text;
  Snapshot text = snapshot_at(*problems.back(), {5, 5}, 0.0);
  add_obstacle(text, {5.8, 5.1});
  out.push_back(text);
  Snapshot text_boxed = boxed;
  text_boxed.problem = problems.back().get();
  out.push_back(text_boxed);
  return out;
}

TEST(Planners, ReturnActionsOfTheirActionSetOnDegenerateSnapshots) {
  std::vector<std::unique_ptr<ProblemSpec>> problems;
  const auto snapshots = degenerate_snapshots(problems);
  for (const char* fallback : kFallbacks) {
    for (const char* name : kPlanners) {
      const auto planner = make(name, 60, fallback);
      for (std::size_t n = 0; n < snapshots.size(); ++n) {
        SCOPED_TRACE(std::string(name) + " " + fallback + " snapshot " + std::to_string(n));
        Rng rng(derive_seed(9, "planner", n));
        const PlanResult r = planner->plan(snapshots[n], rng);
        expect_valid(name, snapshots[n], r.action, vo_settings(fallback));
        EXPECT_TRUE(r.stats.vo_computed);
      }
    }
  }
}

TEST(Planners, BoxedInVoPlannersStandStill) {
  std::vector<std::unique_ptr<ProblemSpec>> problems;
  const auto snapshots = degenerate_snapshots(problems);
  for (const char* name : {"mcts_vo_tree", "mcts_vo2", "vo_planner"}) {
    const auto planner = make(name, 30);
    Rng rng(1);
    for (const std::size_t n : {1u, 3u}) {  // boxed, deep inside
      const PlanResult r = planner->plan(snapshots[n], rng);
      EXPECT_EQ(r.action.speed, 0.0) << name << " " << n;
      EXPECT_TRUE(r.stats.safe_forward.empty());
      EXPECT_TRUE(r.stats.safe_backward.empty());
    }
  }
}

TEST(Planners, SameSnapshotAndSeedGiveTheSameDecision) {
  const auto problem = paper_problem();
  Rng gen(derive_seed(4, "random_snapshots"));
  const Snapshot a = random_snapshot_with_close_obstacles(*problem, gen);
  const Snapshot b = random_snapshot_with_close_obstacles(*problem, gen);
  for (const char* name : kPlanners) {
    const auto p1 = make(name, 80);
    const auto p2 = make(name, 80);
    Rng r1(42), r2(42), other(7);
    const PlanResult x = p1->plan(a, r1);
    p2->plan(b, other);  // a used pool must not change the next decision
    const PlanResult y = p2->plan(a, r2);
    EXPECT_EQ(x.action.speed, y.action.speed) << name;
    EXPECT_EQ(x.action.heading, y.action.heading) << name;
    EXPECT_EQ(x.stats.scalars, y.stats.scalars) << name;
    ASSERT_EQ(x.stats.root_actions.size(), y.stats.root_actions.size());
    for (std::size_t i = 0; i < x.stats.root_actions.size(); ++i) {
      EXPECT_EQ(x.stats.root_actions[i].q, y.stats.root_actions[i].q);
      EXPECT_EQ(x.stats.root_actions[i].visits, y.stats.root_actions[i].visits);
    }
    EXPECT_EQ(r1.state(), r2.state()) << name << ": the same number of draws";
  }
}

TEST(Mcts, StatisticsDescribeTheTree) {
  const auto problem = paper_problem();
  Rng gen(derive_seed(6, "random_snapshots"));
  for (const char* name : {"mcts", "mcts_vo_tree", "mcts_vo_rollout", "mcts_vo2"}) {
    const auto planner = make(name, 150);
    for (int n = 0; n < 20; ++n) {
      const Snapshot s = random_snapshot_with_close_obstacles(*problem, gen);
      Rng rng(static_cast<std::uint64_t>(n));
      const PlanResult r = planner->plan(s, rng);
      const auto& sc = r.stats.scalars;
      EXPECT_EQ(sc.at(plan_stat::simulations), 150.0);
      EXPECT_GE(sc.at(plan_stat::tree_size), 1.0);
      EXPECT_LE(sc.at(plan_stat::tree_size), 151.0);  // one node per simulation at most
      EXPECT_EQ(sc.at(plan_stat::root_actions), static_cast<double>(r.stats.root_actions.size()));
      EXPECT_LE(sc.at(plan_stat::safe_actions), sc.at(plan_stat::root_actions));
      if (vo_in_tree(name)) {
        EXPECT_EQ(sc.at(plan_stat::safe_actions), sc.at(plan_stat::root_actions)) << name;
      }
      int visits = 0;
      double best = -1e300;
      for (const RootActionStat& a : r.stats.root_actions) {
        visits += a.visits;
        if (a.visits > 0) best = std::max(best, a.q);
      }
      EXPECT_EQ(visits, 150) << name;  // every simulation passes through the root
      EXPECT_EQ(sc.at(plan_stat::best_q), best);
      EXPECT_GE(sc.at(plan_stat::tree_depth), sc.at(plan_stat::tree_size) > 1 ? 1.0 : 0.0);
    }
  }
}

TEST(Mcts, CollidingActionsAreTerminalAtMinus100) {
  // An obstacle 0.6 m ahead: actions whose end point is within r_R + r_i =
  // 0.5 m of it end the simulation at -100 (no discounting, no rollout).
  const auto problem = paper_problem();
  Snapshot s = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(s, {5.6, 5});
  const auto planner = make("mcts", 2000);
  Rng rng(3);
  const PlanResult r = planner->plan(s, rng);
  int colliding = 0;
  for (const RootActionStat& a : r.stats.root_actions) {
    ASSERT_GT(a.visits, 0);
    const Vec2 end = s.robot.position + a.action.speed * unit(a.action.heading);
    const bool hits = (end - Vec2(5.6, 5)).norm() <= 0.5;
    colliding += hits;
    if (hits) {
      EXPECT_EQ(a.q, -100.0) << a.action.speed << " " << a.action.heading;
    } else {
      EXPECT_GT(a.q, -100.0);
    }
  }
  EXPECT_GT(colliding, 3);
  const Vec2 chosen = s.robot.position + r.action.speed * unit(r.action.heading);
  EXPECT_GT((chosen - Vec2(5.6, 5)).norm(), 0.5);
}

TEST(Mcts, AnytimeModeReportsTheSimulationsRun) {
  const auto problem = paper_problem();
  Rng gen(derive_seed(8, "random_snapshots"));
  const Snapshot s = random_snapshot_with_close_obstacles(*problem, gen);
  Params p = default_params("mcts_vo_tree");
  p.set("time_budget", "0.003");
  const auto planner = make_planner("mcts_vo_tree", p);
  Rng rng(1);
  const PlanResult r = planner->plan(s, rng);
  EXPECT_GE(r.stats.scalars.at(plan_stat::simulations), 1.0);
  int visits = 0;
  for (const RootActionStat& a : r.stats.root_actions) visits += a.visits;
  EXPECT_EQ(visits, r.stats.scalars.at(plan_stat::simulations));
  expect_valid("mcts_vo_tree", s, r.action);
}

TEST(Mcts, SearchAllocatesNothingPerSimulation) {
  // After a warm-up at the largest m, a step's allocations (the result's
  // statistics, the per-step setup) must not grow with the simulations run:
  // the node pool and the scratch buffers are reused. With escape the
  // rollouts leave boxed-in states the stop fallback would sit in, so they
  // meet states the warm-up did not: the VO buffers are sized per step.
  const auto problem = paper_problem();
  Rng gen(derive_seed(10, "random_snapshots"));
  Snapshot constrained = random_snapshot_with_close_obstacles(*problem, gen);
  add_obstacle(constrained, constrained.robot.position + 0.9 * unit(constrained.robot.heading));
  // Nothing safe at the root, and often in the tree: escape's scratch is reused too.
  Snapshot pincer = snapshot_at(*problem, {5, 5}, 0.0);
  add_obstacle(pincer, Vec2(5, 5) + 0.58 * unit(0.6));
  add_obstacle(pincer, Vec2(5, 5) + 0.58 * unit(-0.6));
  struct Case {
    const Snapshot* snapshot;
    const char* fallback;
  };
  for (const Case& c : {Case{&constrained, "stop"}, Case{&constrained, "escape"},
                        Case{&pincer, "stop"}, Case{&pincer, "escape"}}) {
    for (const char* name : {"mcts", "mcts_vo_tree", "mcts_vo_rollout", "mcts_vo2"}) {
      const Snapshot& s = *c.snapshot;
      const char* fallback = c.fallback;
      SCOPED_TRACE(std::string(name) + " " + fallback);
      Params small = default_params(name), large = default_params(name);
      small.set("simulations", "50");
      large.set("simulations", "400");
      small.set("vo_fallback", fallback);
      large.set("vo_fallback", fallback);
      MctsPlanner a(name, mcts_settings_from(small, vo_in_tree(name), vo_in_rollout(name)));
      MctsPlanner b(name, mcts_settings_from(large, vo_in_tree(name), vo_in_rollout(name)));
      Rng warm(1);
      a.plan(s, warm);
      b.plan(s, warm);
      b.plan(s, warm);
      auto count = [&](MctsPlanner& p) {
        Rng rng(2);
        g_allocations = 0;
        g_counting = true;
        const PlanResult r = p.plan(s, rng);
        g_counting = false;
        return g_allocations.load();
      };
      const long with_50 = count(a);
      const long with_400 = count(b);
      EXPECT_GT(with_50, 0) << "the counter must see the per-step allocations";
      EXPECT_LE(with_400, with_50) << name;
    }
  }
}

}  // namespace
}  // namespace vomcts
