#include "sim/scenario.hpp"

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "core/error.hpp"
#include "core/params.hpp"
#include "core/rng.hpp"
#include "sim/atomic_file.hpp"
#include "sim/crowd/crowd_scenario.hpp"
#include "sim/speed_declaration.hpp"
#include "sim/expectation.hpp"
#include "core/limits.hpp"
#include "sim/yaml_reader.hpp"

namespace vomcts {

const char* to_string(BehaviourType t) {
  switch (t) {
    case BehaviourType::intention: return "intention";
    case BehaviourType::intention_text: return "intention_text";
    case BehaviourType::static_: return "static";
    case BehaviourType::linear: return "linear";
    case BehaviourType::trefoil: return "trefoil";
    case BehaviourType::waypoints: return "waypoints";
    case BehaviourType::playback: return "playback";
    case BehaviourType::orca: return "orca";
    case BehaviourType::social_force: return "social_force";
    case BehaviourType::recorded: return "recorded";
  }
  return "?";
}

std::vector<Segment> Scenario::all_walls() const {
  const Vec2 a = map.min, c = map.max;
  const Vec2 b(c.x(), a.y()), d(a.x(), c.y());
  std::vector<Segment> walls = {{a, b}, {b, c}, {c, d}, {d, a}};
  walls.insert(walls.end(), interior_walls.begin(), interior_walls.end());
  return walls;
}

namespace {

BehaviourSpec read_behaviour(const YamlReader& r, const YAML::Node& n, const std::string& field,
                             const Bounds& map) {
  BehaviourSpec b;
  const YAML::Node node = n;
  std::string type;
  if (node.IsScalar()) {
    type = node.Scalar();
  } else {
    r.require_map(node, field);
    type = r.text(r.required(node, "type", field), field + ".type");
  }
  auto keys = [&](std::initializer_list<const char*> allowed) {
    if (node.IsMap()) r.check_keys(node, field, allowed);
  };
  const YAML::Node m = node.IsMap() ? node : YAML::Node(YAML::NodeType::Map);
  auto goal = [&] {
    if (m["goal"].IsDefined()) {
      b.goal = r.vec2(m["goal"], field + ".goal");
      if (!map.contains(*b.goal)) r.fail(m["goal"], field + ".goal", "outside the map");
    }
  };
  if (type == "intention") {
    keys({"type", "full_speed_probability", "speed_noise", "heading_noise", "remove_radius", "goal"});
    b.type = BehaviourType::intention;
    b.full_speed_probability = r.real(m, "full_speed_probability", field, b.full_speed_probability, 0.0, 1.0);
    b.speed_noise = r.real(m, "speed_noise", field, b.speed_noise, 0.0, 100.0);
    b.heading_noise = r.real(m, "heading_noise", field, b.heading_noise, 0.0, kPi);
    b.remove_radius = r.real(m, "remove_radius", field, b.remove_radius, 0.0, 1e6);
    goal();
  } else if (type == "intention_text") {
    keys({"type", "heading_noise", "remove_radius", "goal"});
    b.type = BehaviourType::intention_text;
    b.heading_noise = r.real(m, "heading_noise", field, kIntentionTextHeadingNoise, 0.0, kPi);
    b.remove_radius = r.real(m, "remove_radius", field, b.remove_radius, 0.0, 1e6);
    goal();
  } else if (type == "static") {
    keys({"type"});
    b.type = BehaviourType::static_;
  } else if (type == "linear") {
    keys({"type", "velocity"});
    b.type = BehaviourType::linear;
    b.velocity = r.vec2(r.required(m, "velocity", field), field + ".velocity");
  } else if (type == "trefoil") {
    keys({"type", "direction", "phase", "scale"});
    b.type = BehaviourType::trefoil;
    b.direction = r.real(m, "direction", field, b.direction, -1.0, 1.0);
    if (b.direction != 1.0 && b.direction != -1.0)
      r.fail(m["direction"], field + ".direction", "must be 1 or -1");
    b.phase = r.real(m, "phase", field, b.phase, -1e6, 1e6);
    b.scale = r.real(m, "scale", field, b.scale, 0.0, 100.0);
  } else if (type == "waypoints") {
    keys({"type", "points", "speed"});
    b.type = BehaviourType::waypoints;
    const YAML::Node pts = r.required(m, "points", field);
    if (!pts.IsSequence() || pts.size() < 1)
      r.fail(pts, field + ".points", "expected a list of [x, y] points");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string f = field + ".points[" + std::to_string(i) + "]";
      b.waypoints.push_back(r.vec2(pts[i], f));
      if (!map.contains(b.waypoints.back())) r.fail(pts[i], f, "outside the map");
    }
    b.speed = r.real(m, "speed", field, b.speed, 0.0, 100.0);
  } else if (is_crowd_behaviour(type)) {
    b = read_crowd_behaviour(r, node, field, type, map);
  } else {
    r.fail(node.IsMap() ? node["type"] : node, field + ".type",
           "'" + type + "' is not one of intention | intention_text | static | linear | trefoil | "
           "waypoints | orca | social_force (playback and recorded are obstacle entries of their own)");
  }
  return b;
}

bool disc_hits_wall(const Vec2& c, double r, const std::vector<Segment>& walls) {
  for (const Segment& s : walls)
    if (distance_to_segment(s, c) < r) return true;
  return false;
}

/// The fastest an obstacle of behaviour `b` moves (m/s) when that is known at
/// load time (linear, trefoil, waypoints; playback is per track), else none.
/// Trefoil: the largest step displacement over the first 10^5 steps (more
/// than 1,500 of its 62.8 s periods at dt 1), as the world moves it.
std::optional<double> known_speed(const BehaviourSpec& b, double dt) {
  switch (b.type) {
    case BehaviourType::linear: return b.velocity.norm();
    case BehaviourType::waypoints: return b.speed;
    case BehaviourType::trefoil: {
      double most = 0.0;
      for (int k = 0; k < 100000; ++k) {
        const double t = k * dt + b.phase;
        const double dx = 0.12 * (std::sin(0.1 * t) + 2.0 * std::sin(0.2 * t));
        const double dy = 0.1 * (std::cos(0.1 * t) - 2.0 * std::cos(0.2 * t));
        most = std::max(most, std::abs(b.scale) * std::hypot(dx, dy));
      }
      return most / dt;
    }
    default: return std::nullopt;
  }
}

/// Largest step displacement of a playback track over dt (m/s).
double track_speed(const std::vector<Vec2>& track, double dt) {
  double most = 0.0;
  for (std::size_t k = 1; k < track.size(); ++k) most = std::max(most, (track[k] - track[k - 1]).norm());
  return most / dt;
}

}  // namespace

bool exceeds_declared_speed(double known, double declared) {
  return known > declared * (1.0 + kSpeedCheckTolerance) + kSpeedCheckTolerance;
}

SpeedDeclaration read_speed_declaration(const YamlReader& r, const YAML::Node& e, const std::string& field) {
  SpeedDeclaration d;
  const YAML::Node n = e["max_speed"];
  d.from_data = n.IsDefined() && n.IsScalar() && n.Scalar() == "from_data";
  if (!d.from_data) d.value = r.real(e, "max_speed", field, ObstacleSpec{}.max_speed, 0.0, 100.0);
  d.warn_only = r.choice(e, "speed_check", field, "error", {"error", "warn"}) == "warn";
  return d;
}

double checked_max_speed(const YamlReader& r, const YAML::Node& e, const std::string& field,
                         const SpeedDeclaration& d, std::optional<double> known,
                         const std::string& what) {
  if (d.from_data) {
    if (!known)
      r.fail(e["max_speed"], field + ".max_speed",
             "from_data needs a behaviour whose speed is known when the scenario loads "
             "(linear, trefoil, waypoints, playback)");
    return *known;
  }
  if (known && !d.warn_only && exceeds_declared_speed(*known, d.value))
    r.fail(e["max_speed"].IsDefined() ? e["max_speed"] : e, field + ".max_speed",
           detail::concat(what, " moves at up to ", format_real(*known), " m/s, above its declared max_speed ",
                          format_real(d.value), " (planners trust max_speed): raise it, write "
                          "max_speed: from_data, or speed_check: warn"));
  return d.value;
}

namespace {

/// An obstacle whose disc overlaps the robot's at the start makes every
/// episode a collision at step 0: an error, not a result.
void check_clear_of_robot(const YamlReader& r, const YAML::Node& at, const std::string& field,
                          const RobotSpec& robot, const Vec2& position, double radius,
                          const std::string& what) {
  const double gap = (position - robot.start).norm() - radius - robot.radius;
  if (gap < 0.0)
    r.fail(at, field,
           detail::concat(what, " overlaps the robot's start ", format_real(robot.start.x()), ", ",
                          format_real(robot.start.y()), " (discs overlap by ", format_real(-gap),
                          " m): every episode would be a collision at step 0"));
}

void read_obstacles(const YamlReader& r, const YAML::Node& list, Scenario& s, const std::string& base) {
  if (!list.IsSequence()) r.fail(list, "obstacles", "expected a list of obstacle entries");
  std::set<int> ids;
  int next_id = 0;
  auto claim_id = [&](const YAML::Node& at, const std::string& field, int id) {
    if (!ids.insert(id).second) r.fail(at, field, detail::concat("obstacle id ", id, " used twice"));
    next_id = std::max(next_id, id + 1);
  };
  // The total is checked as each entry is read, before its obstacles exist:
  // 200 aliases of a 100,000-obstacle group must fail here, not in bad_alloc.
  long total = 0;
  auto count_obstacles = [&](const YAML::Node& at, const std::string& field, long n) {
    total += n;
    if (total > limits::kObstacles)
      r.fail(at, field,
             detail::concat("more than ", limits::kObstacles,
                            " obstacles in the scenario (the limit, summed over every entry)"));
  };
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string field = "obstacles[" + std::to_string(i) + "]";
    r.require_map(e, field);
    if (e["generator"].IsDefined()) {
      read_crowd_generator(r, e, field, s);
      count_obstacles(e["count"], field + ".count", s.generators.back().count);
      continue;
    }
    if (e["recorded"].IsDefined()) {
      read_recorded_source(r, e, field, base, s);
      count_obstacles(e["recorded"], field + ".recorded",
                      static_cast<long>(s.recorded.back().tracks->size()));
      continue;
    }
    const double radius = r.real(e, "radius", field, ObstacleSpec{}.radius, 1e-3, 100.0);
    const SpeedDeclaration speed = read_speed_declaration(r, e, field);
    const double dt = s.episode.dt;
    if (e["playback"].IsDefined()) {
      r.check_keys(e, field, {"playback", "radius", "max_speed", "speed_check"});
      std::string file = r.text(e["playback"], field + ".playback");
      const std::filesystem::path p(file);
      const std::string resolved = p.is_absolute() ? file : (std::filesystem::path(base) / p).string();
      std::shared_ptr<const PlaybackData> data;
      try {
        data = load_playback(resolved);
      } catch (const Error& err) {
        r.fail(e["playback"], field + ".playback", err.what());
      }
      count_obstacles(e["playback"], field + ".playback", static_cast<long>(data->positions.size()));
      for (const auto& [id, track] : data->positions) {
        if (track.empty() || std::isnan(track.front().x())) continue;  // absent at step 0
        // Centres may sit on the border (the reference clips them there), not beyond:
        // a far-away row would teleport the body through the map.
        for (std::size_t k = 0; k < track.size(); ++k)
          if (!s.map.contains(track[k]))
            r.fail(e["playback"], field + ".playback",
                   detail::concat(resolved, ": obstacle ", id, " at step ", k, " is at (",
                                  track[k].x(), ", ", track[k].y(), "), outside the map"));
        ObstacleSpec o;
        o.id = id;
        o.position = track.front();
        o.radius = radius;
        o.max_speed = checked_max_speed(r, e, field, speed, track_speed(track, dt),
                                        detail::concat(resolved, ": obstacle ", id));
        o.behaviour.type = BehaviourType::playback;
        o.behaviour.playback = data;
        o.behaviour.playback_id = id;
        claim_id(e["playback"], field + ".playback", id);
        s.obstacles.push_back(o);
      }
    } else if (e["count"].IsDefined()) {
      r.check_keys(e, field, {"count", "placement", "radius", "max_speed", "speed_check", "behaviour"});
      ObstacleGroup g;
      g.count = static_cast<int>(r.integer(e, "count", field, 0, 0, limits::kObstacles));
      count_obstacles(e["count"], field + ".count", g.count);
      g.radius = radius;
      const YAML::Node pl = e["placement"];
      if (pl.IsDefined()) {
        const YAML::Node pm = pl.IsScalar() ? YAML::Node(YAML::NodeType::Map) : pl;
        if (pl.IsMap()) r.check_keys(pl, field + ".placement", {"rule", "min_start_distance", "min_goal_distance"});
        const std::string rule = pl.IsScalar()
                                     ? r.text(pl, field + ".placement")
                                     : r.choice(pl, "rule", field + ".placement", "grid", {"grid", "uniform"});
        if (rule != "grid" && rule != "uniform")
          r.fail(pl, field + ".placement", "'" + rule + "' is not one of grid | uniform");
        g.placement = rule == "grid" ? PlacementRule::grid : PlacementRule::uniform;
        g.min_start_distance = r.real(pm, "min_start_distance", field + ".placement", 2.0, 0.0, 1e6);
        g.min_goal_distance = r.real(pm, "min_goal_distance", field + ".placement", 0.0, 0.0, 1e6);
      }
      g.behaviour = e["behaviour"].IsDefined()
                        ? read_behaviour(r, e["behaviour"], field + ".behaviour", s.map)
                        : BehaviourSpec{};
      g.max_speed = checked_max_speed(r, e, field, speed, known_speed(g.behaviour, dt),
                                      "the group's " + std::string(to_string(g.behaviour.type)) + " behaviour");
      s.groups.push_back(g);
    } else if (e["position"].IsDefined()) {
      r.check_keys(e, field, {"id", "position", "radius", "max_speed", "speed_check", "behaviour"});
      count_obstacles(e, field, 1);
      ObstacleSpec o;
      o.id = static_cast<int>(r.integer(e, "id", field, next_id, 0, 1000000000));
      claim_id(e["id"].IsDefined() ? e["id"] : e, field + ".id", o.id);
      o.position = r.vec2(e["position"], field + ".position");
      check_clear_of_robot(r, e["position"], field + ".position", s.robot, o.position, radius,
                           detail::concat("obstacle ", o.id));
      o.radius = radius;
      if (!s.map.contains_disc(o.position, o.radius))
        r.fail(e["position"], field + ".position", "the obstacle disc is not inside the map");
      if (disc_hits_wall(o.position, o.radius, s.interior_walls))
        r.fail(e["position"], field + ".position", "the obstacle disc overlaps a wall");
      o.behaviour = e["behaviour"].IsDefined()
                        ? read_behaviour(r, e["behaviour"], field + ".behaviour", s.map)
                        : BehaviourSpec{};
      o.max_speed = checked_max_speed(r, e, field, speed, known_speed(o.behaviour, dt),
                                      detail::concat("obstacle ", o.id, " (", to_string(o.behaviour.type), ")"));
      s.obstacles.push_back(o);
    } else {
      r.fail(e, field, "an obstacle entry needs one of: position (one obstacle), count (a generated "
                       "group), playback (a CSV file), generator (a crowd layout) or recorded "
                       "(pedestrian data)");
    }
  }
  // Group ids follow the explicit ones; resolve_obstacles() assigns them.
}

/// robot.kinematics and the limits of that model; a limit of another model is an error.
void read_kinematics(const YamlReader& r, const YAML::Node& rb, RobotSpec& ro) {
  RobotLimits& k = ro.limits;
  const std::string model = r.choice(rb, "kinematics", "robot", "heading_jump",
                                     {"heading_jump", "unicycle", "diff_drive"});
  k.model = model == "unicycle"     ? Kinematics::unicycle
            : model == "diff_drive" ? Kinematics::diff_drive
                                    : Kinematics::heading_jump;
  ro.strict_limits = r.boolean(rb, "strict_limits", "robot", false);
  const auto only_for = [&](std::initializer_list<const char*> keys, Kinematics owner) {
    for (const char* key : keys)
      if (rb[key].IsDefined() && k.model != owner)
        r.fail(rb[key], std::string("robot.") + key,
               detail::concat("only for robot.kinematics ", to_string(owner), " (this robot is ",
                              model, ")"));
  };
  only_for({"max_accel", "max_angular_accel"}, Kinematics::unicycle);
  only_for({"wheel_base", "max_wheel_speed", "max_wheel_accel"}, Kinematics::diff_drive);
  // An absent acceleration limit means none (kNoLimit); a given one is positive.
  const auto accel = [&](const char* key) {
    return rb[key].IsDefined() ? r.real(rb[key], std::string("robot.") + key, 1e-6, 1e6) : kNoLimit;
  };
  k.max_accel = accel("max_accel");
  k.max_angular_accel = accel("max_angular_accel");
  k.max_wheel_accel = accel("max_wheel_accel");
  k.wheel_base = r.real(rb, "wheel_base", "robot", k.wheel_base, 1e-3, 100.0);
  k.max_wheel_speed = r.real(rb, "max_wheel_speed", "robot", k.max_wheel_speed, 0.0, 100.0);
  if (k.model == Kinematics::diff_drive) {
    for (const char* key : {"max_speed", "min_speed", "max_turn_rate"})
      if (rb[key].IsDefined())
        r.fail(rb[key], std::string("robot.") + key,
               "a diff_drive robot's speed and turn limits follow from max_wheel_speed and "
               "wheel_base; give those instead");
    ro.max_speed = k.max_wheel_speed;
    ro.min_speed = -k.max_wheel_speed;
    ro.max_turn_rate = 2.0 * k.max_wheel_speed / k.wheel_base;
  }
}

/// `metrics:` the thresholds of metric_setting_table(), each optional.
void read_metric_settings(const YamlReader& r, const YAML::Node& m, MetricSettings& out) {
  r.require_map(m, "metrics");
  for (const auto& kv : m) {
    const std::string key = kv.first.Scalar();
    if (!metric_setting_from_name(key))
      r.fail(kv.first, "metrics." + key, "unknown key (expected one of: " + metric_setting_names() + ")");
  }
  for (const MetricSettingInfo& info : metric_setting_table())
    out.*(info.field) = r.real(m, info.name, "metrics", out.*(info.field), info.min, info.max);
  if (const std::string problem = metric_settings_problem(out); !problem.empty())
    r.fail(m["intimate_space"].IsDefined() ? m["intimate_space"] : m, "metrics.intimate_space", problem);
}

Scenario parse_root(const YamlReader& r, const YAML::Node& root, const std::string& base) {
  Scenario s;
  if (!root.IsDefined() || root.IsNull()) r.fail(root, "(file)", "empty scenario");
  r.check_keys(root, "", {"name", "description", "map", "walls", "robot", "obstacles", "episode",
                          "crowd", "reward", "planner", "metrics", "expect"});
  s.name = r.text(root, "name", "", "");
  s.description = r.text(root, "description", "", "");

  if (const YAML::Node m = root["map"]; m.IsDefined()) {
    r.check_keys(m, "map", {"width", "height", "origin"});
    const Vec2 origin = m["origin"].IsDefined() ? r.vec2(m["origin"], "map.origin") : Vec2::Zero();
    s.map.min = origin;
    s.map.max = origin + Vec2(r.real(m, "width", "map", 10.0, 0.1, 1e5),
                              r.real(m, "height", "map", 10.0, 0.1, 1e5));
  }
  if (const YAML::Node w = root["walls"]; w.IsDefined()) {
    if (!w.IsSequence()) r.fail(w, "walls", "expected a list of [[x1, y1], [x2, y2]] segments");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string f = "walls[" + std::to_string(i) + "]";
      if (!w[i].IsSequence() || w[i].size() != 2)
        r.fail(w[i], f, "expected [[x1, y1], [x2, y2]]");
      Segment seg{r.vec2(w[i][0], f + "[0]"), r.vec2(w[i][1], f + "[1]")};
      if (!s.map.contains(seg.a) || !s.map.contains(seg.b))
        r.fail(w[i], f, "the wall leaves the map");
      if ((seg.a - seg.b).norm() < 1e-6) r.fail(w[i], f, "the wall has zero length");
      s.interior_walls.push_back(seg);
    }
  }
  if (const YAML::Node rb = root["robot"]; rb.IsDefined()) {
    r.check_keys(rb, "robot", {"start", "heading", "goal", "radius", "max_speed", "min_speed",
                               "max_turn_rate", "kinematics", "strict_limits", "max_accel",
                               "max_angular_accel", "wheel_base", "max_wheel_speed",
                               "max_wheel_accel"});
    RobotSpec& ro = s.robot;
    if (rb["start"].IsDefined()) ro.start = r.vec2(rb["start"], "robot.start");
    if (rb["goal"].IsDefined()) ro.goal = r.vec2(rb["goal"], "robot.goal");
    ro.heading = r.real(rb, "heading", "robot", ro.heading, -10.0, 10.0);
    ro.radius = r.real(rb, "radius", "robot", ro.radius, 1e-3, 100.0);
    ro.max_speed = r.real(rb, "max_speed", "robot", ro.max_speed, 0.0, 100.0);
    ro.min_speed = r.real(rb, "min_speed", "robot", ro.min_speed, -100.0, 0.0);
    ro.max_turn_rate = r.real(rb, "max_turn_rate", "robot", ro.max_turn_rate, 0.0, 100.0);
    read_kinematics(r, rb, ro);
  }
  {
    const YAML::Node rb = root["robot"].IsDefined() ? root["robot"] : root;
    const RobotSpec& ro = s.robot;
    const YAML::Node at_start = rb["start"].IsDefined() ? rb["start"] : rb;
    if (!s.map.contains_disc(ro.start, ro.radius))
      r.fail(at_start, "robot.start", "the robot disc is not inside the map");
    if (disc_hits_wall(ro.start, ro.radius, s.interior_walls))
      r.fail(at_start, "robot.start", "the robot disc overlaps a wall");
    if (!s.map.contains(ro.goal))
      r.fail(rb["goal"].IsDefined() ? rb["goal"] : rb, "robot.goal", "the goal is outside the map");
  }
  if (const YAML::Node e = root["episode"]; e.IsDefined()) {
    r.check_keys(e, "episode", {"dt", "substeps", "max_steps", "collision", "seed",
                                "sensing_latency", "action_set", "headings",
                                "include_current_heading"});
    EpisodeSpec& ep = s.episode;
    ep.dt = r.real(e, "dt", "episode", ep.dt, 1e-3, 100.0);
    ep.substeps = static_cast<int>(r.integer(e, "substeps", "episode", ep.substeps, 1, 10000));
    ep.max_steps = static_cast<int>(r.integer(e, "max_steps", "episode", ep.max_steps, 1, limits::kEpisodeSteps));
    ep.collision = r.choice(e, "collision", "episode", "contact", {"contact", "step_end"}) == "contact"
                       ? CollisionMode::contact
                       : CollisionMode::step_end;
    ep.seed = static_cast<std::uint64_t>(r.integer(e, "seed", "episode", 1, 0, 1L << 62));
    ep.sensing_latency = static_cast<int>(r.integer(e, "sensing_latency", "episode", 0, 0, 1000));
    ep.action_space.kind = r.choice(e, "action_set", "episode", "code", {"code", "text"}) == "code"
                               ? ActionSetKind::code
                               : ActionSetKind::text;
    ep.action_space.heading_count =
        static_cast<int>(r.integer(e, "headings", "episode", 11, 1, 361));
    ep.action_space.include_current_heading =
        r.boolean(e, "include_current_heading", "episode", true);
  }
  if (const YAML::Node c = root["crowd"]; c.IsDefined()) {
    r.check_keys(c, "crowd", {"update_period"});
    s.crowd_update_period = r.real(c, "update_period", "crowd", s.crowd_update_period, 1e-4, 100.0);
    const double updates = crowd_updates_per_step(s.episode.dt, s.crowd_update_period);
    if (updates > kMaxCrowdUpdatesPerStep)
      r.fail(c["update_period"], "crowd.update_period",
             detail::concat("dt ", s.episode.dt, " s at ", s.crowd_update_period, " s is ", updates,
                            " crowd updates per step; at most ", kMaxCrowdUpdatesPerStep, " are allowed"));
  }
  if (const YAML::Node w = root["reward"]; w.IsDefined()) {
    r.check_keys(w, "reward", {"goal", "collision", "out_of_bounds", "distance_scale",
                               "goal_tolerance", "gamma"});
    RewardSpec& rw = s.reward;
    rw.goal_reward = r.real(w, "goal", "reward", rw.goal_reward, -1e9, 1e9);
    rw.collision_reward = r.real(w, "collision", "reward", rw.collision_reward, -1e9, 1e9);
    rw.out_of_bounds_reward = r.real(w, "out_of_bounds", "reward", rw.out_of_bounds_reward, -1e9, 1e9);
    rw.distance_scale = r.real(w, "distance_scale", "reward", 0.0, 0.0, 1e9);
    rw.goal_tolerance = r.real(w, "goal_tolerance", "reward", rw.goal_tolerance, 0.0, 1e6);
    rw.gamma = r.real(w, "gamma", "reward", rw.gamma, 0.0, 1.0);
  }
  if (const YAML::Node o = root["obstacles"]; o.IsDefined()) {
    read_obstacles(r, o, s, base);
    // Walls read from a scene's map.xml arrive with the obstacles.
    if (disc_hits_wall(s.robot.start, s.robot.radius, s.interior_walls))
      r.fail(root["robot"].IsDefined() ? root["robot"] : root, "robot.start",
             "the robot disc overlaps a wall (from walls_from)");
  }
  if (const YAML::Node p = root["planner"]; p.IsDefined()) {
    r.check_keys(p, "planner", {"name", "params"});
    s.planner.name = r.text(r.required(p, "name", "planner"), "planner.name");
    s.planner.name_at = r.where(p["name"], "planner.name");
    if (const YAML::Node params = p["params"]; params.IsDefined()) {
      r.require_map(params, "planner.params");
      for (const auto& kv : params) {
        const std::string f = "planner.params." + kv.first.Scalar();
        s.planner.params[kv.first.Scalar()] = r.text(kv.second, f);
        s.planner.params_at[kv.first.Scalar()] = r.where(kv.second, f);
      }
    }
  }
  if (const YAML::Node m = root["metrics"]; m.IsDefined()) read_metric_settings(r, m, s.metrics);
  if (const YAML::Node x = root["expect"]; x.IsDefined()) {
    read_expectations(r, x, s.episode.seed);  // validated here so `vomcts check` reports it
    s.expect = yaml_to_json(x);
  }

  // Box2D moves a body at most b2_maxTranslation (2 m) per Step.
  // Real displacements count, not only declarations (speed_check: warn lets
  // an obstacle outrun its max_speed).
  double fastest = std::max(s.robot.max_speed, -s.robot.min_speed);
  for (const ObstacleSpec& o : s.obstacles) {
    fastest = std::max(fastest, o.max_speed);
    if (const auto v = known_speed(o.behaviour, s.episode.dt)) fastest = std::max(fastest, *v);
    if (o.behaviour.playback)
      fastest = std::max(fastest, track_speed(o.behaviour.playback->positions.at(o.behaviour.playback_id),
                                              s.episode.dt));
  }
  for (const ObstacleGroup& g : s.groups) {
    fastest = std::max(fastest, g.max_speed);
    if (const auto v = known_speed(g.behaviour, s.episode.dt)) fastest = std::max(fastest, *v);
  }
  for (const CrowdGenerator& g : s.generators) fastest = std::max(fastest, g.max_speed);
  if (fastest * s.episode.dt / s.episode.substeps > 2.0) {
    const YAML::Node at = root["episode"].IsDefined() ? root["episode"] : root;
    r.fail(at, "episode.substeps",
           detail::concat("a body can travel ", fastest * s.episode.dt / s.episode.substeps,
                          " m per sub-step; Box2D allows at most 2 m: use at least ",
                          static_cast<int>(std::ceil(fastest * s.episode.dt / 2.0)), " sub-steps"));
  }
  return s;
}

}  // namespace

Scenario parse_scenario_node(const YAML::Node& root, const std::string& name_for_errors,
                             const std::string& base_dir) {
  const YamlReader r(name_for_errors);
  return with_yaml_errors(name_for_errors, [&] {
    Scenario s = parse_root(r, root, base_dir);
    s.path = name_for_errors;
    return s;
  });
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& name_for_errors,
                        const std::string& base_dir) {
  return parse_scenario_node(load_yaml(yaml_text, name_for_errors), name_for_errors, base_dir);
}

Scenario load_scenario(const std::string& path) {
  const std::string text = read_text_file(path, limits::kScenarioFileBytes);
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parse_scenario(text, path, base.empty() ? "." : base);
}

namespace {

/// Where a playback CSV is read from: text in memory, or a regular file read
/// in chunks (twice: the text is never held whole, docs/hardening.md "Limits").
struct PlaybackSource {
  const std::string* text = nullptr;  ///< or null: stream `path`
  std::string path;
};

/// Calls on_line(line_no, line) for every line of the source (1-based; the
/// last line may lack its newline), holding at most one line of a file.
template <typename OnLine>
void for_each_line(const PlaybackSource& src, OnLine&& on_line) {
  int line_no = 0;
  if (src.text) {
    const std::string_view text(*src.text);
    for (std::size_t pos = 0; pos < text.size();) {
      std::size_t eol = text.find('\n', pos);
      if (eol == std::string_view::npos) eol = text.size();
      on_line(++line_no, text.substr(pos, eol - pos));
      pos = eol + 1;
    }
    return;
  }
  std::string carry;  // a line split across two chunks
  read_file_chunks(src.path, limits::kPlaybackFileBytes, [&](std::string_view chunk) {
    while (!chunk.empty()) {
      const std::size_t eol = chunk.find('\n');
      if (eol == std::string_view::npos) {
        carry.append(chunk);
        return;
      }
      if (carry.empty()) {
        on_line(++line_no, chunk.substr(0, eol));
      } else {
        carry.append(chunk.substr(0, eol));
        on_line(++line_no, std::string_view(carry));
        carry.clear();
      }
      chunk.remove_prefix(eol + 1);
    }
  });
  if (!carry.empty()) on_line(++line_no, std::string_view(carry));
}

/// One CSV row, as read.
struct PlaybackRow {
  double x, y;
  std::int32_t id;
  std::uint32_t step;
  bool removed;  // the optional fifth column
};

/// The row on `line`, or nothing for a blank, comment or header line.
std::optional<PlaybackRow> parse_playback_row(std::string_view line, const std::string& path, int line_no) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (line.empty() || line[0] == '#') return std::nullopt;
  if (line.substr(0, 4) == "step") return std::nullopt;  // header
  std::string f[5];
  int n = 0;
  std::size_t at = 0;
  bool extra = false;
  while (at <= line.size()) {
    std::size_t comma = line.find(',', at);
    if (comma == std::string_view::npos) comma = line.size();
    if (n < 5) f[n] = std::string(line.substr(at, comma - at));
    else extra = true;
    ++n;
    at = comma + 1;
  }
  const auto step = n >= 1 ? parse_integer(f[0]) : std::nullopt;
  const auto id = n >= 2 ? parse_integer(f[1]) : std::nullopt;
  const auto x = n >= 3 ? parse_real(f[2]) : std::nullopt;
  const auto y = n >= 4 ? parse_real(f[3]) : std::nullopt;
  VOMCTS_CHECK((n == 4 || (n == 5 && (f[4] == "0" || f[4] == "1"))) && !extra && step && id && x && y,
               path, ":", line_no,
               ": expected step,id,x,y[,removed] with integer step and id, finite x, y and removed 0 or 1");
  VOMCTS_CHECK(*step >= 0 && *step <= limits::kEpisodeSteps && *id >= 0 && *id <= 1000000000,
               path, ":", line_no, ": step or id out of range");
  const bool removed = n == 5 && f[4] == "1";
  VOMCTS_CHECK(!(removed && *step == 0), path, ":", line_no, ": obstacle ", *id,
               " is marked removed at step 0 (leave out an obstacle that is not there at the start)");
  return PlaybackRow{*x, *y, static_cast<std::int32_t>(*id), static_cast<std::uint32_t>(*step), removed};
}

/// A row's (id, step, removed) in 8 bytes, ordered by id, then step: the
/// first pass keeps only these (ids <= 1e9 < 2^30, steps <= 1e7 < 2^24).
using RowKey = std::uint64_t;
constexpr RowKey row_key(const PlaybackRow& r) {
  return (RowKey{static_cast<std::uint32_t>(r.id)} << 25) | (RowKey{r.step} << 1) | RowKey{r.removed};
}
constexpr std::int32_t key_id(RowKey k) { return static_cast<std::int32_t>(k >> 25); }
constexpr std::uint32_t key_step(RowKey k) { return static_cast<std::uint32_t>((k >> 1) & 0xFFFFFF); }
constexpr bool key_removed(RowKey k) { return (k & 1) != 0; }

/// ":LINE" of the `nth` row (in file order) of obstacle `id` at `step`, for
/// errors (the first pass keeps no line numbers).
std::string line_of(const PlaybackSource& src, std::uint32_t step, std::int32_t id, int nth) {
  int seen = 0, found = 0;
  for_each_line(src, [&](int line_no, std::string_view line) {
    if (found) return;
    const std::optional<PlaybackRow> r = parse_playback_row(line, src.path, line_no);
    if (r && r->id == id && r->step == step && ++seen == nth) found = line_no;
  });
  return found ? ":" + std::to_string(found) : std::string();
}

/// One replayed track: obstacle `id` from step 0 for `length` steps without a
/// gap, ending with a removal when `removed`.
struct TrackExtent {
  std::int32_t id;
  std::uint32_t length;
  bool removed;
};

/// First pass: checks every row and finds the tracks, holding 8 bytes per row.
std::vector<TrackExtent> playback_extents(const PlaybackSource& src, int& steps, std::size_t rows_hint) {
  const std::string& path = src.path;
  std::vector<RowKey> keys;
  keys.reserve(rows_hint);  // an upper bound: pages never written stay unused
  for_each_line(src, [&](int line_no, std::string_view line) {
    if (const std::optional<PlaybackRow> r = parse_playback_row(line, path, line_no)) {
      keys.push_back(row_key(*r));
      steps = std::max(steps, static_cast<int>(r->step) + 1);
    }
  });
  VOMCTS_CHECK(!keys.empty(), path, ": no trajectory rows (expected step,id,x,y lines)");
  std::sort(keys.begin(), keys.end());
  for (std::size_t k = 1; k < keys.size(); ++k)
    if ((keys[k] >> 1) == (keys[k - 1] >> 1))
      throw Error(detail::concat(path, line_of(src, key_step(keys[k]), key_id(keys[k]), 2), ": obstacle ",
                                 key_id(keys[k]), " listed twice at step ", key_step(keys[k])));
  // Only obstacles present at step 0 are replayed, each until the first step
  // it is missing: later rows could never be used, and a dense track up to
  // the last listed step would let a few lines ("9999999,7,1,1") cost
  // gigabytes. A row marked removed ends its track; nothing may follow it.
  std::vector<TrackExtent> extents;
  for (std::size_t k = 0; k < keys.size();) {
    const std::int32_t id = key_id(keys[k]);
    std::size_t end = k;
    bool removed = false;
    while (!removed && end < keys.size() && key_id(keys[end]) == id && key_step(keys[end]) == end - k)
      removed = key_removed(keys[end++]);
    if (removed && end < keys.size() && key_id(keys[end]) == id)
      throw Error(detail::concat(path, line_of(src, key_step(keys[end]), id, 1), ": obstacle ", id,
                                 " listed at step ", key_step(keys[end]), " after its removal at step ",
                                 key_step(keys[end - 1])));
    if (end > k) extents.push_back({id, static_cast<std::uint32_t>(end - k), removed});
    k = std::max(end, k + 1);
    while (k < keys.size() && key_id(keys[k]) == id) ++k;
  }
  VOMCTS_CHECK(!extents.empty(), path, ": no obstacle is listed at step 0 (only those are replayed)");
  return extents;
}

/// Both passes: the extents, then (their keys freed) the tracks filled from a
/// second reading, 16 bytes per replayed row. Peak: the larger of the two,
/// so at most 2x a file of the shortest rows ("0,0,0,0\n", 8 bytes).
std::shared_ptr<const PlaybackData> read_playback(const PlaybackSource& src, std::size_t rows_hint) {
  auto data = std::make_shared<PlaybackData>();
  data->path = src.path;
  std::size_t expected = 0;
  {
    const std::vector<TrackExtent> extents = playback_extents(src, data->steps, rows_hint);
    const Vec2 unset(std::numeric_limits<double>::quiet_NaN(), 0.0);  // rows are finite
    for (const TrackExtent& e : extents) {
      data->positions[e.id].assign(e.length, unset);
      if (e.removed) data->removed_after_last_row.insert(e.id);
      expected += e.length;
    }
  }
  std::size_t filled = 0;
  bool changed = false;
  for_each_line(src, [&](int line_no, std::string_view line) {
    const std::optional<PlaybackRow> r = parse_playback_row(line, src.path, line_no);
    if (!r) return;
    const auto it = data->positions.find(r->id);
    if (it == data->positions.end() || r->step >= it->second.size()) return;
    Vec2& slot = it->second[r->step];
    changed = changed || !std::isnan(slot.x());
    slot = Vec2(r->x, r->y);
    ++filled;
  });
  VOMCTS_CHECK(!changed && filled == expected, src.path,
               ": the file changed while it was read (its rows differ between two readings)");
  return data;
}

}  // namespace

std::shared_ptr<const PlaybackData> load_playback(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::uintmax_t>(st.st_size) <= limits::kPlaybackFileBytes) {
    // A row has at least 8 bytes ("0,0,0,0\n").
    return read_playback({nullptr, path}, static_cast<std::size_t>(st.st_size) / 8 + 1);
  }
  // Not a regular file (or one the reader refuses with its own error): a pipe
  // cannot be read twice, so its text is held (within the same limit).
  const std::string text = read_text_file(path, limits::kPlaybackFileBytes);
  return parse_playback(text, path);
}

std::shared_ptr<const PlaybackData> parse_playback(const std::string& text, const std::string& path) {
  const auto rows = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  return read_playback({&text, path}, rows);
}

std::vector<ObstacleSpec> resolve_obstacles(const Scenario& s, std::uint64_t seed) {
  std::vector<ObstacleSpec> out = s.obstacles;
  int next_id = 0;
  for (const ObstacleSpec& o : out) next_id = std::max(next_id, o.id + 1);
  Rng rng(derive_seed(seed, "placement"));
  for (const ObstacleGroup& g : s.groups) {
    for (int k = 0; k < g.count; ++k) {
      ObstacleSpec o;
      o.id = next_id++;
      o.radius = g.radius;
      o.max_speed = g.max_speed;
      o.behaviour = g.behaviour;
      // Rejection sampling, bounded: a group that cannot be placed is an error.
      bool placed = false;
      for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
        Vec2 p;
        if (g.placement == PlacementRule::grid) {
          p = s.map.min + Vec2(std::floor(s.map.width() * rng.uniform()),
                               std::floor(s.map.height() * rng.uniform()));
        } else {
          p = s.map.min + Vec2(g.radius + (s.map.width() - 2 * g.radius) * rng.uniform(),
                               g.radius + (s.map.height() - 2 * g.radius) * rng.uniform());
        }
        placed = (p - s.robot.start).norm() >= g.min_start_distance &&
                 (p - s.robot.goal).norm() >= g.min_goal_distance &&
                 !disc_hits_wall(p, g.radius, s.interior_walls);
        o.position = p;
      }
      VOMCTS_CHECK(placed, s.path, ": obstacles: a group of ", g.count,
                   " cannot be placed with the given distances");
      out.push_back(o);
    }
  }
  resolve_crowd(s, seed, next_id, out);
  // In ascending id, whatever the file's order: the world, its snapshots and
  // the episode hash (docs/record.md) list obstacles so, and a playback file
  // of the same motion (ids in any order) then gives the same episode.
  std::sort(out.begin(), out.end(), [](const ObstacleSpec& a, const ObstacleSpec& b) { return a.id < b.id; });
  return out;
}

nlohmann::json scenario_to_json(const Scenario& s, const std::vector<ObstacleSpec>& resolved) {
  using nlohmann::json;
  auto vec = [](const Vec2& v) { return json::array({v.x(), v.y()}); };
  json walls = json::array();
  for (const Segment& w : s.interior_walls) walls.push_back({vec(w.a), vec(w.b)});
  json obstacles = json::array();
  for (const ObstacleSpec& o : resolved) {
    json b = {{"type", to_string(o.behaviour.type)}};
    const BehaviourSpec& bh = o.behaviour;
    switch (bh.type) {
      case BehaviourType::intention:
        b["full_speed_probability"] = bh.full_speed_probability;
        b["speed_noise"] = bh.speed_noise;
        [[fallthrough]];
      case BehaviourType::intention_text:
        b["heading_noise"] = bh.heading_noise;
        b["remove_radius"] = bh.remove_radius;
        if (bh.goal) b["goal"] = vec(*bh.goal);
        break;
      case BehaviourType::linear: b["velocity"] = vec(bh.velocity); break;
      case BehaviourType::trefoil:
        b["direction"] = bh.direction;
        b["phase"] = bh.phase;
        b["scale"] = bh.scale;
        break;
      case BehaviourType::waypoints: {
        json pts = json::array();
        for (const Vec2& p : bh.waypoints) pts.push_back(vec(p));
        b["points"] = pts;
        b["speed"] = bh.speed;
        break;
      }
      case BehaviourType::playback:
        b["file"] = bh.playback->path;
        b["id"] = bh.playback_id;
        break;
      case BehaviourType::static_: break;
      case BehaviourType::orca:
      case BehaviourType::social_force:
      case BehaviourType::recorded: crowd_behaviour_json(bh, b); break;
    }
    obstacles.push_back({{"id", o.id}, {"position", vec(o.position)}, {"radius", o.radius},
                         {"max_speed", o.max_speed}, {"behaviour", b}});
  }
  const RobotSpec& r = s.robot;
  const EpisodeSpec& e = s.episode;
  nlohmann::json out = {{"name", s.name},
          {"description", s.description},
          {"map", {{"origin", vec(s.map.min)}, {"width", s.map.width()}, {"height", s.map.height()}}},
          {"walls", walls},
          {"robot",
           {{"start", vec(r.start)}, {"heading", r.heading}, {"goal", vec(r.goal)},
            {"radius", r.radius}, {"max_speed", r.max_speed}, {"min_speed", r.min_speed},
            {"max_turn_rate", r.max_turn_rate}}},
          {"obstacles", obstacles},
          {"episode",
           {{"dt", e.dt}, {"substeps", e.substeps}, {"max_steps", e.max_steps},
            {"collision", e.collision == CollisionMode::contact ? "contact" : "step_end"},
            {"seed", e.seed}, {"sensing_latency", e.sensing_latency},
            {"action_set", e.action_space.kind == ActionSetKind::code ? "code" : "text"},
            {"headings", e.action_space.heading_count},
            {"include_current_heading", e.action_space.include_current_heading}}},
          {"reward",
           {{"goal", s.reward.goal_reward}, {"collision", s.reward.collision_reward},
            {"out_of_bounds", s.reward.out_of_bounds_reward},
            {"distance_scale", s.reward.distance_scale},
            {"goal_tolerance", s.reward.goal_tolerance}, {"gamma", s.reward.gamma}}}};
  // Thresholds other than the defaults are part of what the scenario said.
  if (!(s.metrics == MetricSettings{})) out["metrics"] = metric_settings_json(s.metrics);
  // The paper's model writes what it always wrote; the others add theirs.
  nlohmann::json& robot = out["robot"];
  const RobotLimits& k = r.limits;
  const auto limit = [](double x) { return x == kNoLimit ? nlohmann::json(nullptr) : nlohmann::json(x); };
  if (k.model != Kinematics::heading_jump) robot["kinematics"] = to_string(k.model);
  if (r.strict_limits) robot["strict_limits"] = true;
  // Only scenarios with reacting pedestrians name their update period.
  if (std::any_of(resolved.begin(), resolved.end(), [](const ObstacleSpec& o) {
        return o.behaviour.type == BehaviourType::orca || o.behaviour.type == BehaviourType::social_force;
      }))
    out["crowd"] = {{"update_period", s.crowd_update_period},
                    {"updates_per_step", static_cast<int>(crowd_updates_per_step(e.dt, s.crowd_update_period))}};
  if (k.model == Kinematics::unicycle) {
    robot["max_accel"] = limit(k.max_accel);
    robot["max_angular_accel"] = limit(k.max_angular_accel);
  } else if (k.model == Kinematics::diff_drive) {
    robot["wheel_base"] = k.wheel_base;
    robot["max_wheel_speed"] = k.max_wheel_speed;
    robot["max_wheel_accel"] = limit(k.max_wheel_accel);
  }
  return out;
}

}  // namespace vomcts
