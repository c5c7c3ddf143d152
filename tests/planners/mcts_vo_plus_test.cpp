// mcts_vo_plus (planners/mcts_vo_plus.hpp): Algorithm 1's one-step guarantee
// against the brute-force oracle whenever a safe heading exists, the
// constructed trap that tells it from mcts_vo_tree, the velocity tracker, and
// determinism.
#include "planners/mcts_vo_plus.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "tests/planners/episode_util.hpp"
#include "tests/planners/oracle_util.hpp"
#include "tests/planners/snapshot_util.hpp"

namespace vomcts {
namespace {

using test::add_obstacle;
using test::brute_score;
using test::paper_problem;

/// The snapshot sequence of obstacles moving at constant velocities: step k
/// of `steps` has each obstacle at its final position minus (steps-1-k) v t_s.
std::vector<Snapshot> history(const Snapshot& last, const std::vector<Vec2>& velocities,
                              int steps) {
  std::vector<Snapshot> out;
  for (int k = 0; k < steps; ++k) {
    Snapshot s = last;
    s.step = last.step - (steps - 1 - k);
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      s.obstacles[i].position -= (steps - 1 - k) * last.spec().dt * velocities[i];
    out.push_back(s);
  }
  return out;
}

/// True when the brute-force oracle finds a heading of the turning window
/// that is one-step safe at v_max or at the backward speed (Algorithm 1's
/// question, asked of the snapshot directly).
bool oracle_has_safe_heading(const Snapshot& s) {
  const int n = 181;
  for (const double v : {s.robot.max_speed, s.robot.min_speed})
    for (int k = 0; k < n; ++k) {
      const double h = wrap_angle(s.robot.heading + s.max_turn() * (2.0 * k / (n - 1) - 1.0));
      if (brute_score(s, {v, h}).margin > 1e-7) return true;
    }
  return false;
}

void expect_one_step_safe(const std::vector<std::string>& sets, std::uint64_t seed) {
  const auto problem = paper_problem();
  Rng gen(derive_seed(seed, "plus_oracle"));
  int checked = 0, nothing_safe = 0;
  for (int n = 0; n < 120; ++n) {
    Snapshot last = test::random_snapshot_with_close_obstacles(*problem, gen);
    last.step = 2 + static_cast<int>(gen.below(50));
    std::vector<Vec2> v;
    for (std::size_t i = 0; i < last.obstacles.size(); ++i)
      v.push_back(gen.uniform(0.0, 0.2) * unit(gen.uniform(-kPi, kPi)));
    auto planner = test::make("mcts_vo_plus", sets);
    planner->reset();
    PlanResult r;
    for (const Snapshot& s : history(last, v, 3)) {
      Rng rng(derive_seed(seed, "planner", s.step));
      r = planner->plan(s, rng);
    }
    test::expect_valid_action(last, r.action);
    if (!oracle_has_safe_heading(last)) {
      ++nothing_safe;
      continue;
    }
    const test::Score score = brute_score(last, r.action);
    EXPECT_GT(score.margin, -1e-9) << "snapshot " << n << ": (" << r.action.speed << ", "
                                   << r.action.heading << ") is not one-step safe";
    ++checked;
  }
  std::printf("[ counts   ] %d with a safe heading checked, %d with none\n", checked, nothing_safe);
  EXPECT_GT(checked, 60);
  EXPECT_GT(nothing_safe, 5);  // the other branch is exercised too
}

TEST(MctsVoPlus, OneStepSafeWheneverAlgorithm1HasASafeHeading) {
  expect_one_step_safe({"simulations=30"}, 1);
}

TEST(MctsVoPlus, OneStepSafeWithEveryIdeaSwitchedOtherwise) {
  expect_one_step_safe({"simulations=30", "two_step=worst_case", "no_safe_rule=time_to_reach",
                        "reach_model=worst_case", "evade_time=2", "threat_weight=0.5",
                        "tree_vo=observed", "depth=20"},
                       2);
}

/// The robot ringed by four obstacles that could move (declared 0.3 m/s, in
/// fact static) 0.85 m away at 0, 90, 180 and 270 degrees: every v_max and
/// backward end point at any heading lies within an inflated disc (0.8 m),
/// so Algorithm 1 finds nothing safe and MCTS_VO_TREE stands, although the
/// 0.8 m gaps between the bodies let a 0.6 m robot through. A fifth
/// obstacle walks straight at the robot from the east.
const char* kTrap =
    "name: trap\n"
    "robot: {start: [5, 5], heading: 1.5707963267948966, goal: [9, 9]}\n"
    "obstacles:\n"
    "  - {position: [5.85, 5.0], radius: 0.2, max_speed: 0.3, behaviour: static}\n"
    "  - {position: [5.0, 5.85], radius: 0.2, max_speed: 0.3, behaviour: static}\n"
    "  - {position: [4.15, 5.0], radius: 0.2, max_speed: 0.3, behaviour: static}\n"
    "  - {position: [5.0, 4.15], radius: 0.2, max_speed: 0.3, behaviour: static}\n"
    "  - {position: [8.0, 5.0], radius: 0.2, max_speed: 0.2,\n"
    "     behaviour: {type: linear, velocity: [-0.2, 0.0]}}\n"
    "episode: {dt: 1.0, substeps: 20, max_steps: 30, collision: contact}\n";

TEST(MctsVoPlus, MovesOutOfReachOfAnObstacleWalkingAtIt) {
  const EpisodeRecord tree = test::run_planner(kTrap, "mcts_vo_tree", 1, {"simulations=50"});
  ASSERT_EQ(tree.summary.outcome, Outcome::collision);
  ASSERT_TRUE(tree.summary.collision.has_value());
  EXPECT_EQ(tree.summary.collision->body_id, 4);  // the walker
  EXPECT_FALSE(tree.summary.collided_while_moving);  // a sitting duck
  for (const std::uint64_t seed : {1, 2, 3, 4}) {
    const EpisodeRecord plus = test::run_planner(kTrap, "mcts_vo_plus", seed);
    EXPECT_FALSE(plus.summary.any_collision) << "seed " << seed;
    EXPECT_GT(plus.summary.min_clearance, 0.0) << "seed " << seed;
    EXPECT_NE(plus.summary.outcome, Outcome::collision) << "seed " << seed;
  }
  // The same trap with the rule switched off is the paper's behaviour again.
  const EpisodeRecord stop = test::run_planner(kTrap, "mcts_vo_plus", 1,
                                               {"no_safe_rule=stop", "two_step=off"});
  EXPECT_EQ(stop.summary.outcome, Outcome::collision);
}

TEST(MctsVoPlus, SameEpisodeTwice) {
  const EpisodeRecord a = test::run_planner(kTrap, "mcts_vo_plus", 4);
  const EpisodeRecord b = test::run_planner(kTrap, "mcts_vo_plus", 4);
  EXPECT_EQ(a.summary.hash, b.summary.hash);
}

TEST(MctsVoPlus, SameActionsForTheSameSnapshotsAndSeed) {
  // Fresh planners, and one reset between uses, agree bit for bit on a
  // sequence (the tracker's memory included).
  const auto problem = paper_problem();
  Rng gen(derive_seed(5, "plus_determinism"));
  for (int n = 0; n < 10; ++n) {
    const Snapshot last = test::random_snapshot(*problem, gen, 40);
    std::vector<Vec2> v;
    for (std::size_t i = 0; i < last.obstacles.size(); ++i)
      v.push_back(gen.uniform(0.0, 0.2) * unit(gen.uniform(-kPi, kPi)));
    const std::vector<Snapshot> seq = history(last, v, 4);
    auto a = test::make("mcts_vo_plus");
    auto b = test::make("mcts_vo_plus");
    std::vector<Action> first;
    for (const Snapshot& s : seq) {
      Rng ra(derive_seed(n, "planner", s.step)), rb(derive_seed(n, "planner", s.step));
      first.push_back(a->plan(s, ra).action);
      test::expect_same_action(first.back(), b->plan(s, rb).action);
    }
    a->reset();
    for (std::size_t k = 0; k < seq.size(); ++k) {
      Rng rc(derive_seed(n, "planner", seq[k].step));
      test::expect_same_action(first[k], a->plan(seq[k], rc).action);
    }
  }
}

TEST(MctsVoPlus, ValidOnDegenerateSnapshots) {
  auto p = test::make("mcts_vo_plus");
  test::expect_valid_on_degenerate_snapshots(*p);
  EXPECT_TRUE(p->supports(Kinematics::heading_jump));
  EXPECT_FALSE(p->supports(Kinematics::unicycle));
  EXPECT_FALSE(p->supports(Kinematics::diff_drive));
}

TEST(MctsVoPlus, BadChoicesAreErrors) {
  Params p = default_params("mcts_vo_plus");
  EXPECT_THROW(p.set("no_safe_rule", "flee"), Error);
  EXPECT_THROW(p.set("two_step", "maybe"), Error);
  EXPECT_THROW(p.set("trap_penalty", "5"), Error);  // a penalty is <= 0
  EXPECT_FALSE(p.has("vo_fallback"));              // no_safe_rule replaces it
}

TEST(VelocityTracker, EstimatesFromTheWindowAndForgetsOnRestart) {
  const auto problem = paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  add_obstacle(s, {5, 5});
  VelocityTracker t;
  const double dt = problem->dt;
  s.step = 0;
  t.observe(s, 3);
  EXPECT_FALSE(t.estimate(0, dt, 0.2).known);  // one sighting: no estimate
  EXPECT_FALSE(t.estimate(7, dt, 0.2).known);  // never seen
  for (int k = 1; k <= 5; ++k) {
    s.step = k;
    s.obstacles[0].position = Vec2(5, 5) + k * Vec2(0.1, -0.05) + (k % 2 ? 0.02 : 0.0) * Vec2(1, 0);
    t.observe(s, 3);
  }
  // Steps 2..5: (5.5 + 0.02, 4.75) - (5.2, 4.9) over 3 s.
  const VelocityTracker::Estimate e = t.estimate(0, dt, 0.2);
  ASSERT_TRUE(e.known);
  EXPECT_NEAR(e.velocity.x(), (0.32) / 3.0, 1e-12);
  EXPECT_NEAR(e.velocity.y(), -0.05, 1e-12);
  // Capped at the declared bound.
  EXPECT_NEAR(t.estimate(0, dt, 0.05).velocity.norm(), 0.05, 1e-12);
  // A step at or before the last one seen (a new episode without reset) restarts.
  s.step = 0;
  t.observe(s, 3);
  EXPECT_FALSE(t.estimate(0, dt, 0.2).known);
}

}  // namespace
}  // namespace vomcts
