#pragma once
// Planar geometry on Eigen: vectors, angles, segments, discs.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace vomcts {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;
  return a - kPi;
}

/// Signed smallest difference a - b, in (-pi, pi].
inline double angle_diff(double a, double b) { return wrap_angle(a - b); }

inline Vec2 unit(double heading) { return {std::cos(heading), std::sin(heading)}; }

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The one disc-contact convention of the world and every planner: two discs
/// whose centres lie `distance` apart touch, and so collide, when distance <=
/// `contact`, the sum of their radii (closed discs: touching counts, as a
/// Box2D contact does). Squared distances, so hot loops need no sqrt.
constexpr bool discs_touch_squared(double distance_squared, double contact) {
  return distance_squared <= contact * contact;
}
inline bool discs_touch(const Vec2& a, const Vec2& b, double contact) {
  return discs_touch_squared((a - b).squaredNorm(), contact);
}

/// The one obstacle-range convention of the planners: an obstacle is
/// considered when its centre lies within `range` of the robot's, the
/// boundary included; range 0 cuts nothing (every obstacle is considered).
inline bool within_obstacle_range(const Vec2& robot, const Vec2& obstacle, double range) {
  return range <= 0.0 || (obstacle - robot).squaredNorm() <= range * range;
}

/// A wall: a line segment from a to b, in metres.
struct Segment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};

/// Closest point of segment s to point p.
inline Vec2 closest_point(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return s.a;
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return s.a + t * d;
}

inline double distance_to_segment(const Segment& s, const Vec2& p) {
  return (closest_point(s, p) - p).norm();
}

/// Distance between segments p0-p1 and q0-q1 (0 when they cross).
double segment_segment_distance(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1);

/// Axis-aligned map bounds, metres.
struct Bounds {
  Vec2 min = Vec2::Zero();
  Vec2 max = Vec2(10.0, 10.0);
  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }
  double diagonal() const { return (max - min).norm(); }
  /// True when the disc (c, r) lies inside the bounds (touching counts as inside).
  bool contains_disc(const Vec2& c, double r) const {
    return c.x() - r >= min.x() && c.x() + r <= max.x() && c.y() - r >= min.y() &&
           c.y() + r <= max.y();
  }
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  Vec2 clamp(const Vec2& p) const {
    return {std::clamp(p.x(), min.x(), max.x()), std::clamp(p.y(), min.y(), max.y())};
  }
};

}  // namespace vomcts
