#include "convert.hpp"

#include <cmath>
#include <cstring>
#include <mutex>
#include <unordered_map>

#include "core/error.hpp"
#include "sim/world.hpp"

namespace vomcts::python {

namespace {

using json = nlohmann::json;

/// vomcts.Observation (python/vomcts/_types.py), looked up once.
py::object observation_type() {
  static py::object* type = new py::object(py::module_::import("vomcts._types").attr("Observation"));
  return *type;
}

/// The dtype of T, looked up once (a lookup per array was a third of the
/// observation's cost).
template <typename T>
const py::dtype& cached_dtype() {
  static const py::dtype* d = new py::dtype(py::dtype::of<T>());
  return *d;
}

template <typename T>
py::array_t<T> array(std::initializer_list<py::ssize_t> shape) {
  return py::array_t<T>(py::array(cached_dtype<T>(), std::vector<py::ssize_t>(shape)).release(),
                        false);
}

/// The observation's keys, created once.
enum class Key { robot_position, robot_heading, robot_speed, robot_turn_rate, goal, obstacle_positions,
           obstacle_radii, obstacle_max_speeds, obstacle_ids, obstacle_mask, step, episode_seed,
           key_count };
const py::str& key(Key k) {
  static const char* names[static_cast<int>(Key::key_count)] = {"robot_position", "robot_heading", "robot_speed",
                                         "robot_turn_rate", "goal", "obstacle_positions",
                                         "obstacle_radii", "obstacle_max_speeds", "obstacle_ids",
                                         "obstacle_mask", "step", "episode_seed"};
  static std::vector<py::str>* keys = [] {
    auto* v = new std::vector<py::str>;
    for (const char* n : names) v->push_back(py::reinterpret_steal<py::str>(PyUnicode_InternFromString(n)));
    return v;
  }();
  return (*keys)[static_cast<std::size_t>(k)];
}

py::object json_to_python(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(j.get<bool>());
    case json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case json::value_t::number_float: return py::float_(j.get<double>());
    case json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case json::value_t::array: {
      py::list l(j.size());
      for (std::size_t i = 0; i < j.size(); ++i) l[i] = json_to_python(j[i]);
      return l;
    }
    case json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = json_to_python(it.value());
      return d;
    }
    default: break;
  }
  return py::none();
}

double number_at(const py::handle& obs, const char* key) {
  return py::cast<double>(obs[py::str(key)]);
}

}  // namespace

namespace {

/// The sources keep_source() kept, by scenario; an entry leaves with its scenario.
std::mutex& sources_mutex() {
  static std::mutex* m = new std::mutex;
  return *m;
}
std::unordered_map<const Scenario*, ScenarioSource>& sources() {
  static auto* table = new std::unordered_map<const Scenario*, ScenarioSource>;
  return *table;
}

}  // namespace

ScenarioPtr keep_source(Scenario scenario, ScenarioSource source) {
  auto* owned = new Scenario(std::move(scenario));
  {
    const std::lock_guard<std::mutex> lock(sources_mutex());
    sources()[owned] = std::move(source);
  }
  return ScenarioPtr(owned, [](Scenario* s) {
    {
      const std::lock_guard<std::mutex> lock(sources_mutex());
      sources().erase(s);
    }
    delete s;
  });
}

std::optional<ScenarioSource> scenario_source(const Scenario& scenario) {
  const std::lock_guard<std::mutex> lock(sources_mutex());
  const auto it = sources().find(&scenario);
  if (it == sources().end()) return std::nullopt;
  return it->second;
}

int default_capacity(const Scenario& scenario) {
  const World world(scenario, scenario.episode.seed);
  return static_cast<int>(std::max(world.resolved_obstacles().size(), world.obstacles().size()));
}

void write_observation(const Snapshot& snap, int capacity, const ObservationRow& row) {
  const int present = static_cast<int>(snap.obstacles.size());
  VOMCTS_CHECK(present <= capacity, "observation: ", present, " obstacles present at step ", snap.step,
               ", more than the capacity ", capacity,
               " of the obs arrays: pass a larger obstacle_capacity to vomcts.Env");
  for (int i = 0; i < capacity; ++i) {
    const bool here = i < present;
    const ObstacleView* o = here ? &snap.obstacles[static_cast<std::size_t>(i)] : nullptr;
    row.obstacle_positions[2 * i] = here ? o->position.x() : 0.0;
    row.obstacle_positions[2 * i + 1] = here ? o->position.y() : 0.0;
    row.obstacle_radii[i] = here ? o->radius : 0.0;
    row.obstacle_max_speeds[i] = here ? o->max_speed : 0.0;
    row.obstacle_ids[i] = here ? o->id : -1;
    row.obstacle_mask[i] = here;
  }
  row.robot_position[0] = snap.robot.position.x();
  row.robot_position[1] = snap.robot.position.y();
  *row.robot_heading = snap.robot.heading;
  *row.robot_speed = snap.robot.speed;
  *row.robot_turn_rate = snap.robot.turn_rate;
  row.goal[0] = snap.spec().goal.x();
  row.goal[1] = snap.spec().goal.y();
}

py::object make_observation(const Snapshot& snap, const std::shared_ptr<Problem>& problem,
                            int capacity, std::uint64_t episode_seed) {
  const int k = capacity > 0 ? capacity : static_cast<int>(snap.obstacles.size());
  auto robot_position = array<double>({2});
  auto robot_heading = array<double>({});
  auto robot_speed = array<double>({});
  auto robot_turn_rate = array<double>({});
  auto goal = array<double>({2});
  auto positions = array<double>({k, 2});
  auto radii = array<double>({k});
  auto max_speeds = array<double>({k});
  auto ids = array<std::int64_t>({k});
  auto mask = array<bool>({k});
  write_observation(snap, k,
                    ObservationRow{robot_position.mutable_data(), robot_heading.mutable_data(),
                                   robot_speed.mutable_data(), robot_turn_rate.mutable_data(),
                                   goal.mutable_data(), positions.mutable_data(), radii.mutable_data(),
                                   max_speeds.mutable_data(), ids.mutable_data(), mask.mutable_data()});
  py::object obs = observation_type()();
  obs[key(Key::robot_position)] = robot_position;
  obs[key(Key::robot_heading)] = robot_heading;
  obs[key(Key::robot_speed)] = robot_speed;
  obs[key(Key::robot_turn_rate)] = robot_turn_rate;
  obs[key(Key::goal)] = goal;
  obs[key(Key::obstacle_positions)] = positions;
  obs[key(Key::obstacle_radii)] = radii;
  obs[key(Key::obstacle_max_speeds)] = max_speeds;
  obs[key(Key::obstacle_ids)] = ids;
  obs[key(Key::obstacle_mask)] = mask;
  // Not entries: they are not inputs of a policy (Gymnasium's convention puts them in info).
  obs.attr(key(Key::step)) = py::int_(snap.step);
  obs.attr(key(Key::episode_seed)) = py::int_(episode_seed);
  obs.attr("problem") = py::cast(problem);
  return obs;
}

std::shared_ptr<Problem> observation_problem(const py::handle& obs,
                                             const std::shared_ptr<Problem>& fallback) {
  if (fallback) return fallback;
  if (py::hasattr(obs, "problem")) {
    py::object p = obs.attr("problem");
    if (!p.is_none()) return py::cast<std::shared_ptr<Problem>>(p);
  }
  throw py::value_error(
      "plan(obs): this observation carries no problem (obs.problem); pass plan(obs, problem=env.problem)");
}

Snapshot snapshot_from_observation(const py::handle& obs, const Problem& problem) {
  Snapshot snap;
  snap.problem = &problem.spec;
  // `step`: an entry (what vomcts.Planner.plan passes) or the attribute an Observation carries.
  const py::object step = obs.contains(py::str("step")) ? py::reinterpret_borrow<py::object>(obs[py::str("step")])
                                                         : py::getattr(obs, "step", py::none());
  VOMCTS_CHECK(!step.is_none(), "plan(obs): no step: pass plan(obs, info) with the info of reset() or step()");
  snap.step = static_cast<int>(py::cast<std::int64_t>(step));
  snap.robot = problem.robot;
  const auto pos = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      obs[py::str("robot_position")]);
  VOMCTS_CHECK(pos && pos.size() == 2, "obs['robot_position'] must have shape (2,)");
  snap.robot.position = Vec2(pos.data()[0], pos.data()[1]);
  snap.robot.heading = number_at(obs, "robot_heading");
  snap.robot.speed = number_at(obs, "robot_speed");
  snap.robot.turn_rate = obs.contains(py::str("robot_turn_rate")) ? number_at(obs, "robot_turn_rate") : 0.0;
  using F = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const auto positions = F::ensure(obs[py::str("obstacle_positions")]);
  const auto radii = F::ensure(obs[py::str("obstacle_radii")]);
  const auto max_speeds = F::ensure(obs[py::str("obstacle_max_speeds")]);
  const auto ids =
      py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(obs[py::str("obstacle_ids")]);
  const auto mask = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(obs[py::str("obstacle_mask")]);
  VOMCTS_CHECK(positions && radii && max_speeds && ids && mask, "obs: obstacle arrays of the wrong type");
  const py::ssize_t k = mask.size();
  VOMCTS_CHECK(positions.size() == 2 * k && radii.size() == k && max_speeds.size() == k && ids.size() == k,
               "obs: obstacle arrays of inconsistent shapes (mask has ", k, " entries)");
  snap.obstacles.reserve(static_cast<std::size_t>(k));
  for (py::ssize_t i = 0; i < k; ++i) {
    if (!mask.data()[i]) continue;
    ObstacleView o;
    o.id = static_cast<int>(ids.data()[i]);
    o.position = Vec2(positions.data()[2 * i], positions.data()[2 * i + 1]);
    o.radius = radii.data()[i];
    o.max_speed = max_speeds.data()[i];
    snap.obstacles.push_back(o);
  }
  return snap;
}

Action action_from_python(const py::handle& action, Kinematics model) {
  const std::string shown = py::repr(action).cast<std::string>();
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1 || a.size() != 2) {
    PyErr_Clear();
    throw py::value_error("action must be two numbers (" +
                          std::string(model == Kinematics::heading_jump ? "speed, heading"
                                      : model == Kinematics::unicycle   ? "v, omega"
                                                                        : "left, right") +
                          ") for robot.kinematics " + to_string(model) + ", got " + shown);
  }
  const double first = a.data()[0];
  const double second = a.data()[1];
  if (!std::isfinite(first) || !std::isfinite(second))
    throw py::value_error("action must be finite, got " + shown);
  return command_of(model, first, second);
}

py::tuple action_to_python(const Action& action) {
  const auto [first, second] = command_numbers(action);
  return py::make_tuple(first, second);
}

py::dict stats_to_python(const PlanStats& stats) {
  return py::reinterpret_steal<py::dict>(json_to_python(stats_to_json(stats)).release());
}

py::dict contact_to_python(const ContactEvent& c) {
  return py::reinterpret_steal<py::dict>(json_to_python(contact_to_json(c)).release());
}

py::dict summary_to_python(const EpisodeRecord& record) {
  return py::reinterpret_steal<py::dict>(json_to_python(summary_to_json(record.summary)).release());
}

py::object record_to_python(const EpisodeRecord& record) { return json_to_python(to_json(record)); }

}  // namespace vomcts::python
