#pragma once
// The Dynamic Window Approach (Fox, Burgard & Thrun 1997), the paper's DWA
// baseline (§6). Each step samples (speed, yaw rate) pairs inside the window
// reachable from the current pair, rolls each pair out with the robot's own
// step model, and takes the cheapest collision-free pair. docs/baselines.md
// lists every difference from PythonRobotics and from the authors' adaptation.
#include <vector>

#include "core/params.hpp"
#include "planners/registry.hpp"

namespace vomcts {

/// Which cost ranks the rollouts.
enum class DwaCost {
  classic,    ///< heading error + speed + 1 / clearance (PythonRobotics), disc and wall clearance
  reference,  ///< the authors' code (§6): end distance to goal, +100 on a predicted collision
};

/// Settings of the `dwa` planner. The classic fields apply to `cost: classic`;
/// `cost: reference` uses the constants of the authors' code (see dwa.cpp).
struct DwaSettings {
  DwaCost cost = DwaCost::classic;
  double max_accel = 0.4;            ///< m/s^2; the speed window is v +- max_accel t_s
  double max_yaw_accel = 3.8;        ///< rad/s^2; the yaw-rate window is w +- max_yaw_accel t_s
  double speed_resolution = 0.05;    ///< m/s between sampled speeds
  double yaw_rate_resolution = 0.1;  ///< rad/s between sampled yaw rates
  double prediction_time = 3.0;      ///< s of rollout (rounded to whole steps of t_s)
  double heading_gain = 0.15;        ///< per rad of heading error at the rollout's end
  double speed_gain = 1.0;           ///< per m/s below the robot's maximum speed
  double obstacle_gain = 0.1;        ///< per 1/m of minimum clearance
  double safety_margin = 0.0;        ///< m; a rollout is infeasible when its clearance is <= this
  double inflation_time = 3.0;       ///< s; obstacles grow by v_max,j min(t, this) along a rollout
  double stuck_speed = 0.001;        ///< m/s; below it (chosen and current) the stuck rule turns

  static DwaSettings from(const Params& params);
};

/// The parameter declarations of `dwa`.
std::vector<ParamSpec> dwa_param_specs();

/// Adds the `dwa` planner family.
void append_dwa_planners(std::vector<PlannerInfo>& out);

}  // namespace vomcts
