#include "sim/crowd/crowd_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"
#include "sim/crowd/recorded.hpp"
#include "sim/speed_declaration.hpp"

namespace vomcts {

namespace {

const char* to_string(GoalRule g) {
  switch (g) {
    case GoalRule::fixed: return "fixed";
    case GoalRule::random: return "random";
    case GoalRule::waypoints: return "waypoints";
  }
  return "?";
}

std::string resolve_path(const std::string& file, const std::string& base) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? file : (std::filesystem::path(base) / p).lexically_normal().string();
}

/// The part of segment s inside `b` (Liang-Barsky), or false when none is.
bool clip_to(const Bounds& b, Segment& s) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = s.b - s.a;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = b.min[axis] - s.a[axis], hi = b.max[axis] - s.a[axis];
    if (d[axis] == 0.0) {
      if (lo > 0.0 || hi < 0.0) return false;
      continue;
    }
    double ta = lo / d[axis], tb = hi / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const Vec2 a = s.a + t0 * d;
  s.b = b.clamp(s.a + t1 * d);
  s.a = b.clamp(a);
  return (s.a - s.b).norm() > 1e-6;
}

Bounds read_box(const YamlReader& r, const YAML::Node& n, const std::string& field) {
  if (!n.IsSequence() || n.size() != 2) r.fail(n, field, "expected [[x_min, y_min], [x_max, y_max]]");
  Bounds b{r.vec2(n[0], field + "[0]"), r.vec2(n[1], field + "[1]")};
  if (b.max.x() <= b.min.x() || b.max.y() <= b.min.y())
    r.fail(n, field, "the second corner must lie above and right of the first");
  return b;
}

/// The starts placed so far, bucketed in square cells of the separation:
/// whether a new start keeps its distance reads the 3x3 cells around it, not
/// every start (placement of n pedestrians is O(n), not O(n^2)). The answer
/// is the one a scan of every start gives.
class SeparationGrid {
 public:
  explicit SeparationGrid(double separation) : separation_(separation) {}
  /// No start placed is nearer than the separation to `p`.
  bool clear(const Vec2& p) const {
    const auto [cx, cy] = cell(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Vec2& q : it->second)
          if ((q - p).norm() < separation_) return false;
      }
    return true;
  }
  void add(const Vec2& p) {
    const auto [cx, cy] = cell(p);
    cells_[key(cx, cy)].push_back(p);
  }

 private:
  std::pair<std::int64_t, std::int64_t> cell(const Vec2& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / separation_)),
            static_cast<std::int64_t>(std::floor(p.y() / separation_))};
  }
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return (static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xffffffffu);
  }
  double separation_;
  std::unordered_map<std::uint64_t, std::vector<Vec2>> cells_;
};

bool disc_hits(const Vec2& c, double r, const std::vector<Segment>& walls) {
  for (const Segment& w : walls)
    if (distance_to_segment(w, c) < r) return true;
  return false;
}

}  // namespace

bool is_crowd_behaviour(const std::string& type) { return type == "orca" || type == "social_force"; }

BehaviourSpec read_crowd_behaviour(const YamlReader& r, const YAML::Node& node, const std::string& field,
                                   const std::string& type, const Bounds& map) {
  BehaviourSpec b;
  const bool orca = type == "orca";
  b.type = orca ? BehaviourType::orca : BehaviourType::social_force;
  const YAML::Node m = node.IsMap() ? node : YAML::Node(YAML::NodeType::Map);
  if (node.IsMap()) {
    if (orca)
      r.check_keys(node, field, {"type", "preferred_speed", "goal", "goals", "points", "goal_radius",
                                 "sees_robot", "robot_responsibility", "neighbor_distance",
                                 "max_neighbors", "time_horizon", "time_horizon_obst", "safety_margin"});
    else
      r.check_keys(node, field, {"type", "preferred_speed", "goal", "goals", "points", "goal_radius",
                                 "sees_robot", "neighbor_distance", "relaxation_time",
                                 "interaction_strength", "interaction_range"});
  }
  CrowdSpec& c = b.crowd;
  c.preferred_speed = r.real(m, "preferred_speed", field, 0.0, 0.0, 100.0);
  if (m["goal"].IsDefined()) {
    c.goal = r.vec2(m["goal"], field + ".goal");
    if (!map.contains(*c.goal)) r.fail(m["goal"], field + ".goal", "outside the map");
  }
  const std::string rule = r.choice(m, "goals", field, "fixed", {"fixed", "random", "waypoints"});
  c.goal_rule = rule == "fixed" ? GoalRule::fixed : rule == "random" ? GoalRule::random : GoalRule::waypoints;
  if (const YAML::Node pts = m["points"]; pts.IsDefined()) {
    if (c.goal_rule != GoalRule::waypoints) r.fail(pts, field + ".points", "only with goals: waypoints");
    if (!pts.IsSequence() || pts.size() < 1) r.fail(pts, field + ".points", "expected a list of [x, y] points");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string f = field + ".points[" + std::to_string(i) + "]";
      c.waypoints.push_back(r.vec2(pts[i], f));
      if (!map.contains(c.waypoints.back())) r.fail(pts[i], f, "outside the map");
    }
  }
  c.goal_radius = r.real(m, "goal_radius", field, c.goal_radius, 1e-3, 1e6);
  c.sees_robot = r.boolean(m, "sees_robot", field, true);
  c.neighbor_distance = r.real(m, "neighbor_distance", field, c.neighbor_distance, 0.0, 100.0);
  if (orca) {
    c.robot_responsibility = r.real(m, "robot_responsibility", field, c.robot_responsibility, 0.0, 1.0);
    c.max_neighbors = static_cast<int>(r.integer(m, "max_neighbors", field, c.max_neighbors, 0, 1000));
    c.time_horizon = r.real(m, "time_horizon", field, c.time_horizon, 1e-3, 1e3);
    c.time_horizon_obst = r.real(m, "time_horizon_obst", field, c.time_horizon_obst, 1e-3, 1e3);
    c.safety_margin = r.real(m, "safety_margin", field, c.safety_margin, 0.0, 10.0);
  } else {
    c.relaxation_time = r.real(m, "relaxation_time", field, c.relaxation_time, 1e-3, 100.0);
    c.interaction_strength = r.real(m, "interaction_strength", field, c.interaction_strength, 0.0, 1e6);
    c.interaction_range = r.real(m, "interaction_range", field, c.interaction_range, 1e-3, 10.0);
  }
  return b;
}

void read_crowd_generator(const YamlReader& r, const YAML::Node& e, const std::string& field, Scenario& s) {
  r.check_keys(e, field, {"generator", "count", "radius", "max_speed", "behaviour", "center",
                          "circle_radius", "side", "region", "end_length"});
  CrowdGenerator g;
  g.where = r.where(e, field);
  const std::string layout = r.choice(e, "generator", field, "",
                                      {"circle_crossing", "square_crossing", "bidirectional_flow"});
  g.layout = layout == "circle_crossing"  ? CrowdLayout::circle_crossing
             : layout == "square_crossing" ? CrowdLayout::square_crossing
                                           : CrowdLayout::bidirectional_flow;
  r.required(e, "count", field);
  g.count = static_cast<int>(r.integer(e, "count", field, 0, 1, 100000));
  g.radius = r.real(e, "radius", field, 0.3, 1e-3, 100.0);
  g.max_speed = r.real(e, "max_speed", field, 1.0, 0.0, 100.0);
  const YAML::Node bh = r.required(e, "behaviour", field);
  const std::string type = bh.IsScalar() ? r.text(bh, field + ".behaviour")
                                         : r.text(r.required(bh, "type", field + ".behaviour"), field + ".behaviour.type");
  if (!is_crowd_behaviour(type))
    r.fail(bh, field + ".behaviour", "a generator's pedestrians are orca or social_force, not '" + type + "'");
  const BehaviourSpec b = read_crowd_behaviour(r, bh, field + ".behaviour", type, s.map);
  if (b.crowd.goal) r.fail(bh["goal"], field + ".behaviour.goal", "the generator sets each goal");
  g.model = b.type == BehaviourType::orca ? CrowdModel::orca : CrowdModel::social_force;
  g.crowd = b.crowd;
  const Vec2 mid = 0.5 * (s.map.min + s.map.max);
  g.center = e["center"].IsDefined() ? r.vec2(e["center"], field + ".center") : mid;
  if (!s.map.contains(g.center)) r.fail(e["center"], field + ".center", "outside the map");
  if (g.layout == CrowdLayout::circle_crossing) {
    g.size = r.real(e, "circle_radius", field, 0.4 * std::min(s.map.width(), s.map.height()), 1e-3, 1e5);
    if (!s.map.contains_disc(g.center, g.size + g.radius))
      r.fail(e, field + ".circle_radius", "the circle does not fit in the map");
  } else if (g.layout == CrowdLayout::square_crossing) {
    g.size = r.real(e, "side", field, 0.8 * std::min(s.map.width(), s.map.height()), 1e-3, 1e5);
    if (!s.map.contains_disc(g.center, 0.5 * g.size * std::sqrt(2.0)) &&
        !(s.map.contains(g.center - Vec2::Constant(0.5 * g.size)) &&
          s.map.contains(g.center + Vec2::Constant(0.5 * g.size))))
      r.fail(e, field + ".side", "the square does not fit in the map");
  } else {
    g.region = e["region"].IsDefined() ? read_box(r, e["region"], field + ".region") : s.map;
    if (!s.map.contains(g.region.min) || !s.map.contains(g.region.max))
      r.fail(e["region"], field + ".region", "the corridor leaves the map");
    g.end_length = r.real(e, "end_length", field, 0.25 * g.region.width(), 1e-3, 1e5);
  }
  s.generators.push_back(g);
}

void read_recorded_source(const YamlReader& r, const YAML::Node& e, const std::string& field,
                          const std::string& base, Scenario& s) {
  r.check_keys(e, field, {"recorded", "format", "fps", "seconds_per_frame", "start_time", "end_time",
                          "window_stride", "start_clearance", "transform", "crop", "radius", "max_gap", "max_speed",
                          "speed_check", "walls_from"});
  RecordedSource src;
  const std::string file = resolve_path(r.text(e["recorded"], field + ".recorded"), base);
  const RecordedFormat format =
      r.choice(e, "format", field, "obsmat", {"obsmat", "trajnet"}) == "obsmat" ? RecordedFormat::obsmat
                                                                               : RecordedFormat::trajnet;
  // The time base is never guessed from the file: the data sets annotate every
  // 0.4 s at 15 (ETH) or 25 (UCY) video frames per second.
  if (e["fps"].IsDefined() == e["seconds_per_frame"].IsDefined())
    r.fail(e, field, "give exactly one of fps or seconds_per_frame (the recording's video frame rate)");
  const double spf = e["fps"].IsDefined() ? 1.0 / r.real(e, "fps", field, 1.0, 1e-6, 1e6)
                                          : r.real(e, "seconds_per_frame", field, 1.0, 1e-9, 1e6);
  SceneTransform t;
  if (const YAML::Node tn = e["transform"]; tn.IsDefined()) {
    r.check_keys(tn, field + ".transform", {"flip_x", "flip_y", "rotate", "translate"});
    t.flip_x = r.boolean(tn, "flip_x", field + ".transform", false);
    t.flip_y = r.boolean(tn, "flip_y", field + ".transform", false);
    t.rotate = r.real(tn, "rotate", field + ".transform", 0.0, -360.0, 360.0) * kPi / 180.0;
    if (tn["translate"].IsDefined()) t.translate = r.vec2(tn["translate"], field + ".transform.translate");
  }
  RecordedScene scene;
  try {
    scene = load_recorded(file, format, spf, t);
  } catch (const Error& err) {
    r.fail(e["recorded"], field + ".recorded", err.what());
  }
  src.file = file;
  src.tracks = scene.tracks;
  src.annotation_step = scene.annotation_step;
  src.start_time = r.real(e, "start_time", field, scene.first_time, -1e9, 1e9);
  src.end_time = r.real(e, "end_time", field, scene.last_time, -1e9, 1e9);
  if (src.end_time <= src.start_time) {
    if (!e["start_time"].IsDefined() && !e["end_time"].IsDefined())
      r.fail(e["recorded"], field + ".recorded",
             detail::concat(file, ": every annotation is at one time (", scene.first_time,
                            " s): a recording must span more than one frame"));
    r.fail(e["end_time"].IsDefined() ? e["end_time"] : e["start_time"],
           field + (e["end_time"].IsDefined() ? ".end_time" : ".start_time"),
           detail::concat("end_time ", src.end_time, " s must be after start_time ", src.start_time, " s"));
  }
  src.window_stride = r.real(e, "window_stride", field, RecordedSource{}.window_stride, 1e-3, 1e9);
  src.start_clearance = r.real(e, "start_clearance", field, RecordedSource{}.start_clearance, 0.0, 1e3);
  // In annotation steps; below 1 every step between annotations would be a
  // hidden gap: people would blink, and planners be told max_speed 0.
  src.max_gap = r.real(e, "max_gap", field, 2.0, 1.0, 1e6) * scene.annotation_step;
  {
    // The window search (clear_window_start) tries up to this many starts
    // per seed, each over every pedestrian: bounded here, before any seed.
    const double starts = std::min(std::ceil(src.window_stride / src.annotation_step),
                                   std::floor((src.end_time - src.start_time) / src.annotation_step) + 1);
    const double work = starts * static_cast<double>(src.tracks->size());
    if (work > limits::kWindowSearchSamples)
      r.fail(e["window_stride"].IsDefined() ? e["window_stride"] : e, field + ".window_stride",
             detail::concat("the search for a window start clear of the robot would try ", starts,
                            " starts x ", src.tracks->size(), " pedestrians (more than ",
                            limits::kWindowSearchSamples, "): use a window_stride of at most ",
                            std::floor(limits::kWindowSearchSamples / static_cast<double>(src.tracks->size())) *
                                src.annotation_step,
                            " s"));
  }
  src.crop = e["crop"].IsDefined() ? read_box(r, e["crop"], field + ".crop") : s.map;
  // Centres stay inside the map: the crop is cut to it.
  src.crop.min = src.crop.min.cwiseMax(s.map.min);
  src.crop.max = src.crop.max.cwiseMin(s.map.max);
  src.radius = r.real(e, "radius", field, 0.3, 1e-3, 100.0);
  // Without max_speed, as with from_data, planners are told each person's own
  // fastest speed. A number is one bound for everyone, checked against the
  // fastest person as every loader checks it (a bound the data break would
  // be a lie to the planners, unless speed_check: warn).
  const SpeedDeclaration speed = read_speed_declaration(r, e, field);
  if (e["max_speed"].IsDefined() && !speed.from_data) {
    double fastest = 0.0;
    int who = 0;
    for (const RecordedTrack& tr : *src.tracks)
      if (const double v = track_max_speed(tr, src.max_gap); v > fastest) fastest = v, who = tr.source_id;
    src.max_speed = checked_max_speed(r, e, field, speed, fastest,
                                      detail::concat(file, ": pedestrian ", who));
  }
  if (const YAML::Node w = e["walls_from"]; w.IsDefined()) {
    const std::string xml = resolve_path(r.text(w, field + ".walls_from"), base);
    std::vector<Segment> walls;
    try {
      walls = load_map_xml(xml, t);
    } catch (const Error& err) {
      r.fail(w, field + ".walls_from", err.what());
    }
    // Hand-drawn segments may extend beyond the annotated area: kept where inside the map.
    for (Segment seg : walls)
      if (clip_to(s.map, seg)) s.interior_walls.push_back(seg);
  }
  s.recorded.push_back(src);
}

namespace {

/// The window start at or after `nominal` (by whole annotation steps, less
/// than one stride on) at which every person present is at least
/// `start_clearance` from the robot's start disc; if none is, the start with
/// the largest gap (the first of equals).
double clear_window_start(const Scenario& s, const RecordedSource& src, double nominal) {
  double best = nominal, best_gap = -std::numeric_limits<double>::infinity();
  for (long shift = 0; static_cast<double>(shift) * src.annotation_step < src.window_stride; ++shift) {
    const double t = nominal + static_cast<double>(shift) * src.annotation_step;
    if (t > src.end_time) break;
    double gap = std::numeric_limits<double>::infinity();
    for (const RecordedTrack& tr : *src.tracks)
      if (const auto p = sample_track(tr, t, src.max_gap, src.crop))
        gap = std::min(gap, (*p - s.robot.start).norm() - s.robot.radius - src.radius);
    if (gap >= src.start_clearance) return t;
    if (gap > best_gap) best = t, best_gap = gap;
  }
  return best;
}

}  // namespace

void resolve_crowd(const Scenario& s, std::uint64_t seed, int& next_id, std::vector<ObstacleSpec>& out) {
  Rng rng(derive_seed(seed, "crowd_placement"));
  for (const CrowdGenerator& g : s.generators) {
    const double separation = 2.0 * g.radius + 0.1;
    SeparationGrid starts(separation);
    for (int k = 0; k < g.count; ++k) {
      Vec2 start = g.center, goal = g.center;
      bool placed = false;
      for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
        if (g.layout == CrowdLayout::circle_crossing) {
          const double a = rng.uniform(0.0, 2.0 * kPi);
          start = g.center + g.size * unit(a);
          goal = g.center - g.size * unit(a);
        } else if (g.layout == CrowdLayout::square_crossing) {
          const double h = 0.5 * g.size;
          const double side = rng.bernoulli(0.5) ? 1.0 : -1.0;
          start = g.center + Vec2(side * rng.uniform(0.0, h), rng.uniform(-h, h));
          goal = g.center + Vec2(-side * rng.uniform(0.0, h), rng.uniform(-h, h));
        } else {
          const Bounds& c = g.region;
          const bool rightwards = k % 2 == 0;
          const double y0 = rng.uniform(c.min.y() + g.radius, c.max.y() - g.radius);
          const double y1 = rng.uniform(c.min.y() + g.radius, c.max.y() - g.radius);
          const double near = rng.uniform(g.radius, g.end_length);
          const double far = rng.uniform(g.radius, g.end_length);
          start = rightwards ? Vec2(c.min.x() + near, y0) : Vec2(c.max.x() - near, y0);
          goal = rightwards ? Vec2(c.max.x() - far, y1) : Vec2(c.min.x() + far, y1);
        }
        placed = s.map.contains_disc(start, g.radius) && s.map.contains(goal) &&
                 (start - s.robot.start).norm() >= g.radius + s.robot.radius + 0.5 &&
                 !disc_hits(start, g.radius, s.interior_walls) && starts.clear(start);
      }
      VOMCTS_CHECK(placed, g.where, ": cannot place ", g.count, " pedestrians apart from each other and the robot (placed ",
                   k, " with seed ", seed, "): fewer, smaller, or a larger area");
      starts.add(start);
      ObstacleSpec o;
      o.id = next_id++;
      o.position = start;
      o.radius = g.radius;
      o.max_speed = g.max_speed;
      o.behaviour.type = g.model == CrowdModel::orca ? BehaviourType::orca : BehaviourType::social_force;
      o.behaviour.crowd = g.crowd;
      o.behaviour.crowd.goal = goal;
      // waypoints: back and forth between the generated goal and the start.
      if (g.crowd.goal_rule == GoalRule::waypoints && g.crowd.waypoints.empty())
        o.behaviour.crowd.waypoints = {start, goal};
      out.push_back(o);
    }
  }
  const double duration = s.episode.max_steps * s.episode.dt;
  for (const RecordedSource& src : s.recorded) {
    // Window k starts at start_time + k * stride; seed s is window s mod K.
    const double span = src.end_time - src.start_time - duration;
    const std::uint64_t windows =
        span > 0.0 ? static_cast<std::uint64_t>(std::floor(span / src.window_stride)) + 1 : 1;
    const std::uint64_t k = seed % windows;
    const double offset = clear_window_start(s, src, src.start_time + static_cast<double>(k) * src.window_stride);
    const double end = std::min(offset + duration, src.end_time);
    for (std::size_t i = 0; i < src.tracks->size(); ++i) {
      const RecordedTrack& tr = (*src.tracks)[i];
      if (tr.times.back() < offset || tr.times.front() > end) continue;
      // The first step time at which it is in the world: where it enters.
      const int first_step = static_cast<int>(std::max(0.0, std::floor((tr.times.front() - offset) / s.episode.dt)));
      std::optional<Vec2> at;
      for (int step = first_step; offset + step * s.episode.dt <= end + 1e-9 && !at; ++step)
        at = sample_track(tr, offset + step * s.episode.dt, src.max_gap, src.crop);
      if (!at) continue;
      ObstacleSpec o;
      o.id = next_id++;
      o.position = *at;
      o.radius = src.radius;
      o.max_speed = src.max_speed ? *src.max_speed : track_max_speed(tr, src.max_gap);
      o.behaviour.type = BehaviourType::recorded;
      o.behaviour.recorded.tracks = src.tracks;
      o.behaviour.recorded.file = src.file;
      o.behaviour.recorded.track = i;
      o.behaviour.recorded.time_offset = offset;
      o.behaviour.recorded.max_gap = src.max_gap;
      o.behaviour.recorded.crop = src.crop;
      out.push_back(o);
    }
  }
}

void crowd_behaviour_json(const BehaviourSpec& b, nlohmann::json& out) {
  using nlohmann::json;
  auto vec = [](const Vec2& v) { return json::array({v.x(), v.y()}); };
  if (b.type == BehaviourType::recorded) {
    const RecordedSpec& r = b.recorded;
    out["file"] = r.file;
    out["source_id"] = (*r.tracks)[r.track].source_id;
    out["time_offset"] = r.time_offset;
    out["max_gap"] = r.max_gap;
    out["crop"] = json::array({vec(r.crop.min), vec(r.crop.max)});
    return;
  }
  const CrowdSpec& c = b.crowd;
  out["preferred_speed"] = c.preferred_speed;
  if (c.goal) out["goal"] = vec(*c.goal);
  out["goals"] = to_string(c.goal_rule);
  if (!c.waypoints.empty()) {
    json pts = json::array();
    for (const Vec2& p : c.waypoints) pts.push_back(vec(p));
    out["points"] = pts;
  }
  out["goal_radius"] = c.goal_radius;
  out["sees_robot"] = c.sees_robot;
  out["neighbor_distance"] = c.neighbor_distance;
  if (b.type == BehaviourType::orca) {
    out["robot_responsibility"] = c.robot_responsibility;
    out["max_neighbors"] = c.max_neighbors;
    out["time_horizon"] = c.time_horizon;
    out["time_horizon_obst"] = c.time_horizon_obst;
    out["safety_margin"] = c.safety_margin;
  } else {
    out["relaxation_time"] = c.relaxation_time;
    out["interaction_strength"] = c.interaction_strength;
    out["interaction_range"] = c.interaction_range;
  }
}

}  // namespace vomcts
