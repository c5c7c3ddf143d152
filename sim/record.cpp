#include "sim/record.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/limits.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts {

using nlohmann::json;

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::success: return "success";
    case Outcome::collision: return "collision";
    case Outcome::out_of_bounds: return "out_of_bounds";
    case Outcome::timeout: return "timeout";
    case Outcome::invalid_action: return "invalid_action";
  }
  return "?";
}

std::optional<Outcome> outcome_from_string(const std::string& s) {
  for (Outcome o : {Outcome::success, Outcome::collision, Outcome::out_of_bounds, Outcome::timeout,
                    Outcome::invalid_action})
    if (s == to_string(o)) return o;
  return std::nullopt;
}

void hash_episode_state(Fnv1a64& h, std::int64_t step, const RobotPose& robot,
                        const std::vector<ObstacleState>& obstacles) {
  // Documented in docs/record.md: FNV-1a 64 over little-endian 8-byte words.
  h.add_i64(step);
  h.add_double(robot.position.x());
  h.add_double(robot.position.y());
  h.add_i64(static_cast<std::int64_t>(obstacles.size()));
  for (const ObstacleState& o : obstacles) {
    h.add_i64(o.id);
    h.add_double(o.position.x());
    h.add_double(o.position.y());
  }
}

std::uint64_t episode_hash(const EpisodeRecord& r) {
  Fnv1a64 h;
  hash_episode_state(h, -1, r.initial_robot, r.initial_obstacles);
  for (const StepRecord& s : r.steps) hash_episode_state(h, s.step, s.robot, s.obstacles);
  return h.value();
}

std::string hash_hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

json vec(const Vec2& v) { return json::array({v.x(), v.y()}); }

/// An int field, strictly: nlohmann's get<int>() casts 1e300 or 2^63
/// silently (undefined or wrapped); a record's integers are small.
int int_of(const json& j, const char* field) {
  const bool fits =
      j.is_number_unsigned() ? j.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
      : j.is_number_integer() ? j.get<std::int64_t>() >= INT_MIN && j.get<std::int64_t>() <= INT_MAX
                              : false;
  VOMCTS_CHECK(fits, "record: ", field, ": expected an integer in [", INT_MIN, ", ", INT_MAX, "], got ",
               j.dump());
  return static_cast<int>(j.get<std::int64_t>());
}

Vec2 read_vec(const json& j, const char* field) {
  VOMCTS_CHECK(j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number(), "record: ",
               field, ": expected [x, y]");
  return {j[0].get<double>(), j[1].get<double>()};
}

const char* kind_name(BodyKind k) { return k == BodyKind::obstacle ? "obstacle" : "wall"; }

json contact_json(const ContactEvent& c) {
  return {{"step", c.step},
          {"substep", c.substep},
          {"time", c.time},
          {"body", kind_name(c.kind)},
          {"body_id", c.body_id},
          {"border_wall", c.border_wall},
          {"point", vec(c.point)},
          {"normal", vec(c.normal)},
          {"closing_speed", c.closing_speed},
          {"robot_share", c.robot_share},
          {"obstacle_share", c.obstacle_share},
          {"fault", robot_at_fault(c) ? "robot" : "obstacle"},
          {"robot_moving", c.robot_moving},
          {"missed_by_step_end", c.missed_by_step_end}};
}

ContactEvent contact_from(const json& j) {
  ContactEvent c;
  c.step = int_of(j.at("step"), "step");
  c.substep = int_of(j.at("substep"), "substep");
  c.time = j.at("time").get<double>();
  c.kind = j.at("body").get<std::string>() == "wall" ? BodyKind::wall : BodyKind::obstacle;
  c.body_id = int_of(j.at("body_id"), "body_id");
  c.border_wall = j.at("border_wall").get<bool>();
  c.point = read_vec(j.at("point"), "contact.point");
  c.normal = read_vec(j.at("normal"), "contact.normal");
  c.closing_speed = j.at("closing_speed").get<double>();
  c.robot_share = j.at("robot_share").get<double>();
  c.obstacle_share = j.at("obstacle_share").get<double>();
  c.robot_moving = j.at("robot_moving").get<bool>();
  c.missed_by_step_end = j.at("missed_by_step_end").get<bool>();
  return c;
}

json obstacles_json(const std::vector<ObstacleState>& obs) {
  json a = json::array();
  for (const ObstacleState& o : obs) {
    json j = {{"id", o.id}, {"p", vec(o.position)}, {"r", o.radius}, {"vmax", o.max_speed}};
    if (o.velocity) j["v"] = vec(*o.velocity);
    a.push_back(std::move(j));
  }
  return a;
}

std::vector<ObstacleState> obstacles_from(const json& j) {
  std::vector<ObstacleState> out;
  for (const json& o : j) {
    ObstacleState s{int_of(o.at("id"), "id"), read_vec(o.at("p"), "obstacle.p"),
                    o.at("r").get<double>(), o.at("vmax").get<double>(), std::nullopt};
    if (o.contains("v")) s.velocity = read_vec(o.at("v"), "obstacle.v");
    out.push_back(s);
  }
  return out;
}

json robot_json(const RobotPose& p) {
  return {{"p", vec(p.position)}, {"heading", p.heading}, {"speed", p.speed}};
}

RobotPose robot_from(const json& j) {
  return {read_vec(j.at("p"), "robot.p"), j.at("heading").get<double>(),
          j.at("speed").get<double>()};
}

json intervals_json(const std::vector<AngleInterval>& v) {
  json a = json::array();
  for (const AngleInterval& i : v) a.push_back(json::array({i.lo, i.hi}));
  return a;
}

std::vector<AngleInterval> intervals_from(const json& j) {
  std::vector<AngleInterval> v;
  for (const json& i : j) v.push_back({i.at(0).get<double>(), i.at(1).get<double>()});
  return v;
}

/// The two numbers of a command: heading_jump (speed, heading), unicycle
/// (v, omega), diff_drive (left, right).
std::pair<double, double> command_pair(const Action& a) {
  switch (a.model) {
    case Kinematics::unicycle: return {a.speed, a.turn_rate};
    case Kinematics::diff_drive: return {a.wheel_left, a.wheel_right};
    case Kinematics::heading_jump: break;
  }
  return {a.speed, a.heading};
}

Action action_of(Kinematics model, double first, double second) {
  switch (model) {
    case Kinematics::unicycle: return Action::unicycle(first, second);
    case Kinematics::diff_drive: return Action::wheels(first, second);
    case Kinematics::heading_jump: break;
  }
  return {first, second};
}

Kinematics kinematics_from(const std::string& name) {
  for (const Kinematics k : {Kinematics::heading_jump, Kinematics::unicycle, Kinematics::diff_drive})
    if (name == to_string(k)) return k;
  throw Error("record: unknown kinematics '" + name + "'");
}

/// heading_jump writes {speed, heading} as it always did; the other models
/// name themselves and their command's fields.
json action_json(const Action& a) {
  switch (a.model) {
    case Kinematics::unicycle: return {{"model", "unicycle"}, {"v", a.speed}, {"omega", a.turn_rate}};
    case Kinematics::diff_drive:
      return {{"model", "diff_drive"}, {"left", a.wheel_left}, {"right", a.wheel_right}};
    case Kinematics::heading_jump: break;
  }
  return {{"speed", a.speed}, {"heading", a.heading}};
}

Action action_from(const json& j) {
  const Kinematics model =
      j.contains("model") ? kinematics_from(j.at("model").get<std::string>()) : Kinematics::heading_jump;
  switch (model) {
    case Kinematics::unicycle: return Action::unicycle(j.at("v").get<double>(), j.at("omega").get<double>());
    case Kinematics::diff_drive:
      return Action::wheels(j.at("left").get<double>(), j.at("right").get<double>());
    case Kinematics::heading_jump: break;
  }
  return {j.at("speed").get<double>(), j.at("heading").get<double>()};
}

json stats_json(const PlanStats& s) {
  json j = {{"scalars", s.scalars.values()}};
  if (s.vo_computed) {
    j["safe_forward"] = intervals_json(s.safe_forward);
    j["safe_backward"] = intervals_json(s.safe_backward);
  }
  if (!s.root_actions.empty()) {
    json a = json::array();
    for (const RootActionStat& r : s.root_actions) {
      const auto [first, second] = command_pair(r.action);
      json row = json::array({first, second, r.q, r.visits});
      if (r.action.model != Kinematics::heading_jump) row.push_back(to_string(r.action.model));
      a.push_back(row);
    }
    j["root_actions"] = a;
  }
  return j;
}

PlanStats stats_from(const json& j) {
  PlanStats s;
  s.scalars = StatScalars::from_values(j.at("scalars").get<StatScalars::Map>());
  if (j.contains("safe_forward")) {
    s.vo_computed = true;
    s.safe_forward = intervals_from(j.at("safe_forward"));
    s.safe_backward = intervals_from(j.at("safe_backward"));
  }
  if (j.contains("root_actions"))
    for (const json& a : j.at("root_actions"))
      s.root_actions.push_back(
          {action_of(a.size() > 4 ? kinematics_from(a.at(4).get<std::string>()) : Kinematics::heading_jump,
                     a.at(0).get<double>(), a.at(1).get<double>()),
           a.at(2).get<double>(), int_of(a.at(3), "root_actions[3] (visits)")});
  return s;
}

}  // namespace

json summary_to_json(const EpisodeSummary& m) {
  json summary = {{"outcome", to_string(m.outcome)},
                  {"steps", m.steps},
                  {"discounted_return", m.discounted_return},
                  {"undiscounted_return", m.undiscounted_return},
                  {"collided_while_moving", m.collided_while_moving},
                  {"any_collision", m.any_collision},
                  {"contacts", m.contacts},
                  {"contacts_missed_by_step_end", m.contacts_missed_by_step_end},
                  {"path_length", m.path_length},
                  {"min_clearance", m.min_clearance},
                  {"mean_planning_time", m.mean_planning_time},
                  {"max_planning_time", m.max_planning_time},
                  {"warnings", m.warnings},
                  {"clamped_commands", m.clamped_commands},
                  {"hash", hash_hex(m.hash)},
                  {"metrics", metrics_json(m.metrics)}};
  summary["collision"] = m.collision ? contact_json(*m.collision) : json(nullptr);
  return summary;
}

json contact_to_json(const ContactEvent& c) { return contact_json(c); }

json stats_to_json(const PlanStats& s) { return stats_json(s); }

std::pair<double, double> command_numbers(const Action& a) { return command_pair(a); }

Action command_of(Kinematics model, double first, double second) { return action_of(model, first, second); }

json to_json(const EpisodeRecord& r) {
  json walls = json::array();
  for (const Segment& s : r.world.walls) walls.push_back(json::array({vec(s.a), vec(s.b)}));
  json header = {{"version", r.version},
                 {"scenario_file", r.scenario_file},
                 {"scenario", r.scenario},
                 {"seed", r.seed},
                 {"planner", {{"name", r.planner}, {"params", r.planner_params}}},
                 {"world",
                  {{"map", {vec(r.world.map.min), vec(r.world.map.max)}},
                   {"walls", walls},
                   {"border_wall_count", r.world.border_wall_count},
                   {"goal", vec(r.world.goal)},
                   {"goal_tolerance", r.world.goal_tolerance},
                   {"robot_radius", r.world.robot_radius},
                   {"dt", r.world.dt},
                   {"substeps", r.world.substeps}}},
                 {"initial", {{"robot", robot_json(r.initial_robot)},
                              {"obstacles", obstacles_json(r.initial_obstacles)}}}};
  json steps = json::array();
  for (const StepRecord& s : r.steps) {
    json contacts = json::array();
    for (const ContactEvent& c : s.contacts) contacts.push_back(contact_json(c));
    steps.push_back({{"step", s.step},
                     {"time", s.time},
                     {"action", action_json(s.action)},
                     {"reward", s.reward},
                     {"robot", robot_json(s.robot)},
                     {"obstacles", obstacles_json(s.obstacles)},
                     {"removed", obstacles_json(s.removed)},
                     {"contacts", contacts},
                     {"planning_time", s.planning_time},
                     {"stats", stats_json(s.stats)},
                     {"warnings", s.warnings}});
    if (s.requested) steps.back()["requested"] = action_json(*s.requested);
  }
  return {{"header", header}, {"steps", steps}, {"summary", summary_to_json(r.summary)}};
}

EpisodeRecord record_from_json(const json& j) {
  // The JSON path being read, so an error says where: "steps[12].contacts[0]".
  std::string where = "header";
  try {
    EpisodeRecord r;
    const json& h = j.at("header");
    r.version = h.at("version").get<std::string>();
    r.scenario_file = h.at("scenario_file").get<std::string>();
    r.scenario = h.at("scenario");
    VOMCTS_CHECK(h.at("seed").is_number_unsigned(), "record: header.seed: expected a non-negative integer");
    r.seed = h.at("seed").get<std::uint64_t>();
    r.planner = h.at("planner").at("name").get<std::string>();
    r.planner_params = h.at("planner").at("params").get<std::map<std::string, std::string>>();
    where = "header.world";
    const json& w = h.at("world");
    r.world.map = {read_vec(w.at("map").at(0), "map"), read_vec(w.at("map").at(1), "map")};
    for (const json& s : w.at("walls"))
      r.world.walls.push_back({read_vec(s.at(0), "wall"), read_vec(s.at(1), "wall")});
    r.world.border_wall_count = int_of(w.at("border_wall_count"), "border_wall_count");
    r.world.goal = read_vec(w.at("goal"), "goal");
    r.world.goal_tolerance = w.at("goal_tolerance").get<double>();
    r.world.robot_radius = w.at("robot_radius").get<double>();
    r.world.dt = w.at("dt").get<double>();
    r.world.substeps = int_of(w.at("substeps"), "substeps");
    where = "header.initial";
    r.initial_robot = robot_from(h.at("initial").at("robot"));
    r.initial_obstacles = obstacles_from(h.at("initial").at("obstacles"));
    where = "steps";
    const json& steps = j.at("steps");
    VOMCTS_CHECK(steps.is_array(), "record: steps: expected a list");
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const json& s = steps[k];
      const std::string step_at = "steps[" + std::to_string(k) + "]";
      where = step_at;
      StepRecord st;
      st.step = int_of(s.at("step"), "step");
      st.time = s.at("time").get<double>();
      st.action = action_from(s.at("action"));
      if (s.contains("requested")) st.requested = action_from(s.at("requested"));
      st.reward = s.at("reward").get<double>();
      st.robot = robot_from(s.at("robot"));
      st.obstacles = obstacles_from(s.at("obstacles"));
      // Absent in records of earlier versions: not known, rather than none.
      if (s.contains("removed")) st.removed = obstacles_from(s.at("removed"));
      else r.removals_known = false;
      const json& contacts = s.at("contacts");
      VOMCTS_CHECK(contacts.is_array(), "record: contacts: expected a list");
      for (std::size_t i = 0; i < contacts.size(); ++i) {
        where = step_at + ".contacts[" + std::to_string(i) + "]";
        st.contacts.push_back(contact_from(contacts[i]));
      }
      where = step_at;
      st.planning_time = s.at("planning_time").get<double>();
      st.stats = stats_from(s.at("stats"));
      st.warnings = s.at("warnings").get<std::vector<std::string>>();
      r.steps.push_back(std::move(st));
    }
    where = "summary";
    const json& m = j.at("summary");
    const auto outcome = outcome_from_string(m.at("outcome").get<std::string>());
    VOMCTS_CHECK(outcome, "record: summary.outcome: unknown value");
    r.summary.outcome = *outcome;
    r.summary.steps = int_of(m.at("steps"), "steps");
    r.summary.discounted_return = m.at("discounted_return").get<double>();
    r.summary.undiscounted_return = m.at("undiscounted_return").get<double>();
    r.summary.collided_while_moving = m.at("collided_while_moving").get<bool>();
    r.summary.any_collision = m.at("any_collision").get<bool>();
    r.summary.contacts = int_of(m.at("contacts"), "contacts");
    r.summary.contacts_missed_by_step_end =
        int_of(m.at("contacts_missed_by_step_end"), "contacts_missed_by_step_end");
    r.summary.path_length = m.at("path_length").get<double>();
    r.summary.min_clearance = m.at("min_clearance").get<double>();
    r.summary.mean_planning_time = m.at("mean_planning_time").get<double>();
    r.summary.max_planning_time = m.at("max_planning_time").get<double>();
    r.summary.warnings = int_of(m.at("warnings"), "warnings");
    // Absent from records written before the world enforced the limits.
    if (m.contains("clamped_commands"))
      r.summary.clamped_commands = int_of(m.at("clamped_commands"), "clamped_commands");
    const std::string hash = m.at("hash").get<std::string>();
    VOMCTS_CHECK(hash.size() == 16 && hash.find_first_not_of("0123456789abcdef") == std::string::npos,
                 "record: summary.hash: expected 16 lower-case hex digits");
    r.summary.hash = std::stoull(hash, nullptr, 16);
    if (!m.at("collision").is_null()) r.summary.collision = contact_from(m.at("collision"));
    // Records written before the metrics were kept get them from their steps.
    r.summary.metrics = m.contains("metrics") ? metrics_from_json(m.at("metrics")) : metrics_of_record(r);
    return r;
  } catch (const json::exception& e) {
    // "[json.exception.out_of_range.403] key 'substep' not found" -> "key 'substep' not found".
    std::string what = e.what();
    if (const std::size_t b = what.find("] "); what.rfind("[json.exception", 0) == 0 && b != std::string::npos)
      what = what.substr(b + 2);
    throw Error(detail::concat("not an episode record: ", where, ": ", what));
  } catch (const Error& e) {
    // "record: step: ..." -> "record: steps[3]: step: ...".
    const std::string what = e.what();
    if (what.rfind("record: ", 0) == 0 && where != "header" && what.rfind("record: " + where, 0) != 0)
      throw Error("record: " + where + ": " + what.substr(8));
    throw;
  }
}

void verify_record(const EpisodeRecord& r) {
  const auto unique_ids = [](const std::vector<ObstacleState>& obstacles, const std::string& at) {
    std::vector<int> ids;
    for (const ObstacleState& o : obstacles) ids.push_back(o.id);
    std::sort(ids.begin(), ids.end());
    const auto dup = std::adjacent_find(ids.begin(), ids.end());
    VOMCTS_CHECK(dup == ids.end(), "record: ", at, ".obstacles: id ", dup == ids.end() ? 0 : *dup,
                 " appears twice (use --no-verify to read it anyway)");
  };
  unique_ids(r.initial_obstacles, "header.initial");
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    VOMCTS_CHECK(r.steps[k].step == static_cast<int>(k), "record: steps[", k, "].step is ", r.steps[k].step,
                 ": steps must be numbered 0, 1, ... in order (use --no-verify to read it anyway)");
    unique_ids(r.steps[k].obstacles, "steps[" + std::to_string(k) + "]");
  }
  // A record kept without its steps has only the summary's word for the hash.
  if (static_cast<int>(r.steps.size()) != r.summary.steps) return;
  const std::uint64_t h = episode_hash(r);
  VOMCTS_CHECK(h == r.summary.hash, "record: summary.hash is ", hash_hex(r.summary.hash),
               " but the states hash to ", hash_hex(h),
               ": the record was changed or is damaged (use --no-verify to read it anyway)");
}

std::string record_text(const EpisodeRecord& record) {
  // Paths and names come from users: bytes that are not UTF-8 become U+FFFD
  // rather than failing the whole record.
  return to_json(record).dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

void write_record(const EpisodeRecord& record, const std::string& path) {
  write_file_atomically(path, record_text(record));
}

EpisodeRecord read_record(const std::string& path) {
  const std::string text = read_text_file(path, limits::kRecordFileBytes);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // also out_of_range.406: a number like 1e400
    throw Error(detail::concat(path, ": not JSON: ", e.what()));
  }
  try {
    return record_from_json(j);
  } catch (const Error& e) {
    throw Error(detail::concat(path, ": ", e.what()));
  }
}

}  // namespace vomcts
