#pragma once
// Nonlinear model predictive control, the paper's NMPC baseline (§6), in two
// formulations over the same model: the robot as a single integrator
// p_{k+1} = p_k + u_k t_s over a horizon of N steps, obstacles at their
// observed positions (the planner cannot know their motion).
//
// - `nmpc`: a smooth cost (discounted goal distance + logistic collision and
//   wall penalties, as atb033's NMPC) with analytic gradients, solved by
//   NLopt's SLSQP under |u_k| <= v_max and hard clearance constraints on the
//   first steps, obstacles grown by how far they could walk, warm-started
//   from the previous solution shifted by one step. On the rate models
//   (unicycle, diff_drive) the prediction model is the robot's own: exact
//   arcs of (v, omega) per step, the model's commands as variables, rate
//   limits as bounds, acceleration limits as linear constraints, gradients
//   by reverse accumulation through the arcs (NmpcRateObjective).
// - `nmpc_reference`: the authors' cost (goal bonus, +100 per predicted point
//   inside an obstacle, per-axis bounds from the goal direction), solved with
//   an NLopt global algorithm under an evaluation budget, like their dual
//   annealing. The paper's robot only (heading_jump).
// docs/baselines.md lists every difference from the references.
#include <array>
#include <functional>
#include <vector>

#include "core/kinematics.hpp"
#include "core/params.hpp"
#include "core/snapshot.hpp"
#include "planners/registry.hpp"

namespace vomcts {

/// Settings of the smooth objective and of the SLSQP solve (`nmpc`).
struct NmpcSettings {
  int horizon = 70;                 ///< N, steps of t_s
  int controls = 20;                ///< K free controls (move blocking, see NmpcObjective); 0 = N
  double gamma = 0.99;              ///< discount of the goal-distance term per step
  double collision_weight = 0.35;   ///< Qc of the obstacle penalty (atb033's 5, over d_max)
  double wall_weight = 0.35;        ///< Qc of the wall penalty
  double kappa = 4.0;               ///< 1/m, steepness of both penalties
  double margin = 0.05;             ///< m, added to the contact distance (covers a step's chord)
  double inflation_time = 2.0;      ///< s; at step k obstacles grow by v_max,j min(k t_s, this)
  int constraint_steps = 5;         ///< first steps whose clearance is a hard constraint (0: none)
  double range = 5.0;               ///< m; obstacles farther from the robot are ignored (0: none)
  bool discount_penalties = false;  ///< also discount the penalties by gamma^k
  int max_evaluations = 300;        ///< objective evaluations per step (the default limiter)
  double time_budget = 0.0;         ///< s per step, 0 = off (a clock limit is not reproducible)
  double tolerance = 1e-9;          ///< relative change of the cost that stops SLSQP
  double cold_start_noise = 0.01;   ///< m/s of seeded noise on a cold start (breaks symmetry)

  static NmpcSettings from(const Params& params);
};

/// A disc the robot must avoid, as the optimiser sees it.
struct NmpcDisc {
  Vec2 center = Vec2::Zero();  ///< m
  double radius = 0.0;         ///< m, obstacle radius + robot radius + margin: contact distance
  double max_speed = 0.0;      ///< m/s, how fast the contact distance may grow (inflation)
};

/// The obstacles within `range` of the robot (all when range is 0), as discs
/// whose radius is the contact distance r_R + r_j + margin.
std::vector<NmpcDisc> nmpc_discs(const Snapshot& s, double range, double margin);

/// Positions p_1..p_N of the single integrator from p_0 under controls u
/// (2N values: u_k = (u[2k], u[2k+1]) in m/s).
void integrate_positions(const Vec2& p0, double dt, const double* u, int n, std::vector<Vec2>& out);

/// The cost terms and hard clearances of `nmpc`, as functions of the
/// predicted positions p_1..p_N, shared by both prediction models (the
/// single integrator of heading_jump, NmpcObjective, and the arcs of the rate
/// models, NmpcRateObjective):
///   J = sum_k w_k |p_k - g|_eps / d_max
///     + sum_k v_k [ sum_j Qc s(kappa (|p_k - o_j| - r_R - r_j - margin - g_jk))
///                 + sum_w Qw s(kappa (dist(p_k, w) - r_R - margin)) ],
/// s(x) = 1 / (1 + e^x), w_k = gamma^(k-1), v_k = w_k or 1, k = 1..N,
/// g_jk = v_max,j min(k t_s, inflation_time) (how far obstacle j may have
/// walked by then, up to the inflation time: 2 s by default), and
/// |e|_eps = sqrt(|e|^2 + eps^2) - eps with eps = 1 cm, so the cost is smooth
/// where the optimal trajectory parks on the goal.
///
/// Move blocking: the N per-step controls u_k are K free controls U_j, each
/// held over a block of steps. The first K/2 blocks are single steps (the
/// near future, whose first control is executed, stays fine); the other N - K/2
/// steps share the remaining blocks evenly. The cost still sees all N
/// positions. K = N is the plain formulation; SLSQP's work grows as K^3, which
/// is what blocking buys (docs/baselines.md).
///
/// Hard constraints: for the first `constraint_steps` positions, clearance to
/// every obstacle and wall the robot can reach by then is also a constraint,
///   c(U) = contact^2 - |p_k - q|^2 <= 0,
/// with q the obstacle centre (contact r_R + r_j + margin + g_jk) or the
/// wall's closest point (contact r_R + margin). The penalty alone lets the
/// optimiser trade a collision for a shorter path.
class NmpcTerms {
 public:
  NmpcTerms(const Snapshot& s, const NmpcSettings& settings);
  int horizon() const { return horizon_; }
  int controls() const { return controls_; }
  /// The block (index of U_j) that step k = 0..N-1 uses.
  int block_of(int step) const { return block_[step]; }
  /// Per-step controls u (2N values) of the variables U (2K).
  void expand(const double* U, std::vector<double>& u) const;
  /// The variables closest to per-step controls u (2N): each block's mean.
  std::vector<double> contract(const std::vector<double>& u) const;
  /// Adds the terms of p_{k+1} (k = 0..N-1, weight `discount` = gamma^k) to
  /// `cost`; `g`, when not null, receives their gradient dJ/dp.
  void add_position_cost(int k, const Vec2& p, double discount, double& cost, Vec2* g) const;
  /// Number of hard clearance constraints.
  int constraint_count() const { return static_cast<int>(constraints_.size()); }
  /// The step (0-based index of p_{k+1}) constraint i is about.
  int constraint_step(int i) const { return constraints_[i].step; }
  /// c_i = contact^2 - |p - q|^2 for constraint i at its step's position p;
  /// `dc_dp`, when not null, receives dc_i/dp.
  double constraint(int i, const Vec2& p, Vec2* dc_dp) const;
  /// Weighted violation of constraint i with value c (walls count more: see nmpc.cpp).
  double weighted_violation(int i, double c) const;
  /// max(0, weighted c_i) over the first step's constraints with the robot at p1.
  double first_step_violation(const Vec2& p1) const;

 private:
  /// One hard clearance constraint: position p_step (0-based index) stays
  /// `contact` away from obstacle `index`, or from wall `index` when `wall`.
  struct Clearance {
    int step = 0;
    int index = 0;
    bool wall = false;
    double contact = 0.0;  ///< m
  };
  /// The point of obstacle or wall c nearest to p.
  Vec2 nearest(const Clearance& c, const Vec2& p) const;

  int horizon_;
  int controls_;
  std::vector<int> block_;  ///< per step
  double dt_;
  Vec2 goal_;
  double inv_distance_scale_;
  bool discount_penalties_;
  double collision_weight_;
  double wall_weight_;
  double kappa_;
  double wall_contact_;  ///< m, r_R + margin
  double inflation_time_;
  std::vector<NmpcDisc> discs_;
  std::vector<Segment> walls_;
  std::vector<Clearance> constraints_;
};

/// The objective of `nmpc` on the paper's robot (heading_jump): the single
/// integrator p_{k+1} = p_k + u_k t_s, with NmpcTerms' cost and clearances.
class NmpcObjective {
 public:
  NmpcObjective(const Snapshot& s, const NmpcSettings& settings);
  /// 2K: the optimiser's variables U (U_j = (U[2j], U[2j+1]), m/s).
  int size() const { return 2 * terms_.controls(); }
  int horizon() const { return terms_.horizon(); }
  int block_of(int step) const { return terms_.block_of(step); }
  /// J(U); when grad is not null it receives dJ/dU (size() values).
  double operator()(const double* U, double* grad) const;
  void expand(const double* U, std::vector<double>& u) const { terms_.expand(U, u); }
  std::vector<double> contract(const std::vector<double>& u) const { return terms_.contract(u); }
  int constraint_count() const { return terms_.constraint_count(); }
  /// c_i(U), constraint_count() values; grad (row-major, count x size()) when not null.
  void constraints(const double* U, double* result, double* grad) const;
  /// max(0, max_i c_i(U)), m^2: how far U is from clearing everything
  /// (wall constraints weighted up, see nmpc.cpp).
  double violation(const double* U) const;
  /// The same measure for the first step's constraints alone, with the robot
  /// at p1 after the step (to check the action actually executed).
  double first_step_violation(const Vec2& p1) const { return terms_.first_step_violation(p1); }

 private:
  NmpcTerms terms_;
  double gamma_;
  double dt_;
  Vec2 start_;
  mutable std::vector<double> steps_;     ///< scratch, per-step controls
  mutable std::vector<Vec2> positions_;  ///< scratch
  mutable std::vector<Vec2> gradients_;  ///< scratch, dJ/dp_k
};

/// The objective of `nmpc` on the rate models (unicycle, diff_drive): the
/// state (p, theta) follows the exact arc of each step's body rate
/// (advance_on_arc, as the world moves the robot), with NmpcTerms' cost and
/// clearances. The variables are the model's own commands, per block:
/// unicycle (v, omega), diff_drive (v_left, v_right); so the rate limits are
/// box bounds and the acceleration limits linear constraints between
/// consecutive blocks (the first block's bounds are the window reachable from
/// the current rates). Gradients by reverse accumulation through the arcs
/// (nmpc.cpp).
class NmpcRateObjective {
 public:
  NmpcRateObjective(const Snapshot& s, const NmpcSettings& settings);
  int size() const { return 2 * terms_.controls(); }
  int horizon() const { return terms_.horizon(); }
  double operator()(const double* U, double* grad) const;
  void expand(const double* U, std::vector<double>& u) const { terms_.expand(U, u); }
  std::vector<double> contract(const std::vector<double>& u) const { return terms_.contract(u); }
  int constraint_count() const { return terms_.constraint_count(); }
  void constraints(const double* U, double* result, double* grad) const;
  /// The acceleration limits between consecutive blocks, c <= 0 (linear).
  int rate_constraint_count() const { return static_cast<int>(rate_limits_.size()); }
  void rate_constraints(const double* U, double* result, double* grad) const;
  /// Largest weighted clearance or acceleration violation, 0 when none.
  double violation(const double* U) const;
  /// Box bounds of U.
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  /// The first block's command as the model's action.
  Action first_action(const double* U) const;
  /// Per-step commands (2N) of a rollout that steers for the goal (turn
  /// towards it, speed by alignment), clamped step by step as the world does.
  std::vector<double> steer_to_goal() const;
  /// Per-step commands (2N) that brake as hard as the limits allow.
  std::vector<double> braking() const;
  /// Positions p_1..p_N under U.
  const std::vector<Vec2>& positions(const double* U) const;

 private:
  /// The body rate of a command pair of this model.
  BodyRate rate(double a, double b) const;
  /// The model's command pair for a body rate.
  std::array<double, 2> command(const BodyRate& r) const;
  void forward(const double* U) const;
  /// Per-step commands (2N) of the robot following `policy` from its current
  /// state, each command clamped by the policy and executed on its arc.
  std::vector<double> roll_out(const std::function<Action(const RobotState&)>& policy) const;
  /// Adds to grad (size()) the gradient of a function of the positions
  /// whose gradient with respect to p_{k+1} is dp[k] (k < `steps`).
  void backward(const std::vector<Vec2>& dp, int steps, double* grad) const;
  /// One acceleration constraint: U[2 block + component] - U[2 (block - 1) + component] is
  /// at most `bound` (sign +1) or at least -bound (sign -1).
  struct RateLimit {
    int block = 0;
    int component = 0;
    double sign = 1.0;
    double bound = 0.0;
  };

  NmpcTerms terms_;
  Kinematics model_;
  RobotLimits limits_;
  RobotState robot_;
  Vec2 goal_;
  double gamma_;
  double dt_;
  std::vector<double> lower_, upper_;
  std::vector<RateLimit> rate_limits_;
  mutable std::vector<double> steps_;      ///< scratch, per-step commands
  mutable std::vector<Vec2> positions_;   ///< p_1..p_N
  mutable std::vector<double> headings_;  ///< theta_0..theta_{N-1} (unwrapped)
  mutable std::vector<Vec2> gradients_;   ///< scratch, dJ/dp_k
};

/// The authors' objective (§6), for `nmpc_reference`:
///   J(u) = sum_{k=1..N} gamma^(k-1) |p_k - g| / d_max, plus gamma^(k-1) (-100)
///          at the first p_k within the goal tolerance (the sum stops there),
///        + 100 for every (k, j) with |p_k - o_j| <= r_R + r_j, k = 1..N.
class NmpcReferenceObjective {
 public:
  NmpcReferenceObjective(const Snapshot& s, int horizon, double gamma, double range);
  int size() const { return 2 * horizon_; }
  double operator()(const double* u) const;
  /// Per-axis bounds of the reference: towards the goal along an axis,
  /// [v_min, v_max] / sqrt(2); away from it, [-v_max, -v_min] / sqrt(2).
  void bounds(const Snapshot& s, std::vector<double>& lower, std::vector<double>& upper) const;

 private:
  int horizon_;
  double dt_;
  Vec2 start_;
  Vec2 goal_;
  double inv_distance_scale_;
  double gamma_;
  double goal_tolerance_;
  std::vector<NmpcDisc> discs_;  ///< radius r_R + r_j
  mutable std::vector<Vec2> positions_;
};

/// The first control u_0 (m/s, world frame) as an action: speed |u_0| along
/// its direction when that lies in the turning window; otherwise the heading
/// is clamped to the window and the speed is u_0's component along it (never
/// negative), so the robot does not move fast in a direction nobody chose.
Action control_to_action(const Snapshot& s, const Vec2& u0);

/// Adds `nmpc` and `nmpc_reference`.
void append_nmpc_planners(std::vector<PlannerInfo>& out);

}  // namespace vomcts
