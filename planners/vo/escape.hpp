#pragma once
// The `escape` fallback for the state Algorithm 1 leaves the robot in when no
// heading is safe (docs/planners.md, "When nothing is safe"): instead of
// standing still (`stop`, the paper), take the least-unsafe action of the
// ordinary action set, the one whose one-step safety margin is largest among
// those that touch nothing as observed.
//
// For a robot at p that moves to p' along the segment [p, p'] in one step,
// every radius with kVoSlack as VoWorld holds them:
//
//   clearance = min over obstacles i and walls w of
//                 min_{x in [p, p']} |x - p_i| - b_i    path vs body as observed,
//                                                       b_i = r_R + r_i + margin
//                 min_{x in [p, p']} dist(x, w) - r_w   path vs wall, r_w = r_R + margin
//   margin    = min(clearance, min over obstacles i of |p' - p_i| - r2_i)
//                                                       end point vs inflated disc,
//                                                       r2_i = b_i + v_max,i t_s
//
// The margin is the quantity VO thresholds at zero: for v_max and the
// backward speed within the turning window, the endpoint VO (with the code's
// inside rule) calls a heading safe exactly when its margin is > 0, so escape
// is VO relaxed to its best reachable level rather than a second notion of
// safety. The clearance is the certain part: a negative one drives into a
// wall or into where an obstacle is now, while a negative margin from an
// inflated disc only says that an obstacle could get there. So a moving
// action is a candidate only when its clearance is > 0 (else a robot pinned
// between an obstacle and a wall would trade a possible collision for a
// certain one), and the least-unsafe candidates are those with the largest
// margin. Standing still (margin min_i (d_i - r2_i) and walls) wins ties.
//
// Static obstacles (v_max,i = 0, r2_i = b_i): standing still's margin is the
// current clearance, and every path starts at p, so no move beats it: among
// static obstacles and walls escape stands still, exactly as stop does.
#include <vector>

#include "core/action.hpp"
#include "core/geometry.hpp"
#include "core/planner.hpp"
#include "planners/vo/velocity_obstacles.hpp"

namespace vomcts {

/// Margins within this of the best count as the best (m).
inline constexpr double kEscapeTie = 1e-9;

/// The two one-step figures above of an action, m.
struct EscapeScore {
  double clearance = 0.0;  ///< path vs bodies as observed and walls
  double margin = 0.0;     ///< min(clearance, end point vs inflated discs)
};

/// Scores `action` for a robot at `position`, with step `dt` (s).
EscapeScore escape_score(const VoWorld& world, const Vec2& position, const Action& action,
                         double dt);

/// Copies into `binding` the obstacles and walls of `world` that can decide
/// the score of an action of reach <= `reach` (m) from `position`: scored on
/// `binding`, every such action has the same margin and a clearance of the
/// same sign (> 0 or not) as on `world`. Near a crowd, a handful remain.
void keep_binding(const VoWorld& world, const Vec2& position, double reach, VoWorld& binding);

/// The least-unsafe actions among standing still and the ordinary action set
/// speeds x wrap(heading + offsets) (speed 0 is standing still, whatever the
/// heading): every moving action with clearance > 0 whose margin is within
/// kEscapeTie of the largest (standing still included), in candidate order
/// (speeds outermost), written to `out`. `out` is left empty when standing
/// still is among the best. Returns the largest margin (m). Deterministic;
/// uses only `scratch`'s storage.
double least_unsafe_actions(const VoWorld& world, const Vec2& position, double heading,
                            const std::vector<double>& offsets, const std::vector<double>& speeds,
                            double dt, EscapeScratch& scratch, std::vector<Action>& out);

/// Adds to `stats.scalars` what happened to this decision's root state:
/// `nothing_safe` (1 when VO left nothing safe at either speed),
/// `escape_actions` (how many least-unsafe actions escape offered, 0 with
/// stop or when standing still was least unsafe) and, when escape ran,
/// `escape_margin` (m).
void add_fallback_stats(const VoHeadings& vo, PlanStats& stats);

}  // namespace vomcts
