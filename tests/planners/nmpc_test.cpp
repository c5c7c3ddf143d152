#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "planners/nmpc.hpp"
#include "episode_util.hpp"
#include "snapshot_util.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {
namespace {

using test::make;

/// Random controls with |u_k| <= v_max.
std::vector<double> random_controls(Rng& rng, int horizon, double v_max) {
  std::vector<double> u(2 * static_cast<std::size_t>(horizon));
  for (int k = 0; k < horizon; ++k) {
    const double v = rng.uniform(0.0, v_max);
    const double h = rng.uniform(-kPi, kPi);
    u[2 * k] = v * std::cos(h);
    u[2 * k + 1] = v * std::sin(h);
  }
  return u;
}

double norm(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x * x;
  return std::sqrt(s);
}

TEST(NmpcObjective, AnalyticGradientMatchesFiniteDifferences) {
  const auto problem = test::paper_problem();
  for (int trial = 0; trial < 40; ++trial) {
    Rng rng(derive_seed(77, "gradient", trial));
    Snapshot s = test::random_snapshot(*problem, rng, 0);
    NmpcSettings settings;
    settings.horizon = 1 + static_cast<int>(rng.below(40));
    settings.controls = static_cast<int>(rng.below(settings.horizon + 1));  // 0: one per step
    settings.gamma = rng.uniform(0.5, 1.0);
    settings.margin = rng.uniform(0.0, 0.2);
    settings.kappa = rng.uniform(2.0, 8.0);
    settings.discount_penalties = trial % 2 == 0;
    settings.range = trial % 3 == 0 ? 0.0 : 5.0;
    settings.inflation_time = rng.uniform(0.0, 3.0);
    settings.constraint_steps = static_cast<int>(rng.below(7));
    const int controls = settings.controls > 0 ? settings.controls : settings.horizon;
    const std::vector<double> u = random_controls(rng, controls, 0.3);
    // Obstacles near the predicted positions, so every penalty has a slope.
    std::vector<double> steps;
    NmpcObjective(s, settings).expand(u.data(), steps);
    std::vector<Vec2> path;
    integrate_positions(s.robot.position, 1.0, steps.data(), settings.horizon, path);
    for (int j = 0; j < 8; ++j) {
      const Vec2& p = path[rng.below(path.size())];
      test::add_obstacle(s, p + rng.uniform(0.1, 0.9) * unit(rng.uniform(-kPi, kPi)),
                         rng.uniform(0.1, 0.4));
    }
    for (int j = 0; j < 10; ++j) test::add_obstacle(s, Vec2(rng.uniform(0, 10), rng.uniform(0, 10)));

    const NmpcObjective objective(s, settings);
    ASSERT_EQ(objective.size(), static_cast<int>(u.size()));
    std::vector<double> analytic(u.size());
    const double f = objective(u.data(), analytic.data());
    EXPECT_EQ(f, objective(u.data(), nullptr));

    std::vector<double> numeric(u.size());
    std::vector<double> x = u;
    const double h = 1e-6;
    for (std::size_t i = 0; i < u.size(); ++i) {
      x[i] = u[i] + h;
      const double fp = objective(x.data(), nullptr);
      x[i] = u[i] - h;
      const double fm = objective(x.data(), nullptr);
      x[i] = u[i];
      numeric[i] = (fp - fm) / (2 * h);
    }
    std::vector<double> diff(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) diff[i] = analytic[i] - numeric[i];
    ASSERT_GT(norm(numeric), 1e-3) << "trial " << trial << ": a flat problem tests nothing";
    EXPECT_LT(norm(diff) / norm(numeric), 1e-5) << "trial " << trial;

    // The hard clearance constraints' Jacobian, the same way.
    const int m = objective.constraint_count();
    if (settings.constraint_steps > 0) {
      EXPECT_GT(m, 0) << "trial " << trial << ": obstacles sit next to the path";
    }
    if (m > 0) {
      std::vector<double> jac(static_cast<std::size_t>(m) * u.size()), c(m), cp(m), cm(m);
      objective.constraints(u.data(), c.data(), jac.data());
      double err = 0.0, scale = 0.0;
      for (std::size_t i = 0; i < u.size(); ++i) {
        x[i] = u[i] + h;
        objective.constraints(x.data(), cp.data(), nullptr);
        x[i] = u[i] - h;
        objective.constraints(x.data(), cm.data(), nullptr);
        x[i] = u[i];
        for (int r = 0; r < m; ++r) {
          const double fd = (cp[r] - cm[r]) / (2 * h);
          err += std::pow(jac[r * u.size() + i] - fd, 2);
          scale += fd * fd;
        }
      }
      ASSERT_GT(scale, 0.0) << "trial " << trial;
      EXPECT_LT(std::sqrt(err / scale), 1e-5) << "trial " << trial;
    }

    // The penalties are part of what was checked: without them the cost drops.
    NmpcSettings free = settings;
    free.collision_weight = 0.0;
    EXPECT_LT(NmpcObjective(s, free)(u.data(), nullptr), f) << "trial " << trial;
  }
}

/// A rate model's problem whose acceleration limits bind between blocks
/// (0.5 m/s^2, 0.8 rad/s^2, 0.8 m/s^2 per wheel at t_s 1 s).
std::unique_ptr<ProblemSpec> rate_problem(Kinematics model) {
  auto problem = test::rate_model_problem(model);
  problem->robot_limits.max_accel = 0.5;
  problem->robot_limits.max_angular_accel = 0.8;
  problem->robot_limits.max_wheel_accel = 0.8;
  return problem;
}

/// Central differences of f (a vector of m values of x) against the analytic
/// Jacobian `jac` (row-major m x n): relative RMS error.
template <typename F>
double jacobian_error(const F& f, std::vector<double> x, const std::vector<double>& jac, int m) {
  const std::size_t n = x.size();
  std::vector<double> fp(m), fm(m);
  double err = 0.0, scale = 0.0;
  const double h = 1e-6;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i];
    x[i] = xi + h;
    f(x.data(), fp.data());
    x[i] = xi - h;
    f(x.data(), fm.data());
    x[i] = xi;
    for (int r = 0; r < m; ++r) {
      const double fd = (fp[r] - fm[r]) / (2 * h);
      err += std::pow(jac[r * n + i] - fd, 2);
      scale += fd * fd;
    }
  }
  EXPECT_GT(scale, 0.0) << "a flat function tests nothing";
  return std::sqrt(err / scale);
}

class NmpcRateModels : public ::testing::TestWithParam<Kinematics> {};

TEST_P(NmpcRateModels, AnalyticGradientsThroughTheArcsMatchFiniteDifferences) {
  const Kinematics model = GetParam();
  const auto problem = rate_problem(model);
  for (int trial = 0; trial < 30; ++trial) {
    Rng rng(derive_seed(78, to_string(model), trial));
    Snapshot s = test::random_snapshot(*problem, rng, 0);
    test::set_rate_model_robot(s, model);
    s.robot.max_speed = 0.3;
    s.robot.speed = rng.uniform(0.0, 0.25);
    s.robot.turn_rate = rng.uniform(-1.0, 1.0);
    NmpcSettings settings;
    settings.horizon = 2 + static_cast<int>(rng.below(30));
    settings.controls = static_cast<int>(rng.below(settings.horizon + 1));
    settings.gamma = rng.uniform(0.5, 1.0);
    settings.discount_penalties = trial % 2 == 0;
    settings.constraint_steps = 1 + static_cast<int>(rng.below(6));
    const NmpcRateObjective plain(s, settings);
    std::vector<double> u(static_cast<std::size_t>(plain.size()));
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = rng.uniform(plain.lower()[i], plain.upper()[i]);
    // Obstacles next to the predicted arcs, so every penalty has a slope.
    const std::vector<Vec2> path = plain.positions(u.data());
    for (int j = 0; j < 8; ++j) {
      const Vec2& p = path[rng.below(path.size())];
      test::add_obstacle(s, p + rng.uniform(0.1, 0.9) * unit(rng.uniform(-kPi, kPi)),
                         rng.uniform(0.1, 0.4));
    }
    const NmpcRateObjective objective(s, settings);
    ASSERT_EQ(objective.size(), static_cast<int>(u.size()));

    std::vector<double> grad(u.size());
    const double f = objective(u.data(), grad.data());
    EXPECT_EQ(f, objective(u.data(), nullptr));
    const auto cost = [&](const double* x, double* out) { out[0] = objective(x, nullptr); };
    EXPECT_LT(jacobian_error(cost, u, grad, 1), 1e-5) << to_string(model) << " trial " << trial;

    const int m = objective.constraint_count();
    ASSERT_GT(m, 0) << "trial " << trial << ": obstacles sit next to the path";
    std::vector<double> c(m), jac(static_cast<std::size_t>(m) * u.size());
    objective.constraints(u.data(), c.data(), jac.data());
    const auto clearances = [&](const double* x, double* out) { objective.constraints(x, out, nullptr); };
    EXPECT_LT(jacobian_error(clearances, u, jac, m), 1e-5) << to_string(model) << " trial " << trial;

    const int a = objective.rate_constraint_count();
    if (a > 0) {
      std::vector<double> r(a), rjac(static_cast<std::size_t>(a) * u.size());
      objective.rate_constraints(u.data(), r.data(), rjac.data());
      const auto rates = [&](const double* x, double* out) { objective.rate_constraints(x, out, nullptr); };
      EXPECT_LT(jacobian_error(rates, u, rjac, a), 1e-7) << to_string(model) << " trial " << trial;
    }
  }
}

TEST_P(NmpcRateModels, PredictedArcsAreTheWorldsArcs) {
  // The prediction model moves the robot as the world does (advance_on_arc):
  // p_k after k commands held one step each.
  const Kinematics model = GetParam();
  const auto problem = rate_problem(model);
  Rng rng(derive_seed(79, to_string(model)));
  Snapshot s = test::random_snapshot(*problem, rng, 0);
  NmpcSettings settings;
  settings.horizon = 12;
  settings.controls = 0;
  const NmpcRateObjective objective(s, settings);
  std::vector<double> u(static_cast<std::size_t>(objective.size()));
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = rng.uniform(objective.lower()[i], objective.upper()[i]);
  const std::vector<Vec2> path = objective.positions(u.data());
  Vec2 p = s.robot.position;
  double heading = s.robot.heading;
  for (int k = 0; k < settings.horizon; ++k) {
    const Action a = model == Kinematics::diff_drive ? Action::wheels(u[2 * k], u[2 * k + 1])
                                                     : Action::unicycle(u[2 * k], u[2 * k + 1]);
    advance_on_arc(p, heading, body_rate(a, problem->robot_limits), problem->dt);
    EXPECT_NEAR((path[k] - p).norm(), 0.0, 1e-12) << k;
  }
}

TEST_P(NmpcRateModels, PlansTheModelsCommandWithinItsWindow) {
  const Kinematics model = GetParam();
  const auto problem = rate_problem(model);
  auto nmpc = make("nmpc", {"horizon=30", "controls=10"});
  for (int i = 0; i < 10; ++i) {
    Rng rng(derive_seed(80, to_string(model), i));
    Snapshot s = test::random_snapshot(*problem, rng, 12);
    test::set_rate_model_robot(s, model);
    s.robot.speed = rng.uniform(0.0, 0.25);
    s.robot.turn_rate = rng.uniform(-1.0, 1.0);
    nmpc->reset();
    Rng plan_rng(derive_seed(80, "planner", i));
    const PlanResult r = nmpc->plan(s, plan_rng);
    EXPECT_EQ(r.action.model, model);
    const LimitCheck check = enforce_limits(r.action, s.robot, problem->robot_limits, problem->dt);
    EXPECT_FALSE(check.invalid) << check.reason;
    EXPECT_FALSE(check.clamped) << check.reason;
    EXPECT_GT(r.stats.scalars.at(plan_stat::iterations), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, NmpcRateModels,
                         ::testing::Values(Kinematics::unicycle, Kinematics::diff_drive),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(NmpcObjective, PenaltyIsHalfTheWeightAtContact) {
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  s.robot.position = Vec2(5, 5);
  test::add_obstacle(s, Vec2(5.5, 5));  // contact distance 0.5: touching after a zero move
  NmpcSettings settings;
  settings.horizon = 1;
  settings.wall_weight = 0.0;
  settings.margin = 0.0;
  settings.inflation_time = 0.0;
  const std::vector<double> u = {0.0, 0.0};
  NmpcSettings free = settings;
  free.collision_weight = 0.0;
  EXPECT_NEAR(NmpcObjective(s, settings)(u.data(), nullptr) - NmpcObjective(s, free)(u.data(), nullptr),
              settings.collision_weight / 2, 1e-12);
}

TEST(NmpcReferenceObjective, CountsCollisionsAndTheGoalBonus) {
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  s.robot.position = Vec2(5, 5);
  test::add_obstacle(s, Vec2(5.45, 5));  // within r_R + r_j = 0.5 of every point below
  const int n = 5;
  const double gamma = 0.5;
  const NmpcReferenceObjective objective(s, n, gamma, 5.0);
  const std::vector<double> still(2 * n, 0.0);
  const double d = (Vec2(5, 5) - problem->goal).norm() / problem->map.diagonal();
  const double discounted = d * (1 + 0.5 + 0.25 + 0.125 + 0.0625);
  EXPECT_NEAR(objective(still.data()), discounted + 100.0 * n, 1e-12);

  // Outside the 5 m range the obstacle is ignored.
  Snapshot far = s;
  far.obstacles[0].position = Vec2(0.5, 0.5);
  far.robot.position = Vec2(9.0, 5.0);
  const double dfar = (Vec2(9, 5) - problem->goal).norm() / problem->map.diagonal();
  EXPECT_NEAR(NmpcReferenceObjective(far, n, gamma, 5.0)(still.data()),
              dfar * (1 + 0.5 + 0.25 + 0.125 + 0.0625), 1e-12);

  // One step onto the goal: its distance, the -100 bonus, and the sum stops.
  Snapshot near = test::start_snapshot(*problem);
  near.robot.position = problem->goal - Vec2(0.2, 0.0);
  std::vector<double> onto(2 * n, 0.0);
  onto[0] = 0.2;
  EXPECT_NEAR(NmpcReferenceObjective(near, n, gamma, 5.0)(onto.data()), -100.0, 1e-12);
}

TEST(NmpcReferenceObjective, PerAxisBoundsFollowTheGoalDirection) {
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);  // goal up and to the right
  const NmpcReferenceObjective up_right(s, 3, 0.99, 5.0);
  std::vector<double> lo, hi;
  up_right.bounds(s, lo, hi);
  ASSERT_EQ(lo.size(), 6u);
  const double c = std::sqrt(0.5);
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(lo[i], -0.1 * c);
    EXPECT_DOUBLE_EQ(hi[i], 0.3 * c);
  }
  s.robot.position = Vec2(9.5, 9.0);  // goal to the left, dy = 0 counts as "not above"
  const NmpcReferenceObjective left(s, 3, 0.99, 5.0);
  left.bounds(s, lo, hi);
  EXPECT_DOUBLE_EQ(lo[0], -0.3 * c);
  EXPECT_DOUBLE_EQ(hi[0], 0.1 * c);
  EXPECT_DOUBLE_EQ(lo[1], -0.3 * c);
  EXPECT_DOUBLE_EQ(hi[1], 0.1 * c);
}

TEST(NmpcObjective, MoveBlockingKeepsTheNearStepsFine) {
  const auto problem = test::paper_problem();
  const Snapshot s = test::start_snapshot(*problem);
  NmpcSettings settings;  // N 70, K 20: 10 single steps, then 10 blocks of 6
  const NmpcObjective objective(s, settings);
  EXPECT_EQ(objective.size(), 40);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(objective.block_of(k), k);
  for (int k = 10; k < 70; ++k) EXPECT_EQ(objective.block_of(k), 10 + (k - 10) / 6) << k;
  // contract(expand(U)) = U, and a blocked plan costs what its expansion costs.
  Rng rng(4);
  const std::vector<double> U = random_controls(rng, 20, 0.3);
  std::vector<double> u;
  objective.expand(U.data(), u);
  ASSERT_EQ(u.size(), 140u);
  const std::vector<double> back = objective.contract(u);
  for (std::size_t i = 0; i < U.size(); ++i) EXPECT_NEAR(back[i], U[i], 1e-15);
  NmpcSettings plain = settings;
  plain.controls = 0;
  EXPECT_NEAR(NmpcObjective(s, plain)(u.data(), nullptr), objective(U.data(), nullptr), 1e-12);
}

TEST(ControlToAction, SpeedAndHeadingWithinTheTurnWindow) {
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  s.robot.heading = 0.0;
  const Action ahead = control_to_action(s, Vec2(0.0, 0.2));
  EXPECT_NEAR(ahead.speed, 0.2, 1e-12);
  EXPECT_NEAR(ahead.heading, kPi / 2, 1e-12);
  // Straight behind: heading clamped to the window edge, no speed along it.
  const Action behind = control_to_action(s, Vec2(-0.3, 0.0));
  EXPECT_NEAR(std::abs(behind.heading), 1.9, 1e-12);
  EXPECT_NEAR(behind.speed, 0.3 * std::max(0.0, std::cos(kPi - 1.9)), 1e-12);
  EXPECT_EQ(control_to_action(s, Vec2(0.0, 0.0)).speed, 0.0);
  EXPECT_NEAR(control_to_action(s, Vec2(1.0, 0.0)).speed, s.robot.max_speed, 1e-12);
}

class NmpcBothFormulations : public ::testing::TestWithParam<const char*> {
 protected:
  std::unique_ptr<Planner> planner() const {
    // A shorter horizon and budget for the global solver keep the suite quick.
    if (std::string(GetParam()) == "nmpc_reference")
      return make("nmpc_reference", {"horizon=30", "max_evaluations=1500"});
    return make(GetParam());
  }
};

TEST_P(NmpcBothFormulations, ValidActionOnRandomSnapshots) {
  const auto problem = test::paper_problem();
  Rng rng(13);
  auto nmpc = planner();
  for (int i = 0; i < 30; ++i) {
    const Snapshot s = test::random_snapshot(*problem, rng, static_cast<int>(rng.below(41)));
    nmpc->reset();
    Rng plan_rng(derive_seed(13, "planner", i));
    const PlanResult r = nmpc->plan(s, plan_rng);
    test::expect_valid_action(s, r.action);
    EXPECT_GE(r.action.speed, 0.0);
    for (const StatKey key : {plan_stat::iterations, plan_stat::final_cost, plan_stat::converged,
                              plan_stat::solve_time})
      ASSERT_TRUE(r.stats.scalars.contains(key)) << key.name;
    EXPECT_GT(r.stats.scalars.at(plan_stat::iterations), 0.0);
    EXPECT_TRUE(std::isfinite(r.stats.scalars.at(plan_stat::final_cost)));
  }
}

TEST_P(NmpcBothFormulations, ValidActionOnDegenerateSnapshots) {
  auto nmpc = planner();
  test::expect_valid_on_degenerate_snapshots(*nmpc);
}

TEST_P(NmpcBothFormulations, SameSnapshotAndSeedGiveSameAction) {
  // reset() forgets the warm start: the reset planner starts cold.
  test::expect_same_action_for_same_seed([this] { return planner(); }, 5, 8, [](const PlanResult& r) {
    if (r.stats.scalars.contains(plan_stat::warm_start)) {
      EXPECT_EQ(r.stats.scalars.at(plan_stat::warm_start), 0.0);
    }
  });
}

INSTANTIATE_TEST_SUITE_P(Formulations, NmpcBothFormulations,
                         ::testing::Values("nmpc", "nmpc_reference"));

TEST(NmpcReference, SeededSolvesAgreeAcrossThreads) {
  // NLopt's stochastic algorithms use its own RNG; the planner seeds it per
  // call. Two threads solving at once must get what one thread gets alone.
  const auto problem = test::paper_problem();
  Rng world(31);
  std::vector<Snapshot> snapshots;
  for (int i = 0; i < 4; ++i) snapshots.push_back(test::random_snapshot(*problem, world, 40));
  for (const char* algorithm : {"crs2", "isres"}) {
    const std::vector<std::string> params = {"horizon=30", "max_evaluations=2000",
                                             std::string("algorithm=") + algorithm};
    const auto solve_all = [&](std::vector<Action>& out) {
      auto planner = make("nmpc_reference", params);
      out.clear();
      for (std::size_t i = 0; i < snapshots.size(); ++i) {
        Rng rng(derive_seed(31, "planner", i));
        out.push_back(planner->plan(snapshots[i], rng).action);
      }
    };
    std::vector<Action> alone, first, second;
    solve_all(alone);
    std::thread t1([&] { solve_all(first); });
    std::thread t2([&] { solve_all(second); });
    t1.join();
    t2.join();
    for (std::size_t i = 0; i < alone.size(); ++i) {
      EXPECT_EQ(alone[i].speed, first[i].speed) << algorithm << " " << i;
      EXPECT_EQ(alone[i].heading, first[i].heading) << algorithm << " " << i;
      EXPECT_EQ(alone[i].speed, second[i].speed) << algorithm << " " << i;
      EXPECT_EQ(alone[i].heading, second[i].heading) << algorithm << " " << i;
    }
    // Different seeds explore differently: the seed reaches the solver.
    auto planner = make("nmpc_reference", params);
    int differ = 0;
    for (std::size_t i = 0; i < snapshots.size(); ++i) {
      Rng rng(derive_seed(32, "planner", i));
      const Action a = planner->plan(snapshots[i], rng).action;
      differ += a.speed != alone[i].speed || a.heading != alone[i].heading;
    }
    EXPECT_GT(differ, 0) << algorithm;
  }
}

TEST(Nmpc, HeadsForTheGoalInTheOpen) {
  const auto problem = test::paper_problem();
  Snapshot s = test::start_snapshot(*problem);
  s.robot.heading = kPi / 4;
  Rng rng(1);
  const PlanResult r = make("nmpc")->plan(s, rng);
  EXPECT_NEAR(r.action.speed, s.robot.max_speed, 1e-3);
  EXPECT_NEAR(r.action.heading, kPi / 4, 0.05);
}

}  // namespace
}  // namespace vomcts

// ------------------------------------------------------------ whole episodes

namespace vomcts {
namespace {

TEST(NmpcEpisode, ReachesTheGoalNearlyAsFastAsTheStraightLine) {
  const Scenario empty = parse_scenario(test::kEmptyMap, "empty.yaml");
  const int straight = test::straight_line_steps(empty);  // 37 for the paper's start and goal
  const EpisodeRecord r = test::run_planner(test::kEmptyMap, "nmpc", 1);
  ASSERT_EQ(r.summary.outcome, Outcome::success) << to_string(r.summary.outcome);
  EXPECT_LE(r.summary.steps, static_cast<int>(std::floor(1.1 * straight)))
      << "straight line: " << straight << " steps";
}

TEST(NmpcEpisode, GoesRoundAStaticObstacleOnTheStraightLine) {
  const std::string yaml = std::string(test::kEmptyMap) +
                           "obstacles: [{position: [5, 5], radius: 0.2, max_speed: 0, behaviour: static}]\n";
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const EpisodeRecord r = test::run_planner(yaml, "nmpc", seed);
    EXPECT_EQ(r.summary.outcome, Outcome::success) << "seed " << seed << ": " << to_string(r.summary.outcome);
    EXPECT_EQ(r.summary.contacts, 0) << "seed " << seed;
    EXPECT_GT(r.summary.min_clearance, 0.0) << "seed " << seed;
    // Round it, not through it: some step passes the obstacle off the line.
    double off_line = 0.0;
    for (const StepRecord& st : r.steps)
      off_line = std::max(off_line, std::abs(st.robot.position.x() - st.robot.position.y()) / std::sqrt(2.0));
    EXPECT_GT(off_line, 0.45) << "seed " << seed;
  }
}

}  // namespace
}  // namespace vomcts

namespace vomcts {
namespace {

TEST(NmpcEpisode, NeverHitsAWallOfStaticObstacles) {
  // Hard clearance constraints on the first steps, and the executed step
  // checked against them: static obstacles are never touched (the robot may
  // stop in front of the wall: a local minimum).
  const auto summaries = test::run_seeds(test::static_wall_yaml, "nmpc", 1, 10);
  int successes = 0;
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    EXPECT_FALSE(summaries[i].any_collision) << "seed " << i + 1 << ": " << to_string(summaries[i].outcome);
    successes += summaries[i].outcome == Outcome::success;
  }
  RecordProperty("successes", successes);
}

}  // namespace
}  // namespace vomcts
