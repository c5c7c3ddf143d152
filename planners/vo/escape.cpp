#include "planners/vo/escape.hpp"
#include "planners/stat_keys.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vomcts {

EscapeScore escape_score(const VoWorld& world, const Vec2& position, const Action& action,
                         double dt) {
  const Vec2 end = position + action.speed * dt * unit(action.heading);
  const Segment path{position, end};
  double clearance = std::numeric_limits<double>::infinity();
  double reachable = clearance;  // end point vs inflated discs
  for (std::size_t i = 0; i < world.x.size(); ++i) {
    const Vec2 centre(world.x[i], world.y[i]);
    reachable = std::min(reachable, (end - centre).norm() - world.radius[i]);
    clearance = std::min(clearance, distance_to_segment(path, centre) - world.body[i]);
  }
  for (const Segment& wall : world.walls)
    clearance = std::min(clearance, segment_segment_distance(position, end, wall.a, wall.b) -
                                        world.wall_clearance);
  return {clearance, std::min(clearance, reachable)};
}

// Every action's margin is at most
//   U = min( min_i min(d_i + reach - r2_i, d_i - b_i), min_w dist_w - r_w )
// (an end point is at most `reach` farther from p_i than p is; every path
// starts at p). Obstacle i's own terms are at least
// d_i - reach - max(r2_i, b_i), wall w's at least dist_w - reach - r_w. One
// whose lower bound exceeds max(U, 0) is above every margin and has a
// positive clearance, so it is left out; the one attaining U has its lower
// bound strictly below U (reach > 0) and stays. (kEscapeTie of slack keeps
// rounding from dropping one that is level with the bound.)
void keep_binding(const VoWorld& world, const Vec2& p, double reach, VoWorld& binding) {
  double bound = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < world.x.size(); ++i) {
    const double dx = world.x[i] - p.x(), dy = world.y[i] - p.y();
    const double d = std::sqrt(dx * dx + dy * dy);
    bound = std::min({bound, d + reach - world.radius[i], d - world.body[i]});
  }
  for (const Segment& wall : world.walls)
    bound = std::min(bound, distance_to_segment(wall, p) - world.wall_clearance);
  bound = std::max(bound, 0.0) + kEscapeTie;
  binding.clear();
  for (std::size_t i = 0; i < world.x.size(); ++i) {
    // d - reach - max(r2, b) <= bound, without the square root for the many far ones.
    const double dx = world.x[i] - p.x(), dy = world.y[i] - p.y();
    const double keep_within = bound + reach + std::max(world.radius[i], world.body[i]);
    if (dx * dx + dy * dy <= keep_within * keep_within)
      binding.add_obstacle({world.x[i], world.y[i]}, world.radius[i], world.body[i]);
  }
  for (const Segment& wall : world.walls)
    if (distance_to_segment(wall, p) - reach - world.wall_clearance <= bound)
      binding.walls.push_back(wall);
  binding.wall_clearance = world.wall_clearance;
  binding.geometry = world.geometry;
  binding.inside_stops = world.inside_stops;
}

double least_unsafe_actions(const VoWorld& world, const Vec2& position, double heading,
                            const std::vector<double>& offsets, const std::vector<double>& speeds,
                            double dt, EscapeScratch& scratch, std::vector<Action>& out) {
  out.clear();
  scratch.candidates.clear();
  double reach = 0.0;
  for (const double v : speeds) {
    if (v == 0.0) continue;  // standing still is scored once, below
    reach = std::max(reach, std::abs(v) * dt);
    for (const double offset : offsets)
      scratch.candidates.push_back({v, wrap_angle(heading + offset)});
  }
  const VoWorld* scored = &world;
  if (reach > 0.0) {
    keep_binding(world, position, reach, scratch.binding);
    scored = &scratch.binding;
  }
  const double still = escape_score(*scored, position, {0.0, heading}, dt).margin;
  double best = still;
  scratch.margins.clear();
  for (const Action& a : scratch.candidates) {
    const EscapeScore score = escape_score(*scored, position, a, dt);
    // A path that touches a wall or an obstacle as observed is no candidate.
    scratch.margins.push_back(score.clearance > 0.0 ? score.margin
                                                    : -std::numeric_limits<double>::infinity());
    best = std::max(best, scratch.margins.back());
  }
  if (still >= best - kEscapeTie) return best;  // ties go to standing still
  for (std::size_t k = 0; k < scratch.candidates.size(); ++k)
    if (scratch.margins[k] >= best - kEscapeTie) out.push_back(scratch.candidates[k]);
  return best;
}

void add_fallback_stats(const VoHeadings& vo, PlanStats& stats) {
  const bool nothing_safe = !vo.any_safe();
  stats.scalars.set(plan_stat::nothing_safe, nothing_safe ? 1.0 : 0.0);
  stats.scalars.set(plan_stat::escape_actions, static_cast<double>(vo.escape.size()));
  if (nothing_safe && !vo.escape.empty()) stats.scalars.set(plan_stat::escape_margin, vo.escape_margin);
}

}  // namespace vomcts
