#include "planners/nmpc.hpp"
#include "planners/stat_keys.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <nlopt.hpp>
#include <string>

namespace vomcts {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// m; the goal-distance term is sqrt(|e|^2 + eps^2) - eps (see NmpcObjective).
constexpr double kGoalSmoothing = 0.01;
/// How much more a wall's violation counts than an obstacle's (see violation()).
constexpr double kWallViolationWeight = 1000.0;
/// The reference's constants (§6).
constexpr double kReferenceGoalBonus = -100.0;
constexpr double kReferenceCollisionCost = 100.0;

/// Logistic s(x) = 1 / (1 + e^x) without overflow; ds/dx = -s (1 - s).
double logistic(double x) {
  if (x > 0.0) {
    const double e = std::exp(-x);
    return e / (1.0 + e);
  }
  return 1.0 / (1.0 + std::exp(x));
}

/// Scales every u_k down to |u_k| <= v_max.
void limit_speeds(std::vector<double>& u, double v_max) {
  for (std::size_t k = 0; k + 1 < u.size(); k += 2) {
    const double n = std::hypot(u[k], u[k + 1]);
    if (n > v_max) {
      u[k] *= v_max / n;
      u[k + 1] *= v_max / n;
    }
  }
}

bool converged(nlopt::result r) {
  return r == nlopt::SUCCESS || r == nlopt::STOPVAL_REACHED || r == nlopt::FTOL_REACHED ||
         r == nlopt::XTOL_REACHED;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Largest |u_k|^2 - v_max^2 over the controls, 0 when all are within the limit.
double speed_violation(const double* u, int n, double v_max) {
  double worst = 0.0;
  for (int k = 0; k + 1 < n; k += 2) worst = std::max(worst, u[k] * u[k] + u[k + 1] * u[k + 1] - v_max * v_max);
  return worst;
}

/// Constraint violations up to this count as satisfied (m^2 or (m/s)^2).
constexpr double kFeasible = 1e-8;

/// (cost f, violation v) ordering: feasible points by cost, then the least violating.
bool better(double f, double v, double best_f, double best_v) {
  if (v <= kFeasible) return best_v > kFeasible || f < best_f;
  return best_v > kFeasible && v < best_v;
}

/// The best point the solver evaluated: the cheapest feasible one, or the
/// least infeasible (SLSQP may stop on an error or at an infeasible iterate).
struct BestPoint {
  std::vector<double> x;
  double f = kInfinity;
  double violation = kInfinity;
  int evaluations = 0;
  void offer(const double* u, int n, double value, double v) {
    ++evaluations;
    if (!better(value, v, f, violation)) return;
    f = value;
    violation = v;
    x.assign(u, u + n);
  }
};

/// The straight line to the goal at full speed, parking on it, plus seeded
/// noise of amplitude `noise` (m/s) per component.
std::vector<double> straight_line_controls(const Snapshot& s, int horizon, double noise, Rng& rng) {
  std::vector<double> u(2 * static_cast<std::size_t>(horizon), 0.0);
  const double dt = s.spec().dt;
  const Vec2 to_goal = s.spec().goal - s.robot.position;
  double remaining = to_goal.norm();
  const Vec2 dir = remaining > 0.0 ? Vec2(to_goal / remaining) : Vec2(unit(s.robot.heading));
  for (int k = 0; k < horizon; ++k) {
    const double step = std::min(s.robot.max_speed * dt, remaining);
    remaining -= step;
    const Vec2 uk = dir * (step / dt);
    u[2 * k] = uk.x() + noise * rng.uniform(-1.0, 1.0);
    u[2 * k + 1] = uk.y() + noise * rng.uniform(-1.0, 1.0);
  }
  limit_speeds(u, s.robot.max_speed);
  return u;
}

/// Runs `opt` from x, then turns the best feasible point it evaluated into
/// the action and the per-step statistics. When no evaluated point was
/// feasible, x (limited to v_max) serves, priced by `cost`.
template <typename Cost, typename ToAction>
PlanResult solve_and_act(nlopt::opt& opt, std::vector<double> x, BestPoint& best, const Cost& cost,
                         const ToAction& to_action, double v_max,
                         std::chrono::steady_clock::time_point t0) {
  bool done = false;
  try {
    double f = 0.0;
    done = converged(opt.optimize(x, f));
  } catch (const std::exception&) {
    done = false;  // roundoff or a solver failure: the best point seen still serves
  }
  if (best.x.empty()) {  // not a single evaluation (a zero budget or an immediate failure)
    limit_speeds(x, v_max);
    best.x = x;
    best.f = cost(x.data());
  }
  PlanResult r;
  r.action = to_action(best.x);
  auto& sc = r.stats.scalars;
  sc.set(plan_stat::iterations, best.evaluations);
  sc.set(plan_stat::final_cost, best.f);
  sc.set(plan_stat::converged, done ? 1.0 : 0.0);
  sc.set(plan_stat::violation, std::isfinite(best.violation) ? best.violation : 0.0);
  sc.set(plan_stat::solve_time, seconds_since(t0));
  return r;
}

// ---------------------------------------------------------------- nmpc (SLSQP)

struct SlsqpContext {
  const NmpcObjective* objective = nullptr;
  double v_max = 0.0;
  BestPoint best;
};

double slsqp_objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<SlsqpContext*>(data);
  const double f = (*c->objective)(x, grad);
  const int size = static_cast<int>(n);
  c->best.offer(x, size, f,
                std::max(speed_violation(x, size, c->v_max), c->objective->violation(x)));
  return f;
}

void clearance_constraints(unsigned, double* result, unsigned, const double* x, double* grad,
                           void* data) {
  static_cast<SlsqpContext*>(data)->objective->constraints(x, result, grad);
}

/// c_k(u) = |u_k|^2 - v_max^2 <= 0, k = 0..N-1; grad is row-major m x n.
void speed_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data) {
  const double v2 = static_cast<SlsqpContext*>(data)->v_max * static_cast<SlsqpContext*>(data)->v_max;
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (unsigned k = 0; k < m; ++k) {
    const double ux = x[2 * k];
    const double uy = x[2 * k + 1];
    result[k] = ux * ux + uy * uy - v2;
    if (grad) {
      grad[k * n + 2 * k] = 2.0 * ux;
      grad[k * n + 2 * k + 1] = 2.0 * uy;
    }
  }
}

struct RateContext {
  const NmpcRateObjective* objective = nullptr;
  BestPoint best;
};

double rate_objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<RateContext*>(data);
  const double f = (*c->objective)(x, grad);
  c->best.offer(x, static_cast<int>(n), f, c->objective->violation(x));
  return f;
}

void rate_clearance_constraints(unsigned, double* result, unsigned, const double* x, double* grad,
                                void* data) {
  static_cast<RateContext*>(data)->objective->constraints(x, result, grad);
}

void rate_limit_constraints(unsigned, double* result, unsigned, const double* x, double* grad,
                            void* data) {
  static_cast<RateContext*>(data)->objective->rate_constraints(x, result, grad);
}

/// The executed step is not u_0 when u_0 points outside the turning window
/// (control_to_action clamps the heading): that step was never checked. Slow
/// it down until it violates the first step's constraints no more than the
/// planned one did (or as little as possible). Returns whether it slowed.
bool shield(const Snapshot& s, const NmpcObjective& objective, const Vec2& u0, Action& a) {
  const double dt = s.spec().dt;
  const auto after = [&](double speed) -> Vec2 { return s.robot.position + speed * dt * unit(a.heading); };
  // What the plan accepted for its own first step.
  const double allowed = std::max(kFeasible, objective.first_step_violation(s.robot.position + dt * u0));
  if (objective.first_step_violation(after(a.speed)) <= allowed) return false;
  const double full = a.speed;
  double best_speed = 0.0, best_v = kInfinity;
  for (const double f : {0.75, 0.5, 0.25, 0.0}) {
    const double v = objective.first_step_violation(after(full * f));
    if (v <= allowed) {
      best_speed = full * f;
      break;
    }
    if (v < best_v) {
      best_v = v;
      best_speed = full * f;
    }
  }
  a.speed = best_speed;
  return true;
}

/// The previous plan (variables U of `objective`'s blocks) shifted by one
/// step, its last control repeated: the warm start.
template <typename Objective>
std::vector<double> shifted_by_one_step(const Objective& objective, const std::vector<double>& previous) {
  std::vector<double> steps;
  objective.expand(previous.data(), steps);
  steps.erase(steps.begin(), steps.begin() + 2);
  steps.push_back(steps[steps.size() - 2]);
  steps.push_back(steps[steps.size() - 2]);
  return objective.contract(steps);
}

/// Evaluates every start through `evaluate` (which offers it to `best`: each
/// start is a candidate answer too, SLSQP may only make it worse) and returns
/// the kind of the best one: 0 the first, 2 the last, 1 one between (the warm start).
template <typename Evaluate>
int choose_start(const std::vector<std::vector<double>>& starts, const BestPoint& best,
                 const Evaluate& evaluate, std::size_t& chosen) {
  chosen = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const double before = best.f;
    const double before_v = best.violation;
    evaluate(starts[i]);
    if (better(best.f, best.violation, before, before_v)) chosen = i;
  }
  return chosen == 0 ? 0 : (chosen + 1 == starts.size() ? 2 : 1);
}

class NmpcPlanner final : public Planner {
 public:
  explicit NmpcPlanner(const NmpcSettings& settings) : settings_(settings) {}
  const std::string& name() const override { return name_; }
  void reset() override { previous_.clear(); }
  bool supports(Kinematics) const override { return true; }

  PlanResult plan(const Snapshot& s, Rng& rng) override {
    if (s.spec().robot_limits.model != Kinematics::heading_jump) return plan_rates(s);
    const auto t0 = std::chrono::steady_clock::now();
    const NmpcObjective objective(s, settings_);
    const int n = objective.size();
    const double v_max = s.robot.max_speed;

    // Start from the cheapest of: the previous solution shifted by one step
    // (its last control repeated), the straight line to the goal, and
    // standing still. Feasibility first: standing still is often the only
    // start that clears the hard constraints, and SLSQP keeps close to a
    // feasible start; a stale plan must not trap the solver either.
    std::vector<std::vector<double>> starts;
    starts.push_back(objective.contract(
        straight_line_controls(s, settings_.horizon, settings_.cold_start_noise, rng)));
    if (static_cast<int>(previous_.size()) == n) {
      starts.push_back(shifted_by_one_step(objective, previous_));
      limit_speeds(starts.back(), v_max);
    }
    starts.emplace_back(n, 0.0);
    SlsqpContext ctx;
    ctx.objective = &objective;
    ctx.v_max = v_max;
    std::size_t chosen = 0;
    const int start_kind = choose_start(starts, ctx.best, [&](const std::vector<double>& x) {
      slsqp_objective(static_cast<unsigned>(n), x.data(), nullptr, &ctx);
    }, chosen);
    std::vector<double> x = starts[chosen];

    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, -v_max));
    opt.set_upper_bounds(std::vector<double>(n, v_max));
    opt.set_min_objective(slsqp_objective, &ctx);
    opt.add_inequality_mconstraint(speed_constraints, &ctx, std::vector<double>(n / 2, 1e-10));
    if (objective.constraint_count() > 0)
      opt.add_inequality_mconstraint(clearance_constraints, &ctx,
                                     std::vector<double>(objective.constraint_count(), 1e-10));
    opt.set_maxeval(settings_.max_evaluations);
    if (settings_.time_budget > 0.0) opt.set_maxtime(settings_.time_budget);
    opt.set_ftol_rel(settings_.tolerance);
    PlanResult r = solve_and_act(
        opt, std::move(x), ctx.best, [&](const double* u) { return objective(u, nullptr); },
        [&](const std::vector<double>& u) { return control_to_action(s, {u[0], u[1]}); }, v_max, t0);
    previous_ = ctx.best.x;
    const bool shielded = shield(s, objective, Vec2(previous_[0], previous_[1]), r.action);
    r.stats.scalars.set(plan_stat::shielded, shielded ? 1.0 : 0.0);
    r.stats.scalars.set(plan_stat::warm_start, start_kind == 1 ? 1.0 : 0.0);
    r.stats.scalars.set(plan_stat::start, start_kind);  // 0 straight line, 1 warm, 2 standing still
    return r;
  }

  /// The rate models (unicycle, diff_drive): the same solve over the model's
  /// own commands, NmpcRateObjective. Starts: steering for the goal, the
  /// previous plan shifted, braking; no shield is needed, since the first
  /// block's bounds are the window the world enforces.
  PlanResult plan_rates(const Snapshot& s) {
    const auto t0 = std::chrono::steady_clock::now();
    const NmpcRateObjective objective(s, settings_);
    const int n = objective.size();
    const auto clamp_to_bounds = [&](std::vector<double>& x) {
      for (int i = 0; i < n; ++i) x[i] = std::clamp(x[i], objective.lower()[i], objective.upper()[i]);
    };
    std::vector<std::vector<double>> starts;
    starts.push_back(objective.contract(objective.steer_to_goal()));
    if (static_cast<int>(previous_.size()) == n) starts.push_back(shifted_by_one_step(objective, previous_));
    starts.push_back(objective.contract(objective.braking()));
    for (std::vector<double>& x : starts) clamp_to_bounds(x);

    RateContext ctx;
    ctx.objective = &objective;
    std::size_t chosen = 0;
    const int start_kind = choose_start(starts, ctx.best, [&](const std::vector<double>& x) {
      rate_objective(static_cast<unsigned>(n), x.data(), nullptr, &ctx);
    }, chosen);

    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
    opt.set_lower_bounds(objective.lower());
    opt.set_upper_bounds(objective.upper());
    opt.set_min_objective(rate_objective, &ctx);
    if (objective.rate_constraint_count() > 0)
      opt.add_inequality_mconstraint(rate_limit_constraints, &ctx,
                                     std::vector<double>(objective.rate_constraint_count(), 1e-10));
    if (objective.constraint_count() > 0)
      opt.add_inequality_mconstraint(rate_clearance_constraints, &ctx,
                                     std::vector<double>(objective.constraint_count(), 1e-10));
    opt.set_maxeval(settings_.max_evaluations);
    if (settings_.time_budget > 0.0) opt.set_maxtime(settings_.time_budget);
    opt.set_ftol_rel(settings_.tolerance);
    PlanResult r = solve_and_act(
        opt, starts[chosen], ctx.best, [&](const double* u) { return objective(u, nullptr); },
        [&](const std::vector<double>& u) {
          // Within the bounds to rounding; the world's clamp settles the last bit.
          return enforce_limits(objective.first_action(u.data()), s.robot, s.spec().robot_limits,
                                s.spec().dt)
              .executed;
        },
        kInfinity, t0);
    previous_ = ctx.best.x;
    r.stats.scalars.set(plan_stat::warm_start, start_kind == 1 ? 1.0 : 0.0);
    r.stats.scalars.set(plan_stat::start, start_kind);  // 0 steering for the goal, 1 warm, 2 braking
    return r;
  }

 private:
  std::string name_ = "nmpc";
  NmpcSettings settings_;
  std::vector<double> previous_;  ///< last step's solution, 2K values; empty after reset()
};

// ------------------------------------------------------ nmpc_reference (global)

enum class GlobalAlgorithm { crs2, direct_l, isres };

struct ReferenceSettings {
  int horizon = 70;
  double gamma = 0.99;
  double range = 5.0;
  GlobalAlgorithm algorithm = GlobalAlgorithm::crs2;
  int max_evaluations = 0;  ///< 0: 100 N, what 50 dual-annealing iterations spend
  double time_budget = 0.0;
};

nlopt::algorithm to_nlopt(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::crs2: return nlopt::GN_CRS2_LM;
    case GlobalAlgorithm::direct_l: return nlopt::GN_DIRECT_L;
    case GlobalAlgorithm::isres: return nlopt::GN_ISRES;
  }
  return nlopt::GN_CRS2_LM;
}

struct GlobalContext {
  const NmpcReferenceObjective* objective = nullptr;
  BestPoint best;
};

double global_objective(unsigned n, const double* x, double*, void* data) {
  auto* c = static_cast<GlobalContext*>(data);
  const double f = (*c->objective)(x);
  c->best.offer(x, static_cast<int>(n), f, 0.0);  // the per-axis bounds are all its constraints
  return f;
}

class NmpcReferencePlanner final : public Planner {
 public:
  explicit NmpcReferencePlanner(const ReferenceSettings& settings) : settings_(settings) {}
  const std::string& name() const override { return name_; }

  PlanResult plan(const Snapshot& s, Rng& rng) override {
    const auto t0 = std::chrono::steady_clock::now();
    const NmpcReferenceObjective objective(s, settings_.horizon, settings_.gamma, settings_.range);
    const int n = objective.size();
    std::vector<double> lower, upper;
    objective.bounds(s, lower, upper);
    // The reference's initial guess: uniform inside the bounds.
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = rng.uniform(lower[i], upper[i]);

    GlobalContext ctx;
    ctx.objective = &objective;
    nlopt::opt opt(to_nlopt(settings_.algorithm), static_cast<unsigned>(n));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(global_objective, &ctx);
    opt.set_maxeval(settings_.max_evaluations > 0 ? settings_.max_evaluations
                                                  : 100 * settings_.horizon);
    if (settings_.time_budget > 0.0) opt.set_maxtime(settings_.time_budget);
    // NLopt's stochastic algorithms draw from its own Mersenne Twister, whose
    // state NLopt keeps in thread-local storage (so does the 2.7.1 we link;
    // the concurrency test checks it): seeding it here, on the calling thread,
    // from this step's Rng makes the solve a function of (snapshot, seed) even
    // with episodes on several threads, and needs no lock.
    nlopt::srand(rng.next_u64());
    return solve_and_act(
        opt, std::move(x), ctx.best, [&](const double* u) { return objective(u); },
        [&](const std::vector<double>& u) { return control_to_action(s, {u[0], u[1]}); }, kInfinity,
        t0);
  }

 private:
  std::string name_ = "nmpc_reference";
  ReferenceSettings settings_;
};

/// The parameters both formulations have, with the same defaults.
std::vector<ParamSpec> shared_param_specs() {
  const NmpcSettings d;
  return {
      ParamSpec::integer("horizon", d.horizon, 1, 1000, "N, steps of t_s (the paper tuned 70)"),
      ParamSpec::real("gamma", d.gamma, 0.0, 1.0,
                      "discount of the goal-distance term per step (the reference's 0.99)"),
      ParamSpec::real("range", d.range, 0.0, 1e3,
                      "m; only obstacles nearer than this to the robot count (0: all)"),
      ParamSpec::real("time_budget", d.time_budget, 0.0, 1e4,
                      "s per step, 0 = off; a wall-clock limit breaks bit-for-bit replay"),
  };
}

std::vector<ParamSpec> nmpc_param_specs() {
  const NmpcSettings d;
  std::vector<ParamSpec> specs = shared_param_specs();
  specs.insert(specs.end(), {
      ParamSpec::integer("controls", d.controls, 0, 1000,
                         "K free controls, the later ones held over blocks of steps; 0 = N"),
      ParamSpec::real("collision_weight", d.collision_weight, 0.0, 1e6,
                      "Qc of the obstacle penalty Qc/(1+exp(kappa (d - r_R - r_j - margin)))"),
      ParamSpec::real("wall_weight", d.wall_weight, 0.0, 1e6,
                      "Qc of the wall penalty, same form with the distance to the segment"),
      ParamSpec::real("kappa", d.kappa, 0.0, 1e3, "1/m, steepness of the penalties (atb033: 4)"),
      ParamSpec::real("margin", d.margin, 0.0, 10.0, "m added to every contact distance"),
      ParamSpec::real("inflation_time", d.inflation_time, 0.0, 1e3,
                      "s; at step k an obstacle's contact distance grows by v_max,j min(k t_s, this)"),
      ParamSpec::integer("constraint_steps", d.constraint_steps, 0, 1000,
                         "first steps whose clearance to obstacles and walls is a hard constraint"),
      ParamSpec::boolean("discount_penalties", d.discount_penalties,
                         "discount the penalties by gamma^k too"),
      ParamSpec::integer("max_evaluations", d.max_evaluations, 1, 1000000,
                         "objective evaluations per step: the default, reproducible limit"),
      ParamSpec::real("tolerance", d.tolerance, 0.0, 1.0,
                      "relative cost change that stops SLSQP"),
      ParamSpec::real("cold_start_noise", d.cold_start_noise, 0.0, 1.0,
                      "m/s of seeded noise on the straight-line start (breaks symmetry)"),
  });
  return specs;
}

std::vector<ParamSpec> nmpc_reference_param_specs() {
  const ReferenceSettings d;
  std::vector<ParamSpec> specs = shared_param_specs();
  specs.insert(specs.end(), {
      ParamSpec::choice("algorithm", "crs2", {"crs2", "direct_l", "isres"},
                        "NLopt global algorithm: GN_CRS2_LM, GN_DIRECT_L (no randomness), GN_ISRES"),
      ParamSpec::integer("max_evaluations", d.max_evaluations, 0, 100000000,
                         "objective evaluations per step; 0 = 100 N (50 dual-annealing iterations)"),
  });
  return specs;
}

ReferenceSettings reference_settings_from(const Params& p) {
  ReferenceSettings s;
  s.horizon = static_cast<int>(p.integer("horizon"));
  s.gamma = p.real("gamma");
  s.range = p.real("range");
  const std::string& a = p.text("algorithm");
  s.algorithm = a == "direct_l" ? GlobalAlgorithm::direct_l
                : a == "isres"  ? GlobalAlgorithm::isres
                                : GlobalAlgorithm::crs2;
  s.max_evaluations = static_cast<int>(p.integer("max_evaluations"));
  s.time_budget = p.real("time_budget");
  return s;
}

}  // namespace

// ------------------------------------------------------------------ shared

std::vector<NmpcDisc> nmpc_discs(const Snapshot& s, double range, double margin) {
  std::vector<NmpcDisc> discs;
  for (const ObstacleView& o : s.obstacles) {
    if (!within_obstacle_range(s.robot.position, o.position, range)) continue;
    discs.push_back({o.position, s.robot.radius + o.radius + margin, o.max_speed});
  }
  return discs;
}

void integrate_positions(const Vec2& p0, double dt, const double* u, int n, std::vector<Vec2>& out) {
  out.resize(static_cast<std::size_t>(n));
  Vec2 p = p0;
  for (int k = 0; k < n; ++k) {
    p += dt * Vec2(u[2 * k], u[2 * k + 1]);
    out[k] = p;
  }
}

Action control_to_action(const Snapshot& s, const Vec2& u0) {
  const double speed = std::min(u0.norm(), s.robot.max_speed);
  if (speed <= 1e-12) return {0.0, s.robot.heading};
  const double wanted = angle_diff(std::atan2(u0.y(), u0.x()), s.robot.heading);
  const double turn = std::clamp(wanted, -s.max_turn(), s.max_turn());
  return {speed * std::max(0.0, std::cos(wanted - turn)), wrap_angle(s.robot.heading + turn)};
}

// ---------------------------------------------------------------- NmpcTerms

NmpcTerms::NmpcTerms(const Snapshot& s, const NmpcSettings& settings)
    : horizon_(settings.horizon),
      controls_(settings.controls > 0 ? std::min(settings.controls, settings.horizon)
                                      : settings.horizon),
      dt_(s.spec().dt),
      goal_(s.spec().goal),
      inv_distance_scale_(1.0 / s.spec().distance_scale()),
      discount_penalties_(settings.discount_penalties),
      collision_weight_(settings.collision_weight),
      wall_weight_(settings.wall_weight),
      kappa_(settings.kappa),
      wall_contact_(s.robot.radius + settings.margin),
      inflation_time_(settings.inflation_time),
      discs_(nmpc_discs(s, settings.range, settings.margin)),
      walls_(s.spec().walls) {
  block_.resize(static_cast<std::size_t>(horizon_));
  const int fine = controls_ == horizon_ ? horizon_ : controls_ / 2;
  const int coarse = controls_ - fine;
  const int rest = horizon_ - fine;
  for (int k = 0; k < horizon_; ++k)
    block_[k] = k < fine ? k : fine + static_cast<int>((static_cast<long>(k - fine) * coarse) / rest);

  // Only what the robot can reach by step k can be violated there.
  const Vec2 start = s.robot.position;
  // The paper's robot never reverses under NMPC (control_to_action); a rate
  // model may, as fast as its limits let it.
  const double top_speed = s.spec().robot_limits.model == Kinematics::heading_jump
                               ? s.robot.max_speed
                               : std::max(s.robot.max_speed, -s.robot.min_speed);
  const int hard = std::min(settings.constraint_steps, horizon_);
  for (int k = 0; k < hard; ++k) {
    const double reach = top_speed * (k + 1) * dt_;
    const double walked = std::min((k + 1) * dt_, inflation_time_);
    for (std::size_t j = 0; j < discs_.size(); ++j) {
      const double contact = discs_[j].radius + discs_[j].max_speed * walked;
      if ((discs_[j].center - start).norm() - reach < contact)
        constraints_.push_back({k, static_cast<int>(j), false, contact});
    }
    for (std::size_t w = 0; w < walls_.size(); ++w)
      if (distance_to_segment(walls_[w], start) - reach < wall_contact_)
        constraints_.push_back({k, static_cast<int>(w), true, wall_contact_});
  }
}

Vec2 NmpcTerms::nearest(const Clearance& c, const Vec2& p) const {
  return c.wall ? closest_point(walls_[c.index], p) : discs_[c.index].center;
}

double NmpcTerms::constraint(int i, const Vec2& p, Vec2* dc_dp) const {
  const Clearance& c = constraints_[i];
  const Vec2 off = p - nearest(c, p);
  // d|p - q|^2/dp = 2 (p - q), also for a segment's moving closest point.
  if (dc_dp) *dc_dp = -2.0 * off;
  return c.contact * c.contact - off.squaredNorm();
}

double NmpcTerms::weighted_violation(int i, double c) const {
  // A wall is where it is; an obstacle's grown disc is where it might be. When
  // nothing clears everything, the least violating plan must not buy room
  // from a possible obstacle by driving into a wall.
  return constraints_[i].wall ? kWallViolationWeight * c : c;
}

double NmpcTerms::first_step_violation(const Vec2& p1) const {
  double worst = 0.0;
  for (int i = 0; i < constraint_count(); ++i) {
    if (constraints_[i].step != 0) continue;
    worst = std::max(worst, weighted_violation(i, constraint(i, p1, nullptr)));
  }
  return worst;
}

void NmpcTerms::expand(const double* U, std::vector<double>& u) const {
  u.resize(2 * static_cast<std::size_t>(horizon_));
  for (int k = 0; k < horizon_; ++k) {
    u[2 * k] = U[2 * block_[k]];
    u[2 * k + 1] = U[2 * block_[k] + 1];
  }
}

std::vector<double> NmpcTerms::contract(const std::vector<double>& u) const {
  std::vector<double> U(2 * static_cast<std::size_t>(controls_), 0.0);
  std::vector<int> count(static_cast<std::size_t>(controls_), 0);
  for (int k = 0; k < horizon_; ++k) {
    U[2 * block_[k]] += u[2 * k];
    U[2 * block_[k] + 1] += u[2 * k + 1];
    ++count[block_[k]];
  }
  for (int j = 0; j < controls_; ++j) {
    U[2 * j] /= count[j];
    U[2 * j + 1] /= count[j];
  }
  return U;
}

void NmpcTerms::add_position_cost(int k, const Vec2& p, double discount, double& cost, Vec2* g) const {
  // One logistic penalty weight * s(kappa (d - contact)) of a point at
  // distance d along `away` (unit, from the obstacle to the point).
  const auto penalty = [&](double weight, double d, double contact, const Vec2& away) {
    const double sig = logistic(kappa_ * (d - contact));
    if (g) *g -= weight * sig * (1.0 - sig) * kappa_ * away;
    return weight * sig;
  };
  const Vec2 e = p - goal_;
  const double smooth = std::sqrt(e.squaredNorm() + kGoalSmoothing * kGoalSmoothing);
  cost += discount * (smooth - kGoalSmoothing) * inv_distance_scale_;
  if (g) *g += discount * inv_distance_scale_ / smooth * e;

  const double pw = discount_penalties_ ? discount : 1.0;
  const double walked = std::min((k + 1) * dt_, inflation_time_);  // s, for p_{k+1}
  for (const NmpcDisc& disc : discs_) {
    const Vec2 off = p - disc.center;
    const double d = off.norm();
    // At d = 0 the direction is undefined; the gradient there is taken as 0.
    const Vec2 away = d > 1e-12 ? Vec2(off / d) : Vec2(Vec2::Zero());
    cost += penalty(pw * collision_weight_, d, disc.radius + disc.max_speed * walked, away);
  }
  for (const Segment& w : walls_) {
    const Vec2 off = p - closest_point(w, p);
    const double d = off.norm();
    const Vec2 away = d > 1e-12 ? Vec2(off / d) : Vec2(Vec2::Zero());
    cost += penalty(pw * wall_weight_, d, wall_contact_, away);
  }
}

// ------------------------------------------------------------ NmpcObjective

NmpcObjective::NmpcObjective(const Snapshot& s, const NmpcSettings& settings)
    : terms_(s, settings), gamma_(settings.gamma), dt_(s.spec().dt), start_(s.robot.position) {}

void NmpcObjective::constraints(const double* U, double* result, double* grad) const {
  expand(U, steps_);
  integrate_positions(start_, dt_, steps_.data(), horizon(), positions_);
  const std::size_t n = static_cast<std::size_t>(size());
  const int m = constraint_count();
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (int i = 0; i < m; ++i) {
    const int k = terms_.constraint_step(i);
    Vec2 dc_dp;
    result[i] = terms_.constraint(i, positions_[k], grad ? &dc_dp : nullptr);
    if (!grad) continue;
    // p_{k+1} moves by t_s per unit of every u_0..u_k.
    const Vec2 g = dt_ * dc_dp;
    double* row = grad + static_cast<std::size_t>(i) * n;
    for (int step = 0; step <= k; ++step) {
      row[2 * block_of(step)] += g.x();
      row[2 * block_of(step) + 1] += g.y();
    }
  }
}

double NmpcObjective::violation(const double* U) const {
  if (constraint_count() == 0) return 0.0;
  std::vector<double> c(static_cast<std::size_t>(constraint_count()));
  constraints(U, c.data(), nullptr);
  double worst = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i)
    worst = std::max(worst, terms_.weighted_violation(static_cast<int>(i), c[i]));
  return worst;
}

double NmpcObjective::operator()(const double* U, double* grad) const {
  expand(U, steps_);
  integrate_positions(start_, dt_, steps_.data(), horizon(), positions_);
  if (grad) gradients_.assign(static_cast<std::size_t>(horizon()), Vec2::Zero());
  double cost = 0.0;
  double discount = 1.0;  // gamma^(k-1) for p_k
  for (int k = 0; k < horizon(); ++k) {
    terms_.add_position_cost(k, positions_[k], discount, cost, grad ? &gradients_[k] : nullptr);
    discount *= gamma_;
  }
  if (grad) {
    // p_k depends on u_0..u_{k-1} with dp_k/du_i = t_s I, so dJ/du_i is t_s
    // times the sum of dJ/dp_k over the later positions: a suffix sum. A
    // block's variable moves every u_i of its block: their gradients add up.
    std::fill(grad, grad + size(), 0.0);
    Vec2 suffix = Vec2::Zero();
    for (int k = horizon() - 1; k >= 0; --k) {
      suffix += gradients_[k];
      grad[2 * block_of(k)] += dt_ * suffix.x();
      grad[2 * block_of(k) + 1] += dt_ * suffix.y();
    }
  }
  return cost;
}

// -------------------------------------------------------- NmpcRateObjective

namespace {

/// d sinc(x) / dx = (x cos x - sin x) / x^2, exact to rounding also near 0.
double sinc_derivative(double x) {
  if (std::abs(x) < 1e-4) return -x / 3.0;  // next term x^3 / 30 < 1e-13
  return (x * std::cos(x) - std::sin(x)) / (x * x);
}

}  // namespace

NmpcRateObjective::NmpcRateObjective(const Snapshot& s, const NmpcSettings& settings)
    : terms_(s, settings),
      model_(s.spec().robot_limits.model),
      limits_(s.spec().robot_limits),
      robot_(s.robot),
      goal_(s.spec().goal),
      gamma_(settings.gamma),
      dt_(s.spec().dt) {
  const int K = terms_.controls();
  lower_.resize(2 * static_cast<std::size_t>(K));
  upper_.resize(2 * static_cast<std::size_t>(K));
  // Block 0 starts from the current rates: its window. Later blocks: the
  // rate limits, their changes bounded by the linear constraints.
  std::array<RateWindow, 2> first, any;
  std::array<double, 2> change;
  if (model_ == Kinematics::diff_drive) {
    const WheelSpeeds now = wheel_speeds(BodyRate{robot_.speed, robot_.turn_rate}, limits_.wheel_base);
    first = {wheel_window(now.left, limits_, dt_), wheel_window(now.right, limits_, dt_)};
    const RateWindow wheel = rate_window(0.0, -limits_.max_wheel_speed, limits_.max_wheel_speed, kNoLimit);
    any = {wheel, wheel};
    change = {limits_.max_wheel_accel * dt_, limits_.max_wheel_accel * dt_};
  } else {
    first = {speed_window(robot_, limits_, dt_), turn_rate_window(robot_, limits_, dt_)};
    any = {rate_window(0.0, robot_.min_speed, robot_.max_speed, kNoLimit),
           rate_window(0.0, -robot_.max_turn_rate, robot_.max_turn_rate, kNoLimit)};
    change = {limits_.max_accel * dt_, limits_.max_angular_accel * dt_};
  }
  for (int j = 0; j < K; ++j)
    for (int c = 0; c < 2; ++c) {
      const RateWindow& w = j == 0 ? first[c] : any[c];
      lower_[2 * j + c] = w.lo;
      upper_[2 * j + c] = w.hi;
      if (j > 0 && std::isfinite(change[c]))
        for (const double sign : {1.0, -1.0}) rate_limits_.push_back({j, c, sign, change[c]});
    }
}

BodyRate NmpcRateObjective::rate(double a, double b) const {
  return model_ == Kinematics::diff_drive ? body_rate(WheelSpeeds{a, b}, limits_.wheel_base)
                                          : BodyRate{a, b};
}

std::array<double, 2> NmpcRateObjective::command(const BodyRate& r) const {
  if (model_ == Kinematics::diff_drive) {
    const WheelSpeeds w = wheel_speeds(r, limits_.wheel_base);
    return {w.left, w.right};
  }
  return {r.v, r.omega};
}

Action NmpcRateObjective::first_action(const double* U) const {
  return model_ == Kinematics::diff_drive ? Action::wheels(U[0], U[1]) : Action::unicycle(U[0], U[1]);
}

void NmpcRateObjective::forward(const double* U) const {
  expand(U, steps_);
  const int n = horizon();
  positions_.resize(static_cast<std::size_t>(n));
  headings_.resize(static_cast<std::size_t>(n));
  Vec2 p = robot_.position;
  double theta = robot_.heading;
  for (int k = 0; k < n; ++k) {
    headings_[k] = theta;
    advance_on_arc(p, theta, rate(steps_[2 * k], steps_[2 * k + 1]), dt_, /*wrap=*/false);
    positions_[k] = p;
  }
}

const std::vector<Vec2>& NmpcRateObjective::positions(const double* U) const {
  forward(U);
  return positions_;
}

void NmpcRateObjective::backward(const std::vector<Vec2>& dp, int steps, double* grad) const {
  // Step k moves p by the chord c (cos phi, sin phi), c = v t_s sinc(h),
  // h = omega t_s / 2, phi = theta_k + h, and turns theta by omega t_s. With
  // S the sum of dJ/dp over p_{k+1}.. and T = dJ/dtheta_{k+1} (both already
  // holding everything downstream):
  //   dJ/dv_k     = S . t_s sinc(h) e(phi)
  //   dJ/domega_k = S . (v t_s sinc'(h) t_s/2 e(phi) + c t_s/2 e'(phi)) + T t_s
  //   dJ/dtheta_k = T + S . c e'(phi),   e(phi) = (cos, sin), e' = (-sin, cos).
  // A block's variables move every step of the block: their gradients add up;
  // diff_drive's wheels map to (v, omega) linearly: v = (l + r)/2, omega = (r - l)/b.
  Vec2 S = Vec2::Zero();
  double T = 0.0;
  for (int k = steps - 1; k >= 0; --k) {
    S += dp[k];
    const BodyRate r = rate(steps_[2 * k], steps_[2 * k + 1]);
    const double h = 0.5 * r.omega * dt_;
    const double sc = sinc(h);
    const double chord = r.v * dt_ * sc;
    const double phi = headings_[k] + h;
    const Vec2 e(std::cos(phi), std::sin(phi));
    const Vec2 e_turned(-e.y(), e.x());
    const double d_v = S.dot(dt_ * sc * e);
    const double d_omega =
        S.dot(r.v * dt_ * sinc_derivative(h) * 0.5 * dt_ * e + chord * 0.5 * dt_ * e_turned) + T * dt_;
    T += S.dot(chord * e_turned);
    const int j = terms_.block_of(k);
    if (model_ == Kinematics::diff_drive) {
      grad[2 * j] += 0.5 * d_v - d_omega / limits_.wheel_base;
      grad[2 * j + 1] += 0.5 * d_v + d_omega / limits_.wheel_base;
    } else {
      grad[2 * j] += d_v;
      grad[2 * j + 1] += d_omega;
    }
  }
}

double NmpcRateObjective::operator()(const double* U, double* grad) const {
  forward(U);
  if (grad) gradients_.assign(static_cast<std::size_t>(horizon()), Vec2::Zero());
  double cost = 0.0;
  double discount = 1.0;
  for (int k = 0; k < horizon(); ++k) {
    terms_.add_position_cost(k, positions_[k], discount, cost, grad ? &gradients_[k] : nullptr);
    discount *= gamma_;
  }
  if (grad) {
    std::fill(grad, grad + size(), 0.0);
    backward(gradients_, horizon(), grad);
  }
  return cost;
}

void NmpcRateObjective::constraints(const double* U, double* result, double* grad) const {
  forward(U);
  const std::size_t n = static_cast<std::size_t>(size());
  const int m = constraint_count();
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  std::vector<Vec2> seed;
  for (int i = 0; i < m; ++i) {
    const int k = terms_.constraint_step(i);
    Vec2 dc_dp;
    result[i] = terms_.constraint(i, positions_[k], grad ? &dc_dp : nullptr);
    if (!grad) continue;
    seed.assign(static_cast<std::size_t>(k + 1), Vec2::Zero());
    seed[k] = dc_dp;
    backward(seed, k + 1, grad + static_cast<std::size_t>(i) * n);
  }
}

void NmpcRateObjective::rate_constraints(const double* U, double* result, double* grad) const {
  const std::size_t n = static_cast<std::size_t>(size());
  if (grad) std::fill(grad, grad + rate_limits_.size() * n, 0.0);
  for (std::size_t i = 0; i < rate_limits_.size(); ++i) {
    const RateLimit& l = rate_limits_[i];
    const int now = 2 * l.block + l.component;
    const int before = 2 * (l.block - 1) + l.component;
    result[i] = l.sign * (U[now] - U[before]) - l.bound;
    if (grad) {
      grad[i * n + now] = l.sign;
      grad[i * n + before] = -l.sign;
    }
  }
}

double NmpcRateObjective::violation(const double* U) const {
  double worst = 0.0;
  if (constraint_count() > 0) {
    std::vector<double> c(static_cast<std::size_t>(constraint_count()));
    constraints(U, c.data(), nullptr);
    for (std::size_t i = 0; i < c.size(); ++i)
      worst = std::max(worst, terms_.weighted_violation(static_cast<int>(i), c[i]));
  }
  if (!rate_limits_.empty()) {
    std::vector<double> c(rate_limits_.size());
    rate_constraints(U, c.data(), nullptr);
    for (const double v : c) worst = std::max(worst, v);
  }
  return worst;
}

std::vector<double> NmpcRateObjective::roll_out(
    const std::function<Action(const RobotState&)>& policy) const {
  std::vector<double> u;
  RobotState r = robot_;
  for (int k = 0; k < horizon(); ++k) {
    const BodyRate done = body_rate(policy(r), limits_);
    const std::array<double, 2> c = command(done);
    u.push_back(c[0]);
    u.push_back(c[1]);
    advance_on_arc(r.position, r.heading, done, dt_);
    r.speed = done.v;
    r.turn_rate = done.omega;
  }
  return u;
}

std::vector<double> NmpcRateObjective::steer_to_goal() const {
  return roll_out([&](const RobotState& r) {
    const Vec2 to_goal = goal_ - r.position;
    const double distance = to_goal.norm();
    const double error = distance > 0.0 ? angle_diff(std::atan2(to_goal.y(), to_goal.x()), r.heading) : 0.0;
    const BodyRate wanted{std::min(r.max_speed * std::max(0.0, std::cos(error)), distance / dt_),
                          error / dt_};
    return feasible_command(wanted, r, limits_, dt_);
  });
}

std::vector<double> NmpcRateObjective::braking() const {
  return roll_out([&](const RobotState& r) { return braking_primitive(r, limits_, dt_); });
}

// --------------------------------------------------- NmpcReferenceObjective

NmpcReferenceObjective::NmpcReferenceObjective(const Snapshot& s, int horizon, double gamma,
                                               double range)
    : horizon_(horizon),
      dt_(s.spec().dt),
      start_(s.robot.position),
      goal_(s.spec().goal),
      inv_distance_scale_(1.0 / s.spec().distance_scale()),
      gamma_(gamma),
      goal_tolerance_(s.spec().reward.goal_tolerance),
      discs_(nmpc_discs(s, range, 0.0)) {}

double NmpcReferenceObjective::operator()(const double* u) const {
  integrate_positions(start_, dt_, u, horizon_, positions_);
  double cost = 0.0;
  double discount = 1.0;
  for (int k = 0; k < horizon_; ++k) {
    const double d = (positions_[k] - goal_).norm();
    cost += discount * d * inv_distance_scale_;
    if (d < goal_tolerance_) {
      cost += discount * kReferenceGoalBonus;
      break;
    }
    discount *= gamma_;
  }
  for (const Vec2& p : positions_)
    for (const NmpcDisc& disc : discs_)
      if (discs_touch(p, disc.center, disc.radius))
        cost += kReferenceCollisionCost;
  return cost;
}

void NmpcReferenceObjective::bounds(const Snapshot& s, std::vector<double>& lower,
                                    std::vector<double>& upper) const {
  const double c = std::sqrt(0.5);
  const double v_min = s.robot.min_speed;
  const double v_max = s.robot.max_speed;
  const Vec2 to_goal = goal_ - start_;
  // Towards the goal along an axis: [c v_min, c v_max]; otherwise (0 included,
  // as in the reference) the mirrored interval.
  const auto axis = [&](double towards, double& lo, double& hi) {
    lo = towards > 0.0 ? c * v_min : -c * v_max;
    hi = towards > 0.0 ? c * v_max : -c * v_min;
  };
  double lx, hx, ly, hy;
  axis(to_goal.x(), lx, hx);
  axis(to_goal.y(), ly, hy);
  lower.resize(static_cast<std::size_t>(size()));
  upper.resize(static_cast<std::size_t>(size()));
  for (int k = 0; k < horizon_; ++k) {
    lower[2 * k] = lx;
    upper[2 * k] = hx;
    lower[2 * k + 1] = ly;
    upper[2 * k + 1] = hy;
  }
}

// ------------------------------------------------------------ registration

NmpcSettings NmpcSettings::from(const Params& p) {
  NmpcSettings s;
  s.horizon = static_cast<int>(p.integer("horizon"));
  s.controls = static_cast<int>(p.integer("controls"));
  s.gamma = p.real("gamma");
  s.collision_weight = p.real("collision_weight");
  s.wall_weight = p.real("wall_weight");
  s.kappa = p.real("kappa");
  s.margin = p.real("margin");
  s.inflation_time = p.real("inflation_time");
  s.constraint_steps = static_cast<int>(p.integer("constraint_steps"));
  s.range = p.real("range");
  s.discount_penalties = p.boolean("discount_penalties");
  s.max_evaluations = static_cast<int>(p.integer("max_evaluations"));
  s.time_budget = p.real("time_budget");
  s.tolerance = p.real("tolerance");
  s.cold_start_noise = p.real("cold_start_noise");
  return s;
}

void append_nmpc_planners(std::vector<PlannerInfo>& out) {
  out.push_back({"nmpc", "receding-horizon NMPC, smooth penalties, SLSQP with analytic gradients",
                 nmpc_param_specs(), [](const Params& p) {
                   return std::make_unique<NmpcPlanner>(NmpcSettings::from(p));
                 }});
  out.push_back({"nmpc_reference",
                 "the authors' NMPC cost (indicator collisions, goal bonus), NLopt global solver",
                 nmpc_reference_param_specs(), [](const Params& p) {
                   return std::make_unique<NmpcReferencePlanner>(reference_settings_from(p));
                 }});
}

}  // namespace vomcts
