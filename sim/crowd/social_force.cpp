#include "sim/crowd/social_force.hpp"

#include <algorithm>
#include <cmath>

namespace vomcts {

namespace {

constexpr double kMass = 80.0;          ///< kg
constexpr double kBody = 1.2e5;         ///< kg/s^2, k
constexpr double kFriction = 2.4e5;     ///< kg/(m s), kappa
constexpr int kCandidates = 24;         ///< nearest bodies an agent feels

/// The pair term of Helbing 2000 for a gap `overlap` = r_sum - d (> 0 when touching).
Vec2 contact_force(const Vec2& n, double overlap, const Vec2& tangent_slip,
                   const SocialForceSettings& s) {
  Vec2 f = s.interaction_strength * std::exp(overlap / s.interaction_range) * n;
  if (overlap > 0.0) f += kBody * overlap * n + kFriction * overlap * tangent_slip;
  return f;
}

bool crosses_a_wall(const Vec2& from, const Vec2& to, const std::vector<Segment>& walls) {
  for (const Segment& w : walls)
    if (segment_segment_distance(from, to, w.a, w.b) <= 0.0) return true;
  return false;
}

}  // namespace

Vec2 social_force_pair(const Vec2& p, double r, const Vec2& v, const Vec2& q, double rq,
                       const Vec2& vq, const SocialForceSettings& s) {
  const Vec2 away = p - q;
  const double d = away.norm();
  if (d <= 0.0 || d > s.neighbor_distance) return Vec2::Zero();
  const Vec2 n = away / d;
  const Vec2 t(-n.y(), n.x());
  // Friction acts against the tangential slip: (v_q - v_p) . t along t.
  return contact_force(n, r + rq - d, (vq - v).dot(t) * t, s);
}

Vec2 social_force_wall(const Vec2& p, double r, const Vec2& v, const Segment& wall,
                       const SocialForceSettings& s) {
  const Vec2 away = p - closest_point(wall, p);
  const double d = away.norm();
  if (d <= 0.0 || d > s.neighbor_distance) return Vec2::Zero();
  const Vec2 n = away / d;
  const Vec2 t(-n.y(), n.x());
  return contact_force(n, r - d, -v.dot(t) * t, s);
}

void social_force_advance(const std::vector<CrowdBody>& bodies, const std::vector<std::uint32_t>& agents,
                          const std::vector<SocialForceSettings>& settings,
                          const std::vector<Vec2>& preferred, const std::vector<Segment>& walls,
                          const NeighbourGrid& grid, double dt, std::vector<Vec2>& end_position,
                          std::vector<Vec2>& end_velocity) {
  const std::size_t n = agents.size();
  end_position.resize(n);
  end_velocity.resize(n);
  if (n == 0) return;
  // Who is an agent here, and where in `agents`.
  std::vector<int> agent_of(bodies.size(), -1);
  for (std::size_t k = 0; k < n; ++k) agent_of[agents[k]] = static_cast<int>(k);
  // Neighbours once per call (bodies move at most a few metres in dt).
  std::vector<std::vector<std::uint32_t>> near(n);
  std::vector<NeighbourGrid::Hit> hits;
  for (std::size_t k = 0; k < n; ++k) {
    const SocialForceSettings& s = settings[k];
    grid.nearest(bodies[agents[k]].position, s.neighbor_distance, kCandidates, agents[k],
                 [&](std::uint32_t j) { return s.sees_robot || !bodies[j].is_robot; }, hits);
    for (const auto& h : hits) near[k].push_back(h.index);
  }
  std::vector<Vec2> x(n), v(n), x_next(n), v_next(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = bodies[agents[k]].position, v[k] = bodies[agents[k]].velocity;
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / kSocialForceStep - 1e-9)));
  const double h = dt / steps;
  for (int step = 0; step < steps; ++step) {
    const double t = step * h;
    for (std::size_t k = 0; k < n; ++k) {
      const SocialForceSettings& s = settings[k];
      const CrowdBody& me = bodies[agents[k]];
      Vec2 f = kMass * (preferred[k] - v[k]) / s.relaxation_time;
      for (const std::uint32_t j : near[k]) {
        const int other = agent_of[j];
        const Vec2 q = other >= 0 ? x[other] : Vec2(bodies[j].position + t * bodies[j].velocity);
        const Vec2 vq = other >= 0 ? v[other] : bodies[j].velocity;
        f += social_force_pair(x[k], me.radius, v[k], q, bodies[j].radius, vq, s);
      }
      for (const Segment& w : walls) f += social_force_wall(x[k], me.radius, v[k], w, s);
      Vec2 vn = v[k] + h * f / kMass;
      const double speed = vn.norm();
      if (speed > s.max_speed) vn *= s.max_speed / speed;
      Vec2 xn = x[k] + h * vn;
      if (crosses_a_wall(x[k], xn, walls)) xn = x[k], vn = Vec2::Zero();
      x_next[k] = xn;
      v_next[k] = vn;
    }
    x.swap(x_next);
    v.swap(v_next);
  }
  end_position = x;
  end_velocity = v;
}

}  // namespace vomcts
