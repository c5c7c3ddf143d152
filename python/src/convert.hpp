#pragma once
// Conversions between the C++ objects and their Python faces: the
// observation dict (the Snapshot, padded to a fixed obstacle capacity), the
// static problem, actions, planner statistics and step info. Shared by the
// Env, the C++ planners called from Python and the Python planners called
// from C++, so every path sees one layout (docs/python.md, "Observation").
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/planner.hpp"
#include "core/snapshot.hpp"
#include "sim/record.hpp"
#include "sim/scenario.hpp"

namespace vomcts::python {

namespace py = pybind11;

/// A loaded scenario, shared by every Env and episode made from it.
using ScenarioPtr = std::shared_ptr<Scenario>;

/// Where a scenario came from, so that it pickles as its text (not as a path
/// whose file may have changed since): the YAML text, the name its errors
/// use (its path, or from_yaml's name) and the folder relative playback
/// paths resolve against.
struct ScenarioSource {
  std::string text;
  std::string name;
  std::string base_dir;
};

/// `scenario` shared, with its source kept for pickling.
ScenarioPtr keep_source(Scenario scenario, ScenarioSource source);
/// The source keep_source() kept for `scenario`, or nothing (a scenario
/// built in C++ some other way).
std::optional<ScenarioSource> scenario_source(const Scenario& scenario);

/// The static problem of an episode as Python sees it (`env.problem`): the
/// ProblemSpec plus the robot's radius and limits, which the Snapshot keeps
/// in its RobotState. A planner rebuilds its Snapshot from (obs, problem).
struct Problem {
  ProblemSpec spec;
  RobotState robot;  ///< radius and limits; position, heading and speeds unused
  /// What rebuilds it (pickling): the scenario and the episode's seed and
  /// step limit. Null for the problems the C++ loop makes for Python planners.
  ScenarioPtr scenario;
  std::uint64_t seed = 0;
  int max_steps = 0;
};

/// The obstacle capacity K of the obs arrays for `scenario`: the obstacles
/// its episode seed places (docs/python.md says when to pass another).
int default_capacity(const Scenario& scenario);

/// Where one observation's arrays are written (a row of a batch, or the
/// arrays of one observation): the layout of docs/python.md "Observation",
/// obstacle arrays of `capacity` entries.
struct ObservationRow {
  double* robot_position;      ///< 2
  double* robot_heading;       ///< 1
  double* robot_speed;         ///< 1
  double* robot_turn_rate;     ///< 1
  double* goal;                ///< 2
  double* obstacle_positions;  ///< capacity x 2
  double* obstacle_radii;      ///< capacity
  double* obstacle_max_speeds; ///< capacity
  std::int64_t* obstacle_ids;  ///< capacity
  bool* obstacle_mask;         ///< capacity
};

/// Writes `snapshot` into `row`, the obstacle arrays padded to `capacity`
/// (present ones first; padding: position (0, 0), radius and speed 0, id -1,
/// mask false). Throws vomcts::Error when more obstacles are present than
/// `capacity`. Needs no GIL (the vector env calls it from its threads).
void write_observation(const Snapshot& snapshot, int capacity, const ObservationRow& row);

/// The observation of `snapshot` (a vomcts.Observation: a dict carrying
/// `.problem`, `.step` and `.episode_seed` as attributes, not entries), its
/// obstacle arrays padded to `capacity` (0: exactly the obstacles present).
/// Throws vomcts::Error when more obstacles are present than `capacity`.
py::object make_observation(const Snapshot& snapshot, const std::shared_ptr<Problem>& problem,
                            int capacity, std::uint64_t episode_seed);

/// The Snapshot an observation describes, pointing into `problem`.
Snapshot snapshot_from_observation(const py::handle& obs, const Problem& problem);

/// The problem an observation carries (its `.problem`), or `fallback`.
std::shared_ptr<Problem> observation_problem(const py::handle& obs,
                                             const std::shared_ptr<Problem>& fallback);

/// `action` (a length-2 sequence or array) as a command of `model`: (speed,
/// heading) for heading_jump, (v, omega) for unicycle, (left, right) wheel
/// speeds for diff_drive. Throws ValueError naming the value when it is not
/// two finite numbers.
Action action_from_python(const py::handle& action, Kinematics model);
/// The two numbers of `action` in its model's order.
py::tuple action_to_python(const Action& action);

py::dict stats_to_python(const PlanStats& stats);
py::dict contact_to_python(const ContactEvent& c);
/// The summary of an episode, as `vomcts run` prints and the record holds it.
py::dict summary_to_python(const EpisodeRecord& record);
/// The record as the dict `vomcts run --out` writes.
py::object record_to_python(const EpisodeRecord& record);

}  // namespace vomcts::python
