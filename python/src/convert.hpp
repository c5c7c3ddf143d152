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
#include <string>

#include "core/planner.hpp"
#include "core/snapshot.hpp"
#include "sim/record.hpp"
#include "sim/scenario.hpp"

namespace vomcts::python {

namespace py = pybind11;

/// The static problem of an episode as Python sees it (`env.problem`): the
/// ProblemSpec plus the robot's radius and limits, which the Snapshot keeps
/// in its RobotState. A planner rebuilds its Snapshot from (obs, problem).
struct Problem {
  ProblemSpec spec;
  RobotState robot;  ///< radius and limits; position, heading and speeds unused
};

/// A loaded scenario, shared by every Env and episode made from it.
using ScenarioPtr = std::shared_ptr<Scenario>;

/// The obstacle capacity K of the obs arrays for `scenario`: the obstacles
/// its episode seed places (docs/python.md says when to pass another).
int default_capacity(const Scenario& scenario);

/// The observation of `snapshot` (a vomcts.Observation: a dict carrying
/// `.problem`), its obstacle arrays padded to `capacity` (0: exactly the
/// obstacles present). Throws vomcts::Error when more obstacles are present
/// than `capacity`.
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
