#pragma once
// Actions and the discrete action space of §3.
#include <vector>

#include "core/geometry.hpp"

namespace vomcts {

/// A robot command for one macro-step: speed along an absolute heading (§3).
/// The robot turns to `heading` at once and moves p' = p + speed t_s (cos, sin).
struct Action {
  double speed = 0.0;    ///< m/s; negative drives backwards along the heading
  double heading = 0.0;  ///< rad, absolute, in (-pi, pi]
};

/// Which discretisation of §3 builds the action set.
enum class ActionSetKind {
  code,  ///< the authors' code: speeds {-0.1,0,0.1,0.2,0.3} x (11 headings + current)
  text,  ///< the paper's text: 5 speeds in [0, v_max] x (11 headings + current)
};

/// Static description of the discrete action space.
struct ActionSpaceSpec {
  ActionSetKind kind = ActionSetKind::code;
  int heading_count = 11;          ///< headings spread over the turning window
  bool include_current_heading = true;  ///< add the current heading as a 12th
};

struct RobotState;

/// The speeds of the action set, ascending (m/s).
std::vector<double> action_speeds(const ActionSpaceSpec& spec, const RobotState& robot);

/// Headings of the action set for a robot at `heading` with turn window
/// +-max_turn (rad): linspace(heading - max_turn, heading + max_turn, n), plus
/// the current heading when asked for. Wrapped to (-pi, pi].
std::vector<double> action_headings(const ActionSpaceSpec& spec, double heading, double max_turn);

/// Appends every (speed, heading) pair of the action set to `out` (cleared first).
void build_action_set(const ActionSpaceSpec& spec, const RobotState& robot, double dt,
                      std::vector<Action>& out);

/// True when `a` is one of the actions of `set` (exact compare, as planners
/// return members of the set they built).
bool contains_action(const std::vector<Action>& set, const Action& a, double tolerance = 1e-12);

}  // namespace vomcts
