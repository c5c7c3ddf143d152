#include "planners/nmpc.hpp"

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
template <typename Cost>
PlanResult solve_and_act(const Snapshot& s, nlopt::opt& opt, std::vector<double> x, BestPoint& best,
                         const Cost& cost, double v_max, std::chrono::steady_clock::time_point t0) {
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
  r.action = control_to_action(s, {best.x[0], best.x[1]});
  auto& sc = r.stats.scalars;
  sc["iterations"] = best.evaluations;
  sc["final_cost"] = best.f;
  sc["converged"] = done ? 1.0 : 0.0;
  sc["violation"] = std::isfinite(best.violation) ? best.violation : 0.0;
  sc["solve_time"] = seconds_since(t0);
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

class NmpcPlanner final : public Planner {
 public:
  explicit NmpcPlanner(const NmpcSettings& settings) : settings_(settings) {}
  const std::string& name() const override { return name_; }
  void reset() override { previous_.clear(); }

  PlanResult plan(const Snapshot& s, Rng& rng) override {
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
      std::vector<double> steps;
      objective.expand(previous_.data(), steps);
      steps.erase(steps.begin(), steps.begin() + 2);
      steps.push_back(steps[steps.size() - 2]);
      steps.push_back(steps[steps.size() - 2]);
      starts.push_back(objective.contract(steps));
      limit_speeds(starts.back(), v_max);
    }
    starts.emplace_back(n, 0.0);
    SlsqpContext ctx;
    ctx.objective = &objective;
    ctx.v_max = v_max;
    // Every start is a candidate answer too: SLSQP may only make it worse.
    std::size_t chosen = 0;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const double before = ctx.best.f;
      const double before_v = ctx.best.violation;
      slsqp_objective(static_cast<unsigned>(n), starts[i].data(), nullptr, &ctx);
      if (better(ctx.best.f, ctx.best.violation, before, before_v)) chosen = i;
    }
    const int start_kind = chosen == 0 ? 0 : (chosen + 1 == starts.size() ? 2 : 1);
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
    PlanResult r = solve_and_act(s, opt, std::move(x), ctx.best,
                                 [&](const double* u) { return objective(u, nullptr); }, v_max, t0);
    previous_ = ctx.best.x;
    r.stats.scalars["shielded"] =
        shield(s, objective, Vec2(previous_[0], previous_[1]), r.action) ? 1.0 : 0.0;
    r.stats.scalars["warm_start"] = start_kind == 1 ? 1.0 : 0.0;
    r.stats.scalars["start"] = start_kind;  // 0 straight line, 1 warm, 2 standing still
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
    return solve_and_act(s, opt, std::move(x), ctx.best,
                         [&](const double* u) { return objective(u); }, kInfinity, t0);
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
    if (range > 0.0 && (o.position - s.robot.position).norm() >= range) continue;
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

// ------------------------------------------------------------ NmpcObjective

NmpcObjective::NmpcObjective(const Snapshot& s, const NmpcSettings& settings)
    : horizon_(settings.horizon),
      controls_(settings.controls > 0 ? std::min(settings.controls, settings.horizon)
                                      : settings.horizon),
      dt_(s.spec().dt),
      start_(s.robot.position),
      goal_(s.spec().goal),
      inv_distance_scale_(1.0 / s.spec().distance_scale()),
      gamma_(settings.gamma),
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
  const int hard = std::min(settings.constraint_steps, horizon_);
  for (int k = 0; k < hard; ++k) {
    const double reach = s.robot.max_speed * (k + 1) * dt_;
    const double walked = std::min((k + 1) * dt_, inflation_time_);
    for (std::size_t j = 0; j < discs_.size(); ++j) {
      const double contact = discs_[j].radius + discs_[j].max_speed * walked;
      if ((discs_[j].center - start_).norm() - reach < contact)
        constraints_.push_back({k, static_cast<int>(j), false, contact});
    }
    for (std::size_t w = 0; w < walls_.size(); ++w)
      if (distance_to_segment(walls_[w], start_) - reach < wall_contact_)
        constraints_.push_back({k, static_cast<int>(w), true, wall_contact_});
  }
}

Vec2 NmpcObjective::nearest(const Clearance& c, const Vec2& p) const {
  return c.wall ? closest_point(walls_[c.index], p) : discs_[c.index].center;
}

double NmpcObjective::first_step_violation(const Vec2& p1) const {
  double worst = 0.0;
  for (const Clearance& c : constraints_) {
    if (c.step != 0) continue;
    const double v = c.contact * c.contact - (p1 - nearest(c, p1)).squaredNorm();
    worst = std::max(worst, c.wall ? kWallViolationWeight * v : v);
  }
  return worst;
}

void NmpcObjective::constraints(const double* U, double* result, double* grad) const {
  expand(U, steps_);
  integrate_positions(start_, dt_, steps_.data(), horizon_, positions_);
  const std::size_t n = static_cast<std::size_t>(size());
  if (grad) std::fill(grad, grad + constraints_.size() * n, 0.0);
  for (std::size_t i = 0; i < constraints_.size(); ++i) {
    const Clearance& c = constraints_[i];
    const Vec2& p = positions_[c.step];
    const Vec2 off = p - nearest(c, p);
    result[i] = c.contact * c.contact - off.squaredNorm();
    if (!grad) continue;
    // d|p - q|^2/dp = 2 (p - q), also for a segment's moving closest point;
    // p_{k+1} moves by t_s per unit of every u_0..u_k.
    const Vec2 g = -2.0 * dt_ * off;
    double* row = grad + i * n;
    for (int step = 0; step <= c.step; ++step) {
      row[2 * block_[step]] += g.x();
      row[2 * block_[step] + 1] += g.y();
    }
  }
}

double NmpcObjective::violation(const double* U) const {
  if (constraints_.empty()) return 0.0;
  std::vector<double> c(constraints_.size());
  constraints(U, c.data(), nullptr);
  // A wall is where it is; an obstacle's grown disc is where it might be. When
  // nothing clears everything, the least violating plan must not buy room
  // from a possible obstacle by driving into a wall.
  double worst = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i)
    worst = std::max(worst, constraints_[i].wall ? kWallViolationWeight * c[i] : c[i]);
  return worst;
}

void NmpcObjective::expand(const double* U, std::vector<double>& u) const {
  u.resize(2 * static_cast<std::size_t>(horizon_));
  for (int k = 0; k < horizon_; ++k) {
    u[2 * k] = U[2 * block_[k]];
    u[2 * k + 1] = U[2 * block_[k] + 1];
  }
}

std::vector<double> NmpcObjective::contract(const std::vector<double>& u) const {
  std::vector<double> U(static_cast<std::size_t>(size()), 0.0);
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

double NmpcObjective::operator()(const double* U, double* grad) const {
  expand(U, steps_);
  integrate_positions(start_, dt_, steps_.data(), horizon_, positions_);
  if (grad) gradients_.assign(static_cast<std::size_t>(horizon_), Vec2::Zero());
  double cost = 0.0;
  double discount = 1.0;  // gamma^(k-1) for p_k
  // One logistic penalty weight * s(kappa (d - contact)) of a point at
  // distance d along `away` (unit, from the obstacle to the point).
  const auto penalty = [&](double weight, double d, double contact, const Vec2& away, Vec2* g) {
    const double sig = logistic(kappa_ * (d - contact));
    if (g) *g -= weight * sig * (1.0 - sig) * kappa_ * away;
    return weight * sig;
  };
  for (int k = 0; k < horizon_; ++k) {
    const Vec2& p = positions_[k];
    Vec2* g = grad ? &gradients_[k] : nullptr;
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
      cost += penalty(pw * collision_weight_, d, disc.radius + disc.max_speed * walked, away, g);
    }
    for (const Segment& w : walls_) {
      const Vec2 off = p - closest_point(w, p);
      const double d = off.norm();
      const Vec2 away = d > 1e-12 ? Vec2(off / d) : Vec2(Vec2::Zero());
      cost += penalty(pw * wall_weight_, d, wall_contact_, away, g);
    }
    discount *= gamma_;
  }
  if (grad) {
    // p_k depends on u_0..u_{k-1} with dp_k/du_i = t_s I, so dJ/du_i is t_s
    // times the sum of dJ/dp_k over the later positions: a suffix sum. A
    // block's variable moves every u_i of its block: their gradients add up.
    std::fill(grad, grad + size(), 0.0);
    Vec2 suffix = Vec2::Zero();
    for (int k = horizon_ - 1; k >= 0; --k) {
      suffix += gradients_[k];
      grad[2 * block_[k]] += dt_ * suffix.x();
      grad[2 * block_[k] + 1] += dt_ * suffix.y();
    }
  }
  return cost;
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
      if ((p - disc.center).squaredNorm() <= disc.radius * disc.radius)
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
