#include "planners/vo/velocity_obstacles.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "planners/vo/escape.hpp"

namespace vomcts {

VoGeometry vo_geometry_from_string(const std::string& name) {
  if (name == "endpoint") return VoGeometry::endpoint;
  if (name == "cone") return VoGeometry::cone;
  throw Error(detail::concat("vo_geometry: '", name, "' is not one of endpoint | cone"));
}

std::string to_string(VoGeometry geometry) {
  return geometry == VoGeometry::cone ? "cone" : "endpoint";
}

std::string to_string(VoFallback fallback) {
  return fallback == VoFallback::escape ? "escape" : "stop";
}

VoFallback vo_fallback_from_string(const std::string& name) {
  if (name == "stop") return VoFallback::stop;
  if (name == "escape") return VoFallback::escape;
  throw Error(detail::concat("vo_fallback: '", name, "' is not one of stop | escape"));
}

std::vector<ParamSpec> vo_param_specs() {
  const VoSettings d;  // the defaults, stated once in velocity_obstacles.hpp
  return {
      ParamSpec::choice("vo_geometry", to_string(d.geometry), {"endpoint", "cone"},
                        "VO: endpoint (the authors' code) or cone (the paper's text)"),
      ParamSpec::real("safety_margin", d.safety_margin, 0.0, 10.0,
                      "VO: m added to every inflated radius and to the wall clearance"),
      ParamSpec::real("obstacle_range", d.obstacle_range, 0.0, 1e6,
                      "m: obstacles farther from the robot are left out of the model and VO (0: none left out)"),
      ParamSpec::boolean("vo_inside_stops", d.inside_stops,
                         "VO endpoint: robot inside an inflated disc -> nothing safe "
                         "(Algorithm 1) instead of the code's end-point test"),
      ParamSpec::choice("vo_fallback", to_string(d.fallback), {"stop", "escape"},
                        "VO, nothing safe: stop (Algorithm 1, the paper) or escape (the "
                        "least-unsafe actions: largest one-step margin)"),
  };
}

VoSettings vo_settings_from(const Params& p) {
  VoSettings s;
  s.geometry = vo_geometry_from_string(p.text("vo_geometry"));
  s.safety_margin = p.real("safety_margin");
  s.obstacle_range = p.real("obstacle_range");
  s.inside_stops = p.boolean("vo_inside_stops");
  s.fallback = vo_fallback_from_string(p.text("vo_fallback"));
  return s;
}

void VoWorld::clear() {
  x.clear();
  y.clear();
  radius.clear();
  body.clear();
  walls.clear();
}

void VoWorld::reserve(std::size_t obstacles, std::size_t wall_count) {
  x.reserve(obstacles);
  y.reserve(obstacles);
  radius.reserve(obstacles);
  body.reserve(obstacles);
  walls.reserve(wall_count);
}

void VoWorld::add_obstacle(const Vec2& centre, double inflated_radius, double body_radius) {
  x.push_back(centre.x());
  y.push_back(centre.y());
  radius.push_back(inflated_radius);
  body.push_back(body_radius);
}

void VoWorld::build(const Snapshot& snapshot, const VoSettings& settings) {
  clear();
  const RobotState& robot = snapshot.robot;
  const double dt = snapshot.spec().dt;
  for (const ObstacleView& o : snapshot.obstacles) {
    if (!within_obstacle_range(robot.position, o.position, settings.obstacle_range)) continue;
    const double body_radius = o.radius + robot.radius + settings.safety_margin + kVoSlack;
    add_obstacle(o.position, body_radius + o.max_speed * dt, body_radius);
  }
  walls.assign(snapshot.spec().walls.begin(), snapshot.spec().walls.end());
  wall_clearance = robot.radius + settings.safety_margin + kVoSlack;
  geometry = settings.geometry;
  inside_stops = settings.inside_stops;
}

namespace {

/// Forbids the headings along which a path of length `reach` from p enters
/// the open disc (c, radius): the angular extent, seen from p, of the disc
/// cut to B(p, reach). Its edges are the tangents when the tangent points lie
/// within reach, else the two points where the circles |x - p| = reach and
/// |x - c| = radius cross. Nothing is forbidden when p is inside the disc
/// (callers decide that case).
void forbid_capped_disc(const Vec2& p, const Vec2& c, double radius, double reach, double flip,
                        SafeSetBuilder& builder) {
  const Vec2 d = c - p;
  const double d2 = d.squaredNorm();
  const double reach_plus = reach + radius;
  if (d2 >= reach_plus * reach_plus || discs_touch_squared(d2, radius) || d2 <= 0.0) return;
  const double dist = std::sqrt(d2);
  const double tangent2 = d2 - radius * radius;
  const double half = tangent2 <= reach * reach
                          ? std::asin(std::min(radius / dist, 1.0))
                          : std::acos(std::clamp((reach * reach + tangent2) / (2.0 * reach * dist),
                                                 -1.0, 1.0));
  builder.forbid(std::atan2(d.y(), d.x()) + flip, half);
}

/// Forbids the headings along which the robot disc (radius `clearance`),
/// moved a distance `reach` from p, would come closer than `clearance` to the
/// wall. Equivalently the robot centre's path must not enter the open capsule
/// C = {x : dist(x, wall) < clearance}. C is convex and p is outside it, so
/// the forbidden headings are the angular extent of C cut to B(p, reach).
/// A path enters C first through one of the end discs (a, clearance),
/// (b, clearance) or through the flat face F facing p (the wall shifted by
/// `clearance` towards p); the far face and the rectangle's ends can only be
/// reached through those. So the extent is the union of three arcs. When p
/// is beyond the wall's ends and nearer its line than `clearance`, F does
/// not face p and the end discs alone cover the entries.
void forbid_wall(const Vec2& p, const Segment& wall, double clearance, double reach, double flip,
                 SafeSetBuilder& builder) {
  forbid_capped_disc(p, wall.a, clearance, reach, flip, builder);
  forbid_capped_disc(p, wall.b, clearance, reach, flip, builder);
  Vec2 along = wall.b - wall.a;
  const double length = along.norm();
  if (!(length > 0.0)) return;
  along /= length;
  Vec2 normal(-along.y(), along.x());  // towards p's side of the wall line
  double side = (p - wall.a).dot(normal);
  if (side < 0.0) {
    normal = -normal;
    side = -side;
  }
  const double h = side - clearance;  // distance from p to the line of F
  if (h < 0.0 || h >= reach) return;
  const double foot = (p - wall.a).dot(along);  // p's projection, along the wall
  const double half_chord = std::sqrt(reach * reach - h * h);
  const double s0 = std::max(0.0, foot - half_chord);
  const double s1 = std::min(length, foot + half_chord);
  if (!(s0 < s1)) return;
  // The point of F at s lies at (s - foot) along + h (-normal) from p: its
  // direction is atan2(s - foot, h) from -normal, turning towards `along`.
  const double a0 = std::atan2(s0 - foot, h);
  const double a1 = std::atan2(s1 - foot, h);
  const double turn = cross(-normal, along) > 0.0 ? 1.0 : -1.0;
  const double towards_wall = std::atan2(-normal.y(), -normal.x());
  builder.forbid(towards_wall + turn * 0.5 * (a0 + a1) + flip, 0.5 * (a1 - a0));
}

}  // namespace

bool safe_headings(const VoWorld& world, const Vec2& position, const HeadingWindow& window,
                   double speed, double dt, SafeSetBuilder& builder,
                   std::vector<AngleInterval>& out) {
  builder.reset(window);
  const double reach = std::abs(speed) * dt;
  // Backwards the robot moves along heading + pi: an arc of forbidden motion
  // directions is an arc of forbidden action headings turned by pi.
  const double flip = speed < 0.0 ? kPi : 0.0;
  const double px = position.x();
  const double py = position.y();
  const std::size_t n = world.x.size();
  const bool endpoint = world.geometry == VoGeometry::endpoint;
  const bool inside_stops = world.inside_stops || !endpoint;
  for (std::size_t i = 0; i < n && !builder.all_forbidden(); ++i) {
    const double dx = world.x[i] - px;
    const double dy = world.y[i] - py;
    const double d2 = dx * dx + dy * dy;
    const double r2 = world.radius[i];
    if (discs_touch_squared(d2, r2) && (inside_stops || !(reach > 0.0))) {
      builder.forbid_all();  // inside an inflated disc: Algorithm 1, line 11
      break;
    }
    const double reach_plus = reach + r2;
    if (d2 >= reach_plus * reach_plus) continue;  // B(p, reach) misses the inflated disc
    const double dist = std::sqrt(d2);
    const double direction = std::atan2(dy, dx) + flip;
    if (endpoint) {
      // |p + reach u - c| < r2  <=>  cos(angle to c) > (reach^2 + d^2 - r2^2) / (2 reach d).
      // Inside the disc the bound goes negative (an arc wider than a half
      // circle) and reaches -1 when the whole reach circle is inside.
      builder.forbid(direction, std::acos(std::clamp((reach * reach + d2 - r2 * r2) /
                                                         (2.0 * reach * dist), -1.0, 1.0)));
      forbid_capped_disc(position, Vec2(world.x[i], world.y[i]), world.body[i], reach, flip,
                         builder);
    } else {
      builder.forbid(direction, std::asin(std::min(r2 / dist, 1.0)));
    }
  }
  for (const Segment& wall : world.walls) {
    if (builder.all_forbidden()) break;
    const double dist = distance_to_segment(wall, position);
    if (dist < world.wall_clearance) {
      builder.forbid_all();
      break;
    }
    if (dist >= reach + world.wall_clearance) continue;
    forbid_wall(position, wall, world.wall_clearance, reach, flip, builder);
  }
  builder.finish(out);
  return builder.constrained();
}

void VelocityObstacles::reset(const Snapshot& snapshot, const VoSettings& settings) {
  world_.build(snapshot, settings);
  dt_ = snapshot.spec().dt;
  max_turn_ = snapshot.max_turn();
  forward_speed_ = snapshot.robot.max_speed;
  const std::vector<double> speeds = action_speeds(snapshot.spec().action_space, snapshot.robot);
  backward_speed_ = !speeds.empty() && speeds.front() < 0.0 ? speeds.front() : 0.0;
  // Up to two arcs per obstacle (end point, body) and three per wall, each
  // at most two cuts, and one safe interval more than cuts: reserved once per
  // step, so that states the search has not met before allocate nothing.
  const std::size_t arcs = 2 * world_.x.size() + 3 * world_.walls.size();
  builder_.reserve(arcs);
  max_intervals_ = 2 * arcs + 1;
  fallback_ = settings.fallback;
  if (fallback_ == VoFallback::escape) {
    ordinary_action_offsets(snapshot, ordinary_offsets_, ordinary_speeds_);
    // Sized once per step, so that escape in the search allocates nothing.
    const std::size_t candidates = ordinary_offsets_.size() * ordinary_speeds_.size();
    escape_scratch_.candidates.reserve(candidates);
    escape_scratch_.margins.reserve(candidates);
    escape_scratch_.binding.reserve(world_.x.size(), world_.walls.size());
  }
}

void VelocityObstacles::compute(const Vec2& position, double heading, VoHeadings& out) {
  compute_sets(position, heading, false, out);
}

void VelocityObstacles::compute_forward_first(const Vec2& position, double heading,
                                              VoHeadings& out) {
  compute_sets(position, heading, true, out);
}

void VelocityObstacles::compute_sets(const Vec2& position, double heading, bool forward_first,
                                     VoHeadings& out) {
  const HeadingWindow window{heading, max_turn_};
  out.forward.reserve(max_intervals_);
  out.backward.reserve(max_intervals_);
  out.forward_speed = forward_speed_;
  out.backward_speed = backward_speed_;
  bool constrained = safe_headings(world_, position, window, forward_speed_, dt_, builder_,
                                   out.forward);
  if (backward_speed_ < 0.0 && !(forward_first && !out.forward.empty())) {
    constrained = safe_headings(world_, position, window, backward_speed_, dt_, builder_,
                                out.backward) ||
                  constrained;
  } else {
    out.backward.clear();
  }
  out.constrained = constrained;
  out.escape.clear();
  out.escape_margin = 0.0;
  if (fallback_ == VoFallback::escape && !out.any_safe()) {
    out.escape.reserve(escape_scratch_.candidates.capacity());
    out.escape_margin = least_unsafe_actions(world_, position, heading, ordinary_offsets_,
                                             ordinary_speeds_, dt_, escape_scratch_, out.escape);
  }
}

void append_ordinary_actions(double heading, const std::vector<double>& offsets,
                             const std::vector<double>& speeds, std::vector<Action>& out) {
  for (const double v : speeds)
    for (const double offset : offsets) out.push_back({v, wrap_angle(heading + offset)});
}

void append_vo_actions(const VoHeadings& vo, double heading, int heading_count,
                       const std::vector<double>& ordinary_offsets,
                       const std::vector<double>& ordinary_speeds, std::vector<double>& scratch,
                       std::vector<Action>& out) {
  if (!vo.constrained) {
    append_ordinary_actions(heading, ordinary_offsets, ordinary_speeds, out);
    return;
  }
  if (!vo.any_safe()) {
    if (!vo.escape.empty()) {  // vo_fallback escape: the least-unsafe moving actions
      out.insert(out.end(), vo.escape.begin(), vo.escape.end());
      return;
    }
    // Nothing is safe either way: stand still, free to face anywhere.
    for (int k = 0; k < heading_count; ++k)
      out.push_back({0.0, wrap_angle(-kPi + kTwoPi * k / heading_count)});
    return;
  }
  scratch.clear();
  spread_headings(vo.forward, heading_count, scratch);
  for (const double h : scratch) out.push_back({vo.forward_speed, h});
  if (vo.backward_speed < 0.0) {
    scratch.clear();
    spread_headings(vo.backward, heading_count, scratch);
    for (const double h : scratch) out.push_back({vo.backward_speed, h});
  }
}

void ordinary_action_offsets(const Snapshot& snapshot, std::vector<double>& offsets,
                             std::vector<double>& speeds) {
  const ActionSpaceSpec& spec = snapshot.spec().action_space;
  offsets = action_headings(spec, 0.0, snapshot.max_turn());
  speeds = action_speeds(spec, snapshot.robot);
}

std::vector<Action> vo_action_set(const Snapshot& snapshot, const VoSettings& settings) {
  VelocityObstacles vo;
  vo.reset(snapshot, settings);
  VoHeadings headings;
  vo.compute(snapshot.robot.position, snapshot.robot.heading, headings);
  std::vector<double> offsets, speeds, scratch;
  ordinary_action_offsets(snapshot, offsets, speeds);
  std::vector<Action> out;
  append_vo_actions(headings, snapshot.robot.heading, snapshot.spec().action_space.heading_count,
                    offsets, speeds, scratch, out);
  return out;
}

}  // namespace vomcts
