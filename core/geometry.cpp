#include "core/geometry.hpp"

#include <algorithm>

namespace vomcts {

namespace {
bool segments_cross(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  const Vec2 r = p1 - p0;
  const Vec2 s = q1 - q0;
  const double denom = cross(r, s);
  if (denom == 0.0) return false;  // parallel: the endpoint distances decide
  const double t = cross(q0 - p0, s) / denom;
  const double u = cross(q0 - p0, r) / denom;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}
}  // namespace

double segment_segment_distance(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  if (segments_cross(p0, p1, q0, q1)) return 0.0;
  const Segment p{p0, p1};
  const Segment q{q0, q1};
  return std::min({distance_to_segment(q, p0), distance_to_segment(q, p1),
                   distance_to_segment(p, q0), distance_to_segment(p, q1)});
}

}  // namespace vomcts
