#include "render/web/viewer_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "render/web/viewer_template.hpp"

namespace vomcts::web {

using nlohmann::json;

namespace {

/// `v` to a multiple of `step` (the page's precision); -0 becomes 0.
double rounded(double v, double step) {
  const double r = std::round(v / step) * step;
  return r == 0.0 ? 0.0 : r;
}
double pos(double v) { return rounded(v, kPositionStep); }
/// `v` (m or m/s) as an integer count of kPositionStep (mm, mm/s): the
/// frames' flat arrays, a third shorter than decimals. check_viewable bounds
/// |v| by kMaxCoordinate first.
long long mm(double v) { return std::llround(v / kPositionStep); }
double ang(double v) { return rounded(v, kHeadingStep); }
/// Four significant digits (Q values, planner statistics, times); non-finite
/// values become null (JSON has no NaN).
json sig4(double v) {
  if (!std::isfinite(v)) return nullptr;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return std::strtod(buf, nullptr);
}

void check_finite(double v, const std::string& field) {
  VOMCTS_CHECK(std::isfinite(v), "record: ", field, ": not a finite number (", v,
               "): the viewer draws only finite positions, radii and headings");
  VOMCTS_CHECK(std::abs(v) <= kMaxCoordinate, "record: ", field, ": ", v, " is beyond +-", kMaxCoordinate,
               ": the viewer draws only positions, radii and speeds within it");
}
void check_finite(const Vec2& v, const std::string& field) {
  check_finite(v.x(), field + "[0]");
  check_finite(v.y(), field + "[1]");
}

void check_obstacles(const std::vector<ObstacleState>& obstacles, const std::string& at) {
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleState& o = obstacles[i];
    const std::string field = at + "[" + std::to_string(i) + "]";
    check_finite(o.position, field + ".p");
    check_finite(o.radius, field + ".r");
    VOMCTS_CHECK(o.radius > 0.0, "record: ", field, ".r: expected a radius > 0, got ", o.radius);
    check_finite(o.max_speed, field + ".vmax");
    if (o.velocity) check_finite(*o.velocity, field + ".v");
  }
}

void check_robot(const RobotPose& r, const std::string& at) {
  check_finite(r.position, at + ".p");
  check_finite(r.heading, at + ".heading");
  check_finite(r.speed, at + ".speed");
}

/// "0.2.0" -> {0, 2}; nullopt when it does not start with two numbers.
std::optional<std::pair<int, int>> major_minor(const std::string& version) {
  int major = 0, minor = 0;
  char dot = 0;
  if (std::sscanf(version.c_str(), "%d.%d%c", &major, &minor, &dot) < 2 || major < 0 || minor < 0)
    return std::nullopt;
  return std::pair{major, minor};
}

/// A number of the resolved scenario at `path`, or `fallback`.
double scenario_number(const json& scenario, std::initializer_list<const char*> path, double fallback) {
  const json* j = &scenario;
  for (const char* key : path) {
    if (!j->is_object() || !j->contains(key)) return fallback;
    j = &(*j)[key];
  }
  return j->is_number() && std::isfinite(j->get<double>()) ? j->get<double>() : fallback;
}

/// Obstacle id -> behaviour type, from the resolved scenario ("" when unknown).
std::map<int, std::string> obstacle_kinds(const json& scenario) {
  std::map<int, std::string> kinds;
  if (!scenario.is_object() || !scenario.contains("obstacles") || !scenario["obstacles"].is_array())
    return kinds;
  for (const json& o : scenario["obstacles"]) {
    if (!o.is_object() || !o.contains("id") || !o["id"].is_number_integer()) continue;
    const json* b = o.contains("behaviour") ? &o["behaviour"] : nullptr;
    if (b && b->is_object() && b->contains("type") && (*b)["type"].is_string())
      kinds[o["id"].get<int>()] = (*b)["type"].get<std::string>();
  }
  return kinds;
}

json action_data(const Action& a) {
  const auto [first, second] = command_numbers(a);
  return {{"model", to_string(a.model)}, {"u", {sig4(first), sig4(second)}}};
}

/// Surface gap from the robot to the nearest obstacle and to the nearest
/// wall (m; negative = overlap), at one state.
std::pair<double, double> clearances(const WorldInfo& w, const RobotPose& robot,
                                     const std::vector<ObstacleState>& obstacles) {
  double to_obstacle = std::numeric_limits<double>::infinity();
  for (const ObstacleState& o : obstacles)
    to_obstacle = std::min(to_obstacle, (o.position - robot.position).norm() - o.radius - w.robot_radius);
  double to_wall = std::numeric_limits<double>::infinity();
  for (const Segment& s : w.walls) to_wall = std::min(to_wall, distance_to_segment(s, robot.position) - w.robot_radius);
  return {to_obstacle, to_wall};
}

json number_or_null(double v) { return std::isfinite(v) ? json(pos(v)) : json(nullptr); }

}  // namespace

void check_viewable(const EpisodeRecord& r) {
  const auto ours = major_minor(VOMCTS_VERSION);
  const auto theirs = major_minor(r.version);
  VOMCTS_CHECK(theirs, "record: header.version: '", r.version,
               "' is not a vomcts version (MAJOR.MINOR.PATCH): not a record this viewer knows");
  VOMCTS_CHECK(ours && *theirs <= *ours, "record: header.version: written by vomcts ", r.version,
               ", newer than this vomcts " VOMCTS_VERSION
               ": its format may hold fields this viewer would draw wrongly; view it with that version");
  const WorldInfo& w = r.world;
  check_finite(w.map.min, "header.world.map[0]");
  check_finite(w.map.max, "header.world.map[1]");
  VOMCTS_CHECK(w.map.width() > 0.0 && w.map.height() > 0.0,
               "record: header.world.map: expected [min, max] corners with min < max");
  for (std::size_t i = 0; i < w.walls.size(); ++i) {
    check_finite(w.walls[i].a, "header.world.walls[" + std::to_string(i) + "][0]");
    check_finite(w.walls[i].b, "header.world.walls[" + std::to_string(i) + "][1]");
  }
  check_finite(w.goal, "header.world.goal");
  check_finite(w.goal_tolerance, "header.world.goal_tolerance");
  check_finite(w.robot_radius, "header.world.robot_radius");
  VOMCTS_CHECK(w.robot_radius > 0.0, "record: header.world.robot_radius: expected > 0, got ", w.robot_radius);
  check_finite(w.dt, "header.world.dt");
  VOMCTS_CHECK(w.dt > 0.0, "record: header.world.dt: expected > 0, got ", w.dt);
  check_robot(r.initial_robot, "header.initial.robot");
  check_obstacles(r.initial_obstacles, "header.initial.obstacles");
  VOMCTS_CHECK(r.steps.size() + 1 <= kMaxFrames, "record: steps: ", r.steps.size(),
               " steps; the viewer holds at most ", kMaxFrames - 1, " in one page");
  std::size_t states = r.initial_obstacles.size();
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const StepRecord& s = r.steps[k];
    const std::string at = "steps[" + std::to_string(k) + "]";
    check_robot(s.robot, at + ".robot");
    check_obstacles(s.obstacles, at + ".obstacles");
    check_obstacles(s.removed, at + ".removed");
    for (std::size_t i = 0; i < s.contacts.size(); ++i)
      check_finite(s.contacts[i].point, at + ".contacts[" + std::to_string(i) + "].point");
    states += s.obstacles.size();
  }
  VOMCTS_CHECK(states <= kMaxObstacleStates, "record: ", states,
               " obstacle states (obstacles present, summed over the steps); the viewer holds at most ",
               kMaxObstacleStates, " in one page");
}

json episode_data(const EpisodeRecord& r, const std::string& label) {
  check_viewable(r);
  const WorldInfo& w = r.world;
  json walls = json::array();
  for (const Segment& s : w.walls) walls.push_back({pos(s.a.x()), pos(s.a.y()), pos(s.b.x()), pos(s.b.y())});

  // One row per obstacle id: kind, radius and maximum speed where it first appears.
  const std::map<int, std::string> kinds = obstacle_kinds(r.scenario);
  json table = json::object();
  std::map<int, double> radius_of;
  const auto note = [&](const ObstacleState& o) {
    if (radius_of.count(o.id)) return;
    radius_of[o.id] = o.radius;
    const auto kind = kinds.find(o.id);
    table[std::to_string(o.id)] = {{"kind", kind == kinds.end() ? "unknown" : kind->second},
                                   {"r", pos(o.radius)},
                                   {"vmax", sig4(o.max_speed)}};
  };

  // Frames: flat [id, x, y (mm), vx, vy (mm/s), ...] per state (v 0 where the record has none).
  json frames = json::array();
  const auto frame = [&](const RobotPose& robot, const std::vector<ObstacleState>& obstacles) {
    json flat = json::array();
    json radii = json::array();
    bool radius_changed = false;
    for (const ObstacleState& o : obstacles) {
      note(o);
      const Vec2 v = o.velocity.value_or(Vec2::Zero());
      flat.push_back(o.id);
      for (double x : {o.position.x(), o.position.y(), v.x(), v.y()}) flat.push_back(mm(x));
      radii.push_back(pos(o.radius));
      radius_changed = radius_changed || o.radius != radius_of[o.id];
    }
    const auto [to_obstacle, to_wall] = clearances(w, robot, obstacles);
    json f = {{"robot", {pos(robot.position.x()), pos(robot.position.y()), ang(robot.heading), pos(robot.speed)}},
              {"o", flat},
              {"goal_distance", pos((robot.position - w.goal).norm())},
              {"clearance", number_or_null(to_obstacle)},
              {"wall_clearance", number_or_null(to_wall)}};
    if (radius_changed) f["r"] = radii;  // the table's radius otherwise
    frames.push_back(std::move(f));
  };
  frame(r.initial_robot, r.initial_obstacles);

  json steps = json::array();
  double undiscounted = 0.0;
  for (const StepRecord& s : r.steps) {
    frame(s.robot, s.obstacles);
    undiscounted += s.reward;
    json contacts = json::array();
    for (const ContactEvent& c : s.contacts) {
      contacts.push_back({{"body", c.kind == BodyKind::obstacle ? "obstacle" : "wall"},
                          {"id", c.body_id},
                          {"substep", c.substep},
                          {"point", {pos(c.point.x()), pos(c.point.y())}},
                          {"closing_speed", sig4(c.closing_speed)},
                          {"robot_share", sig4(c.robot_share)},
                          {"obstacle_share", sig4(c.obstacle_share)},
                          {"fault", robot_at_fault(c) ? "robot" : "obstacle"}});
    }
    json removed = json::array();
    for (const ObstacleState& o : s.removed) {
      note(o);
      removed.push_back({o.id, pos(o.position.x()), pos(o.position.y())});
    }
    json scalars = json::object();
    for (const auto& [name, value] : s.stats.scalars.values()) scalars[name] = sig4(value);
    json step = {{"action", action_data(s.action)},
                 {"reward", sig4(s.reward)},
                 {"return", sig4(undiscounted)},
                 {"planning_time", sig4(s.planning_time)},
                 {"scalars", scalars},
                 {"contacts", contacts},
                 {"removed", removed},
                 {"warnings", s.warnings}};
    if (s.requested) step["requested"] = action_data(*s.requested);
    if (s.stats.vo_computed) {
      const auto intervals = [](const std::vector<AngleInterval>& list) {
        json out = json::array();
        for (const AngleInterval& i : list) out.push_back({ang(i.lo), ang(i.hi)});
        return out;
      };
      step["safe_forward"] = intervals(s.stats.safe_forward);
      step["safe_backward"] = intervals(s.stats.safe_backward);
    }
    if (!s.stats.root_actions.empty()) {
      json roots = json::array();
      for (const RootActionStat& a : s.stats.root_actions) {
        const auto [first, second] = command_numbers(a.action);
        roots.push_back({sig4(first), sig4(second), sig4(a.q), a.visits});
      }
      step["root_actions"] = roots;
      step["root_model"] = to_string(s.stats.root_actions.front().action.model);
    }
    steps.push_back(std::move(step));
  }

  const json& sc = r.scenario;
  json summary = summary_to_json(r.summary);
  return {{"label", label},
          {"scenario_file", r.scenario_file},
          {"scenario_name", sc.is_object() && sc.contains("name") && sc["name"].is_string() ? sc["name"] : json("")},
          {"seed", r.seed},
          {"planner", r.planner},
          {"params", r.planner_params},
          {"version", r.version},
          {"summary", summary},
          {"world",
           {{"map", {pos(w.map.min.x()), pos(w.map.min.y()), pos(w.map.max.x()), pos(w.map.max.y())}},
            {"walls", walls},
            {"border_walls", w.border_wall_count},
            {"goal", {pos(w.goal.x()), pos(w.goal.y())}},
            {"goal_tolerance", pos(w.goal_tolerance)},
            {"robot_radius", pos(w.robot_radius)},
            {"dt", w.dt}}},
          // The robot's limits for the r1 ring and the VO arcs (the resolved
          // scenario holds them; the paper's values otherwise, as the GIF renderer).
          {"robot_limits",
           {{"max_speed", scenario_number(sc, {"robot", "max_speed"}, 0.3)},
            {"min_speed", scenario_number(sc, {"robot", "min_speed"}, -0.1)},
            {"max_turn_rate", scenario_number(sc, {"robot", "max_turn_rate"}, 1.9)}}},
          {"near_miss", r.summary.metrics.settings.near_miss},
          {"obstacles", table},
          {"frames", frames},
          {"steps", steps}};
}

std::optional<int> first_difference(const EpisodeRecord& a, const EpisodeRecord& b) {
  const auto same_state = [](const RobotPose& ra, const std::vector<ObstacleState>& oa, const RobotPose& rb,
                             const std::vector<ObstacleState>& ob) {
    if (ra.position != rb.position || ra.heading != rb.heading || oa.size() != ob.size()) return false;
    for (std::size_t i = 0; i < oa.size(); ++i)
      if (oa[i].id != ob[i].id || oa[i].position != ob[i].position) return false;
    return true;
  };
  const auto same_action = [](const Action& x, const Action& y) {
    return x.model == y.model && command_numbers(x) == command_numbers(y);
  };
  if (!same_state(a.initial_robot, a.initial_obstacles, b.initial_robot, b.initial_obstacles)) return 0;
  const std::size_t common = std::min(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < common; ++k) {
    if (!same_action(a.steps[k].action, b.steps[k].action)) return static_cast<int>(k);
    if (!same_state(a.steps[k].robot, a.steps[k].obstacles, b.steps[k].robot, b.steps[k].obstacles))
      return static_cast<int>(k + 1);
  }
  if (a.steps.size() != b.steps.size()) return static_cast<int>(common);  // one decided, the other had ended
  return std::nullopt;
}

void check_comparable(const EpisodeRecord& a, const std::string& label_a, const EpisodeRecord& b,
                      const std::string& label_b) {
  VOMCTS_CHECK(a.seed == b.seed, label_a, " (seed ", a.seed, ") and ", label_b, " (seed ", b.seed,
               ") are episodes of different seeds: view compares two records of one scenario and seed");
  if (a.scenario == b.scenario) return;
  const auto name = [](const EpisodeRecord& r) {
    return r.scenario.is_object() && r.scenario.contains("name") && r.scenario["name"].is_string()
               ? r.scenario["name"].get<std::string>()
               : std::string("?");
  };
  // The first top-level block of the resolved scenarios that differs.
  std::string where = "the resolved scenario";
  if (a.scenario.is_object() && b.scenario.is_object())
    for (const auto& [key, value] : a.scenario.items())
      if (!b.scenario.contains(key) || b.scenario[key] != value) {
        where = "the resolved scenario's '" + key + "'";
        break;
      }
  throw Error(detail::concat(label_a, " (scenario '", name(a), "') and ", label_b, " (scenario '", name(b),
                             "') are episodes of different scenarios (", where,
                             " differs): view compares two records of one scenario and seed"));
}

json compare_data(const EpisodeRecord& a, const std::string& label_a, const EpisodeRecord& b,
                  const std::string& label_b, const std::string& generator) {
  check_comparable(a, label_a, b, label_b);
  const auto difference = first_difference(a, b);
  return {{"kind", "compare"},
          {"generator", generator},
          {"episodes", {episode_data(a, label_a), episode_data(b, label_b)}},
          {"first_difference", difference ? json(*difference) : json(nullptr)}};
}

namespace {

/// `page` with `data` as its one JSON block.
std::string fill_template(std::string_view page, const json& data) {
  // '<' occurs in JSON text only inside strings, where \u003c means the same:
  // no scenario name or warning can then close the script element early.
  const std::string text = data.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(text.size() + 64);
  for (char c : text) {
    if (c == '<') escaped += "\\u003c";
    else escaped += c;
  }
  const std::string_view marker = kViewerDataMarker;
  const std::size_t at = page.find(marker);
  VOMCTS_CHECK(at != std::string_view::npos, "viewer: the built-in page has no data marker (a build error)");
  std::string out;
  out.reserve(page.size() + escaped.size());
  out.append(page.substr(0, at));
  out.append(escaped);
  out.append(page.substr(at + marker.size()));
  return out;
}

}  // namespace

std::string page_html(const json& data) { return fill_template(viewer_template(), data); }

std::string dashboard_html(const json& data) { return fill_template(dashboard_template(), data); }

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

}  // namespace vomcts::web
