#pragma once
// The brute-force one-step oracle of the VO planner tests, computed from the
// snapshot alone with none of the library's closed forms: path clearances by
// ternary search along the step (the distance from a point moving on a line
// to a disc centre or to a segment is convex in time), end points directly.
// Shared by escape_test.cpp and mcts_vo_plus_test.cpp.
#include <algorithm>
#include <limits>

#include "core/snapshot.hpp"
#include "planners/vo/velocity_obstacles.hpp"

namespace vomcts::test {

/// Minimum over t in [0, 1] of a convex function, by ternary search.
template <class F>
double convex_min(F f) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 100; ++k) {
    const double a = lo + (hi - lo) / 3.0, b = hi - (hi - lo) / 3.0;
    if (f(a) <= f(b)) hi = b; else lo = a;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

struct Score {
  double clearance = std::numeric_limits<double>::infinity();  ///< path vs bodies and walls
  double margin = std::numeric_limits<double>::infinity();    ///< min(clearance, end point vs inflated discs)
};

/// The one-step score of `a` from the snapshot alone (every obstacle of these
/// snapshots is within the 5 m obstacle range).
inline Score brute_score(const Snapshot& s, const Action& a) {
  const Vec2 p = s.robot.position;
  const Vec2 end = p + a.speed * s.spec().dt * unit(a.heading);
  const auto at = [&](double t) -> Vec2 { return p + t * (end - p); };
  const double r = s.robot.radius;
  Score out;
  double reachable = std::numeric_limits<double>::infinity();
  for (const ObstacleView& o : s.obstacles) {
    const double body = o.radius + r + kVoSlack;
    const double closest = convex_min([&](double t) { return (at(t) - o.position).norm(); });
    out.clearance = std::min(out.clearance, closest - body);
    reachable = std::min(reachable, (end - o.position).norm() - (body + o.max_speed * s.spec().dt));
  }
  for (const Segment& w : s.spec().walls)
    out.clearance = std::min(
        out.clearance,
        convex_min([&](double t) { return distance_to_segment(w, at(t)); }) - (r + kVoSlack));
  out.margin = std::min(out.clearance, reachable);
  return out;
}

}  // namespace vomcts::test
