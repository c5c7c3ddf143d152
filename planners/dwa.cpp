#include "planners/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/kinematics.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {

namespace {

// The authors' adaptation (§6, EnvConfig of their code): acceleration limits,
// resolutions, rollout length and cost constants of `cost: reference`.
constexpr double kReferenceMaxAccel = 6.0;                   // m/s^2
constexpr double kReferenceMaxYawAccel = 40.0 * kPi / 180.0;  // rad/s^2 (0.698)
constexpr double kReferenceSpeedResolution = 0.1;            // m/s
constexpr double kReferenceYawDivisions = 11.0;              // resolution = omega_max / 11
constexpr int kReferenceRolloutSteps = 101;                  // "while time <= 100 dt"
constexpr double kReferencePenalty = 100.0;                  // any predicted collision
constexpr double kReferenceGoalCost = -100.0;                // rollout ends on the goal

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// The (speed, yaw rate) window: the robot's limits intersected with what the
/// acceleration limits reach from the current pair within one step.
struct Window {
  double v_lo = 0.0, v_hi = 0.0;  ///< m/s
  double w_lo = 0.0, w_hi = 0.0;  ///< rad/s
};

Window dynamic_window(const RobotState& robot, double yaw_rate, double dt, double max_accel,
                      double max_yaw_accel) {
  Window w;
  w.v_lo = std::max(robot.min_speed, robot.speed - max_accel * dt);
  w.v_hi = std::min(robot.max_speed, robot.speed + max_accel * dt);
  w.w_lo = std::max(-robot.max_turn_rate, yaw_rate - max_yaw_accel * dt);
  w.w_hi = std::min(robot.max_turn_rate, yaw_rate + max_yaw_accel * dt);
  // A current pair outside the limits (e.g. a speed set by a different
  // planner) can leave the window empty: fall back to the nearest limit.
  if (w.v_lo > w.v_hi) w.v_lo = w.v_hi = std::clamp(robot.speed, robot.min_speed, robot.max_speed);
  if (w.w_lo > w.w_hi)
    w.w_lo = w.w_hi = std::clamp(yaw_rate, -robot.max_turn_rate, robot.max_turn_rate);
  return w;
}

/// lo, lo + res, ... up to hi, and hi itself: both window edges are sampled.
std::vector<double> inclusive_grid(double lo, double hi, double res) {
  std::vector<double> v;
  const int n = static_cast<int>(std::floor((hi - lo) / res + 1e-9));
  for (int i = 0; i <= n; ++i) v.push_back(lo + i * res);
  if (hi - v.back() > 1e-9 * std::max(1.0, std::abs(hi))) v.push_back(hi);
  return v;
}

/// numpy.arange(lo, hi, step): ceil((hi - lo) / step) values, hi excluded.
/// This is how the authors' code loses v = 0.3 (§6).
std::vector<double> numpy_arange(double lo, double hi, double step) {
  std::vector<double> v;
  const double n = std::ceil((hi - lo) / step);
  for (int i = 0; i < static_cast<int>(n); ++i) v.push_back(lo + i * step);
  return v;
}

/// Surface gap between the robot disc swept from a to b and every obstacle
/// disc, each grown by `growth` (s) times its maximum speed, and every wall
/// (negative when they overlap).
double swept_clearance(const Snapshot& s, const Vec2& a, const Vec2& b, double growth) {
  const double r = s.robot.radius;
  const Segment path{a, b};
  double c = kInfinity;
  for (const ObstacleView& o : s.obstacles)
    c = std::min(c, distance_to_segment(path, o.position) - r - o.radius - growth * o.max_speed);
  for (const Segment& w : s.spec().walls)
    c = std::min(c, segment_segment_distance(a, b, w.a, w.b) - r);
  return c;
}

/// The reference's collision test of one predicted point: within r_R + r_i of
/// an obstacle centre, or the robot disc touching a wall or leaving the map.
bool reference_point_collides(const Snapshot& s, const Vec2& p) {
  const double r = s.robot.radius;
  for (const ObstacleView& o : s.obstacles)
    if (discs_touch(p, o.position, r + o.radius)) return true;
  if (!s.spec().map.contains_disc(p, r)) return true;
  for (const Segment& w : s.spec().walls)
    if (distance_to_segment(w, p) <= r) return true;
  return false;
}

/// One evaluated (speed, yaw rate) pair.
struct Candidate {
  double speed = 0.0;                ///< m/s
  double yaw_rate = 0.0;             ///< rad/s
  double cost = kInfinity;
  double clearance = kInfinity;      ///< m, minimum over the swept rollout (classic)
  double first_clearance = kInfinity;  ///< m, over the first step, grown obstacles (fallback)
  double first_contact = kInfinity;    ///< m, over the first step, obstacles as seen (fallback)
  bool feasible = true;
};

/// Order of the boxed-in fallback: a first step that touches nothing beats
/// one that does; then the larger first-step clearance wins.
double fallback_rank(const Candidate& c) {
  return c.first_contact > 0.0 ? c.first_clearance : -1e6 + c.first_contact;
}

class DwaPlanner final : public Planner {
 public:
  explicit DwaPlanner(const DwaSettings& settings) : settings_(settings) {}
  const std::string& name() const override { return name_; }
  void reset() override { yaw_rate_ = 0.0; }

  /// Its native form is the unicycle (Fox, Burgard, Thrun 1997): the window
  /// is then the robot's own (scenario limits, current v and omega), the
  /// rollouts follow exact arcs, and diff_drive keeps the wheel-feasible pairs.
  bool supports(Kinematics) const override { return true; }

  PlanResult plan(const Snapshot& s, Rng&) override {
    const bool classic = settings_.cost == DwaCost::classic;
    const double dt = s.spec().dt;
    const RobotLimits& limits = s.spec().robot_limits;
    arc_ = limits.model != Kinematics::heading_jump;
    const Window win =
        arc_ ? robot_window(s, classic)
        : classic ? dynamic_window(s.robot, yaw_rate_, dt, settings_.max_accel, settings_.max_yaw_accel)
                  : dynamic_window(s.robot, yaw_rate_, dt, kReferenceMaxAccel, kReferenceMaxYawAccel);
    const std::vector<double> speeds =
        classic ? inclusive_grid(win.v_lo, win.v_hi, settings_.speed_resolution)
                : numpy_arange(win.v_lo, win.v_hi, kReferenceSpeedResolution);
    const std::vector<double> yaw_rates =
        classic ? inclusive_grid(win.w_lo, win.w_hi, settings_.yaw_rate_resolution)
                : numpy_arange(win.w_lo, win.w_hi, s.robot.max_turn_rate / kReferenceYawDivisions);

    // The reference keeps the last minimum of equal costs ("min_cost >=
    // final_cost"); both modes do, so ties break the same way.
    Candidate best;  // speed 0, yaw rate 0 when there is no candidate at all
    Candidate fallback;
    fallback.first_clearance = fallback.first_contact = -kInfinity;
    int feasible = 0;
    for (const double v : speeds) {
      for (const double w : yaw_rates) {
        if (limits.model == Kinematics::diff_drive &&
            enforce_limits(command(s, v, w), s.robot, limits, dt).clamped)
          continue;  // the box holds (v, omega) pairs no pair of wheel speeds reaches
        const Candidate c = classic ? evaluate_classic(s, v, w) : evaluate_reference(s, v, w);
        if (c.feasible) {
          ++feasible;
          if (c.cost <= best.cost) best = c;
        } else if (fallback_rank(c) >= fallback_rank(fallback)) {
          fallback = c;
        }
      }
    }
    // Every rollout collides (the robot is boxed in or already touching):
    // take the pair whose first step leaves the most room, touching nothing
    // as it is seen if that is possible.
    const bool boxed_in = feasible == 0 && !speeds.empty() && !yaw_rates.empty();
    if (boxed_in) best = fallback;

    // Stuck rule (PythonRobotics): standing still and choosing to stay still
    // means the goal direction is blocked; turn as fast as the window allows.
    bool stuck = false;
    if (classic && std::abs(best.speed) < settings_.stuck_speed &&
        std::abs(s.robot.speed) < settings_.stuck_speed) {
      best.yaw_rate = win.w_lo;
      stuck = true;
    }

    yaw_rate_ = best.yaw_rate;
    PlanResult r;
    if (arc_) {
      // The stuck rule's turn and the empty-window fallback may lie outside
      // what the wheels reach: the world's clamp gives the nearest command.
      r.action = enforce_limits(command(s, best.speed, best.yaw_rate), s.robot, limits, dt).executed;
    } else {
      r.action.speed = best.speed;
      r.action.heading = wrap_angle(s.robot.heading + best.yaw_rate * dt);
    }
    auto& sc = r.stats.scalars;
    sc.set(plan_stat::candidates, static_cast<double>(speeds.size() * yaw_rates.size()));
    sc.set(plan_stat::feasible, feasible);
    sc.set(plan_stat::cost, std::isfinite(best.cost) ? best.cost : 0.0);
    sc.set(plan_stat::yaw_rate, best.yaw_rate);
    sc.set(plan_stat::stuck, stuck ? 1.0 : 0.0);
    sc.set(plan_stat::boxed_in, boxed_in ? 1.0 : 0.0);
    if (classic) sc.set(plan_stat::clearance, std::isfinite(best.clearance) ? best.clearance : -1.0);
    return r;
  }

 private:
  /// The rate model's command for a (v, omega) pair.
  static Action command(const Snapshot& s, double v, double w) {
    if (s.spec().robot_limits.model == Kinematics::diff_drive) {
      const WheelSpeeds wheels = wheel_speeds({v, w}, s.spec().robot_limits.wheel_base);
      return Action::wheels(wheels.left, wheels.right);
    }
    return Action::unicycle(v, w);
  }

  /// The robot's own dynamic window: its limits and current (v, omega); an
  /// unlimited acceleration of the scenario leaves the planner's (classic) or
  /// the reference's constants in charge. diff_drive: the box of the wheel
  /// limits, |dv| <= a_w t_s and |d omega| <= 2 a_w t_s / b (plan() then drops
  /// the pairs the wheels cannot reach).
  Window robot_window(const Snapshot& s, bool classic) const {
    const RobotLimits& k = s.spec().robot_limits;
    const double dt = s.spec().dt;
    double accel = classic ? settings_.max_accel : kReferenceMaxAccel;
    double yaw_accel = classic ? settings_.max_yaw_accel : kReferenceMaxYawAccel;
    if (k.model == Kinematics::unicycle) {
      if (k.max_accel != kNoLimit) accel = k.max_accel;
      if (k.max_angular_accel != kNoLimit) yaw_accel = k.max_angular_accel;
    } else if (k.max_wheel_accel != kNoLimit) {
      accel = k.max_wheel_accel;
      yaw_accel = 2.0 * k.max_wheel_accel / k.wheel_base;
    }
    const RateWindow v = rate_window(s.robot.speed, s.robot.min_speed, s.robot.max_speed, accel * dt);
    const RateWindow w = rate_window(s.robot.turn_rate, -s.robot.max_turn_rate, s.robot.max_turn_rate,
                                     yaw_accel * dt);
    return {v.lo, v.hi, w.lo, w.hi};
  }

  /// One predicted step of (v, w): heading_jump turns by w t_s, then drives
  /// v t_s straight (the world's step model); a rate model drives the arc.
  void advance(Vec2& p, double& h, double v, double w, double dt) const {
    if (arc_) {
      advance_on_arc(p, h, {v, w}, dt, false);
    } else {
      h += w * dt;
      p += v * dt * unit(h);
    }
  }

  /// swept_clearance over one predicted step from (p, h): the straight step,
  /// or the arc as four chords (a chord of at most 1/4 of the step's turn).
  double step_clearance(const Snapshot& s, const Vec2& p, double h, double v, double w, double dt,
                        double growth) const {
    if (!arc_) return swept_clearance(s, p, p + v * dt * unit(h + w * dt), growth);
    constexpr int kChords = 4;
    double c = kInfinity;
    Vec2 a = p;
    double ha = h;
    for (int i = 0; i < kChords; ++i) {
      Vec2 b = a;
      advance_on_arc(b, ha, {v, w}, dt / kChords, false);
      c = std::min(c, swept_clearance(s, a, b, growth));
      a = b;
    }
    return c;
  }

  /// Rolls (v, w) out over the prediction horizon with the robot's step model:
  /// each step the heading turns by w t_s, then the robot drives v t_s straight.
  Candidate evaluate_classic(const Snapshot& s, double v, double w) const {
    const double dt = s.spec().dt;
    const int steps = std::max(1, static_cast<int>(std::lround(settings_.prediction_time / dt)));
    const Vec2& goal = s.spec().goal;
    Candidate c;
    c.speed = v;
    c.yaw_rate = w;
    Vec2 p = s.robot.position;
    double h = s.robot.heading;
    bool reached = false;
    for (int k = 0; k < steps && !reached; ++k) {
      // Obstacles are held where they are seen, grown by how far they could
      // have walked by the end of this step, up to inflation_time.
      const double growth = std::min((k + 1) * dt, settings_.inflation_time);
      c.clearance = std::min(c.clearance, step_clearance(s, p, h, v, w, dt, growth));
      if (k == 0) {
        c.first_clearance = c.clearance;
        c.first_contact = step_clearance(s, p, h, v, w, dt, 0.0);
      }
      advance(p, h, v, w, dt);
      // A rollout that enters the goal region ends there: what it would do
      // after arriving must not count against it.
      reached = goal_reached(s.spec().reward, p, goal);
    }
    c.feasible = c.clearance > settings_.safety_margin;
    // Heading error on the unwrapped heading: the goal direction is taken in
    // the turn nearest the start heading, so a rollout that loops round
    // (|w| t_s up to 1.9 rad a step makes 3-step loops) is charged for the
    // loop instead of being rewarded for ending up facing the goal again.
    const Vec2 to_goal = goal - p;
    const double goal_direction =
        s.robot.heading + angle_diff(std::atan2(to_goal.y(), to_goal.x()), s.robot.heading);
    const double heading_error = reached ? 0.0 : std::abs(goal_direction - h);
    c.cost = settings_.heading_gain * heading_error +
             settings_.speed_gain * (s.robot.max_speed - v) +
             settings_.obstacle_gain / std::max(c.clearance, 1e-9);
    return c;
  }

  /// The reference's rollout: 101 steps; cost = distance of the last point to
  /// the goal (-100 when it is on the goal) + 100 when any point, the start
  /// included, collides. Never infeasible: collisions only cost.
  Candidate evaluate_reference(const Snapshot& s, double v, double w) const {
    const double dt = s.spec().dt;
    Candidate c;
    c.speed = v;
    c.yaw_rate = w;
    Vec2 p = s.robot.position;
    double h = s.robot.heading;
    bool collides = reference_point_collides(s, p);
    for (int k = 0; k < kReferenceRolloutSteps; ++k) {
      advance(p, h, v, w, dt);
      collides = collides || reference_point_collides(s, p);
    }
    const double distance = (s.spec().goal - p).norm();
    c.cost = distance < s.spec().reward.goal_tolerance ? kReferenceGoalCost : distance;
    if (collides) c.cost += kReferencePenalty;
    return c;
  }

  std::string name_ = "dwa";
  DwaSettings settings_;
  double yaw_rate_ = 0.0;  ///< rad/s, the pair chosen last step: the window's centre
  bool arc_ = false;       ///< this step's robot is a rate model (unicycle, diff_drive)
};

}  // namespace

std::vector<ParamSpec> dwa_param_specs() {
  const DwaSettings d;
  return {
      ParamSpec::choice("cost", "classic", {"classic", "reference"},
                        "classic: heading + speed + 1/clearance; reference: the authors' code (§6)"),
      ParamSpec::real("max_accel", d.max_accel, 0.0, 100.0,
                      "m/s^2, speed change per second (classic); 0.4 = no speed inertia"),
      ParamSpec::real("max_yaw_accel", d.max_yaw_accel, 0.0, 100.0,
                      "rad/s^2, yaw-rate change per second (classic); 3.8 = no turn inertia"),
      ParamSpec::real("speed_resolution", d.speed_resolution, 1e-3, 1.0,
                      "m/s between sampled speeds (classic)"),
      ParamSpec::real("yaw_rate_resolution", d.yaw_rate_resolution, 1e-3, 4.0,
                      "rad/s between sampled yaw rates (classic)"),
      ParamSpec::real("prediction_time", d.prediction_time, 0.0, 1000.0,
                      "s of rollout, whole steps of t_s, at least one (classic)"),
      ParamSpec::real("heading_gain", d.heading_gain, 0.0, 1e6,
                      "cost per rad of heading error at the rollout's end (classic)"),
      ParamSpec::real("speed_gain", d.speed_gain, 0.0, 1e6,
                      "cost per m/s below the maximum speed (classic)"),
      ParamSpec::real("obstacle_gain", d.obstacle_gain, 0.0, 1e6,
                      "cost per 1/m of minimum clearance to obstacle discs and walls (classic)"),
      ParamSpec::real("safety_margin", d.safety_margin, 0.0, 10.0,
                      "m; rollouts with clearance <= this are infeasible (classic)"),
      ParamSpec::real("inflation_time", d.inflation_time, 0.0, 1000.0,
                      "s; obstacle discs grow by max speed x min(t, this) along the rollout (classic)"),
      ParamSpec::real("stuck_speed", d.stuck_speed, 0.0, 1.0,
                      "m/s; chosen and current speed below it: turn in place (classic)"),
  };
}

DwaSettings DwaSettings::from(const Params& p) {
  DwaSettings s;
  s.cost = p.text("cost") == "reference" ? DwaCost::reference : DwaCost::classic;
  s.max_accel = p.real("max_accel");
  s.max_yaw_accel = p.real("max_yaw_accel");
  s.speed_resolution = p.real("speed_resolution");
  s.yaw_rate_resolution = p.real("yaw_rate_resolution");
  s.prediction_time = p.real("prediction_time");
  s.heading_gain = p.real("heading_gain");
  s.speed_gain = p.real("speed_gain");
  s.obstacle_gain = p.real("obstacle_gain");
  s.safety_margin = p.real("safety_margin");
  s.inflation_time = p.real("inflation_time");
  s.stuck_speed = p.real("stuck_speed");
  return s;
}

void append_dwa_planners(std::vector<PlannerInfo>& out) {
  out.push_back({"dwa", "dynamic window approach: sampled (speed, yaw rate) rollouts (§6)",
                 dwa_param_specs(), [](const Params& p) {
                   return std::make_unique<DwaPlanner>(DwaSettings::from(p));
                 }});
}

}  // namespace vomcts
