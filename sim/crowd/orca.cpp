#include "sim/crowd/orca.hpp"

#include <algorithm>
#include <cmath>

namespace vomcts {

namespace {

/// Below this, two half-plane boundaries count as parallel.
constexpr double kParallel = 1e-10;

Vec2 perp(const Vec2& n) { return {-n.y(), n.x()}; }

/// Optimum on the boundary of plane i, subject to planes [0, i) and the speed
/// disc of radius `speed`. The boundary is {offset n + t d}, d = perp(n); each
/// earlier plane cuts the interval of t. `direction`: maximise v . opt
/// (opt unit) instead of minimising |v - opt|.
bool on_boundary(const std::vector<HalfPlane>& planes, std::size_t i, double speed, const Vec2& opt,
                 bool direction, Vec2& result) {
  const Vec2 n = planes[i].normal;
  const Vec2 q = planes[i].offset * n;
  const Vec2 d = perp(n);
  // q . d = 0, so the line meets the disc where t^2 <= speed^2 - offset^2.
  const double disc = speed * speed - planes[i].offset * planes[i].offset;
  if (disc < 0.0) return false;
  double lo = -std::sqrt(disc), hi = std::sqrt(disc);
  for (std::size_t j = 0; j < i; ++j) {
    const double denom = planes[j].normal.dot(d);
    const double numer = planes[j].offset - planes[j].normal.dot(q);
    if (std::abs(denom) <= kParallel) {
      if (numer < 0.0) return false;  // parallel and on the wrong side
      continue;
    }
    const double t = numer / denom;
    if (denom > 0.0) hi = std::min(hi, t);
    else lo = std::max(lo, t);
    if (lo > hi) return false;
  }
  if (direction) {
    result = q + (opt.dot(d) > 0.0 ? hi : lo) * d;
  } else {
    result = q + std::clamp(d.dot(opt - q), lo, hi) * d;
  }
  return true;
}

/// Incremental 2-D linear program (the paper's Section 5.2, Seidel's method in
/// a fixed order): returns the index of the first plane it cannot satisfy
/// together with the earlier ones, or planes.size(); `result` is then the
/// optimum of the planes before that index.
std::size_t solve_2d(const std::vector<HalfPlane>& planes, double speed, const Vec2& opt,
                     bool direction, Vec2& result) {
  if (direction) result = opt * speed;
  else if (opt.squaredNorm() > speed * speed) result = opt.normalized() * speed;
  else result = opt;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (planes[i].normal.dot(result) <= planes[i].offset) continue;
    const Vec2 kept = result;
    if (!on_boundary(planes, i, speed, opt, direction, result)) {
      result = kept;
      return i;
    }
  }
  return planes.size();
}

/// The 3-D program of the paper for an infeasible set: keeps the first `hard`
/// planes and minimises the largest violation t of the others. For a fixed
/// plane i at the current worst violation, "violation of j <= violation of i"
/// is the half-plane (n_j - n_i) . v <= b_j - b_i, and lowering i's violation
/// is maximising v . (-n_i): a 2-D program again.
void solve_3d(const std::vector<HalfPlane>& planes, std::size_t hard, std::size_t begin,
              double speed, Vec2& result, std::vector<HalfPlane>& projected) {
  double worst = 0.0;
  for (std::size_t i = begin; i < planes.size(); ++i) {
    if (planes[i].normal.dot(result) - planes[i].offset <= worst) continue;
    projected.assign(planes.begin(), planes.begin() + static_cast<std::ptrdiff_t>(hard));
    for (std::size_t j = hard; j < i; ++j) {
      const Vec2 n = planes[j].normal - planes[i].normal;
      const double len = n.norm();
      // Same direction: j holds wherever i's violation is not above j's (j < i
      // was already brought to `worst`), so it adds nothing.
      if (len <= kParallel) continue;
      projected.push_back({n / len, (planes[j].offset - planes[i].offset) / len});
    }
    const Vec2 kept = result;
    // Infeasible only through rounding: keep the previous answer then.
    if (solve_2d(projected, speed, -planes[i].normal, true, result) < projected.size()) result = kept;
    worst = planes[i].normal.dot(result) - planes[i].offset;
  }
}

/// Orca::solve with the 3-D program's planes in `scratch` (reused across calls).
Vec2 solve_lp(const std::vector<HalfPlane>& planes, std::size_t hard, double max_speed,
              const Vec2& preferred, std::vector<HalfPlane>& scratch) {
  Vec2 v;
  const std::size_t fail = solve_2d(planes, max_speed, preferred, false, v);
  if (fail < planes.size()) solve_3d(planes, fail < hard ? 0 : hard, fail, max_speed, v, scratch);
  return v;
}

}  // namespace

Vec2 Orca::solve(const std::vector<HalfPlane>& planes, std::size_t hard, double max_speed,
                 const Vec2& preferred) {
  std::vector<HalfPlane> scratch;
  return solve_lp(planes, hard, max_speed, preferred, scratch);
}

HalfPlane orca_half_plane(const CrowdBody& a, const CrowdBody& b, double share, double tau,
                          double dt) {
  const Vec2 rel_p = b.position - a.position;
  const Vec2 rel_v = a.velocity - b.velocity;
  const double dist_sq = rel_p.squaredNorm();
  const double r = a.radius + b.radius;
  const double r_sq = r * r;
  // u: the smallest change of the relative velocity that leaves the velocity
  // obstacle VO(tau) (a cone from the origin around rel_p, cut off by the disc
  // of radius r / tau at rel_p / tau); outward: the VO boundary's outer normal there.
  Vec2 u, outward;
  if (dist_sq > r_sq) {
    const Vec2 w = rel_v - rel_p / tau;  // from the cut-off disc's centre
    const double w_sq = w.squaredNorm();
    const double along = w.dot(rel_p);
    if (along < 0.0 && along * along > r_sq * w_sq) {
      // Nearest boundary point on the cut-off arc.
      const double w_len = std::sqrt(w_sq);
      outward = w / w_len;
      u = (r / tau - w_len) * outward;
    } else {
      // Nearest boundary point on a leg: rel_p turned by +-asin(r / |rel_p|).
      const double leg = std::sqrt(dist_sq - r_sq);
      Vec2 dir;
      if (cross(rel_p, w) > 0.0) {  // left leg; the cone lies clockwise of it
        dir = Vec2(rel_p.x() * leg - rel_p.y() * r, rel_p.x() * r + rel_p.y() * leg) / dist_sq;
        outward = perp(dir);
      } else {  // right leg; the cone lies counter-clockwise of it
        dir = Vec2(rel_p.x() * leg + rel_p.y() * r, -rel_p.x() * r + rel_p.y() * leg) / dist_sq;
        outward = -perp(dir);
      }
      u = rel_v.dot(dir) * dir - rel_v;
    }
  } else {
    // Already overlapping: leave the overlap within one update period.
    const Vec2 w = rel_v - rel_p / dt;
    const double w_len = w.norm();
    outward = w_len > 0.0 ? Vec2(w / w_len)
                          : (dist_sq > 0.0 ? Vec2(-rel_p / std::sqrt(dist_sq)) : Vec2(Vec2::UnitX()));
    u = (r / dt - w_len) * outward;
  }
  // Allowed: (v - (v_a + share u)) . outward >= 0.
  return {-outward, -outward.dot(a.velocity + share * u)};
}

void Orca::velocities(const std::vector<CrowdBody>& bodies, const std::vector<std::uint32_t>& agents,
                      const std::vector<OrcaSettings>& settings, const std::vector<Vec2>& preferred,
                      const std::vector<Segment>& walls, const NeighbourGrid& grid, double dt,
                      std::vector<Vec2>& out) {
  out.resize(agents.size());
  for (std::size_t k = 0; k < agents.size(); ++k) {
    const std::uint32_t self = agents[k];
    const OrcaSettings& s = settings[k];
    CrowdBody a = bodies[self];
    a.radius += s.safety_margin;
    planes_.clear();
    // Walls. The segment is convex and c its point nearest the centre p, so it
    // lies beyond the line through c normal to n = (c - p) / d. A velocity with
    // v . n <= (d - r) / tau keeps the disc on this side of that line for tau
    // seconds: a conservative half-plane inside the wall's velocity obstacle.
    // tau is at least dt, as the update holds a velocity for dt.
    const double tau_obst = std::max(s.time_horizon_obst, dt);
    const double reach = tau_obst * s.max_speed + a.radius;
    for (const Segment& wall : walls) {
      const Vec2 c = closest_point(wall, a.position);
      const Vec2 to = c - a.position;
      const double d = to.norm();
      if (d > reach || d <= 0.0) continue;
      const Vec2 n = to / d;
      // Overlapping already: move out within one period.
      planes_.push_back({n, d > a.radius ? (d - a.radius) / tau_obst : (d - a.radius) / dt});
    }
    const std::size_t hard = planes_.size();
    grid.nearest(a.position, s.neighbor_distance, s.max_neighbors, self,
                 [&](std::uint32_t j) { return s.sees_robot || !bodies[j].is_robot; }, hits_);
    for (const NeighbourGrid::Hit& h : hits_) {
      const CrowdBody& b = bodies[h.index];
      const double theirs = b.is_robot ? s.robot_responsibility : b.responsibility;
      planes_.push_back(orca_half_plane(a, b, 1.0 - theirs, s.time_horizon, dt));
    }
    out[k] = solve_lp(planes_, hard, s.max_speed, preferred[k], projected_);
  }
}

}  // namespace vomcts
