#pragma once
// Sets of headings on the circle, as sorted lists of disjoint closed
// AngleIntervals (core/planner.hpp), built by cutting open forbidden arcs out
// of a turning window. The arithmetic runs in the window's own coordinate
// x = heading - window start, in [0, width], so wrap-around at +-pi never
// reaches a comparison.
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "core/planner.hpp"
#include "core/rng.hpp"

namespace vomcts {

/// Safe intervals narrower than this (rad) are dropped: they are what is left
/// between two forbidden arcs that touch, or rounding slivers.
inline constexpr double kMinSafeWidth = 1e-9;

/// The headings the robot can turn to in one step: center +- half_width.
struct HeadingWindow {
  double center = 0.0;      ///< rad, the current heading
  double half_width = 0.0;  ///< rad, omega_max t_s; >= pi means the whole circle
  bool full_circle() const { return half_width >= kPi; }
};

/// Angle wrapped to [0, 2 pi).
inline double wrap_positive(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a >= kTwoPi ? 0.0 : a;
}

/// Cuts open forbidden arcs out of a window and reports what is left.
/// Holds its scratch storage, so reusing one builder allocates nothing once
/// warmed up.
class SafeSetBuilder {
 public:
  /// Starts a new set: the whole window is safe.
  void reset(const HeadingWindow& window);
  /// Forbids the open arc (center - half_width, center + half_width), rad.
  /// half_width >= pi forbids every heading.
  void forbid(double center, double half_width);
  /// Forbids every heading (the robot is inside an inflated disc or a wall).
  void forbid_all() { all_forbidden_ = true; }
  bool all_forbidden() const { return all_forbidden_; }
  /// True when some forbidden arc cut into the window.
  bool constrained() const { return all_forbidden_ || !cuts_.empty(); }
  /// Writes the safe set to `out` (cleared first): sorted by lo, disjoint,
  /// each at least kMinSafeWidth long (a zero-width window gives its one
  /// heading as [h, h] when safe), lo in [-pi, pi), hi = lo + length.
  void finish(std::vector<AngleInterval>& out);
  /// Makes room for `arcs` forbid() calls, so that building allocates nothing.
  /// (An arc may split in two at the window's ends.)
  void reserve(std::size_t arcs) { cuts_.reserve(2 * arcs); }

 private:
  void add_cut(double x0, double x1);
  double start_ = 0.0;  ///< rad, heading at x = 0
  double width_ = 0.0;  ///< rad, window width (2 pi for the full circle)
  bool full_ = false;
  bool all_forbidden_ = false;
  std::vector<std::pair<double, double>> cuts_;  ///< forbidden, window coordinates
};

/// True when `heading` lies in one of `set` (within `tolerance` rad of it).
bool interval_contains(const AngleInterval& interval, double heading, double tolerance = 0.0);
bool set_contains(const std::vector<AngleInterval>& set, double heading, double tolerance = 0.0);

/// Total length of the set, rad.
double set_length(const std::vector<AngleInterval>& set);

/// The heading `offset` rad into the set, walking its intervals in order
/// (offset in [0, set_length(set)]); the set must not be empty.
double heading_at(const std::vector<AngleInterval>& set, double offset);

/// A heading drawn uniformly over the set (by length); the set must not be empty.
inline double sample_in_set(const std::vector<AngleInterval>& set, Rng& rng) {
  return heading_at(set, rng.uniform() * set_length(set));
}

/// Appends `count` headings spread over the set: each interval receives a
/// share of `count` in proportion to its length (rounded cumulatively, so the
/// shares add up to `count` and each is within one of its exact share),
/// placed at the centres of equal sub-arcs of the interval so that none sits
/// on a forbidden boundary.
/// Headings are wrapped to (-pi, pi].
void spread_headings(const std::vector<AngleInterval>& set, int count, std::vector<double>& out);

}  // namespace vomcts
