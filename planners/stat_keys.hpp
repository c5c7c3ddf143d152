#pragma once
// Every built-in planner's per-step statistics (the record's "scalars"),
// declared once: the planners write them and tests, docs and tools read them
// through these constants, so a misspelt name does not compile. docs/record.md
// says what each one means.
#include "core/planner.hpp"

namespace vomcts::plan_stat {

// MCTS variants (planners/mcts).
inline constexpr StatKey simulations{"simulations"};
inline constexpr StatKey tree_size{"tree_size"};
inline constexpr StatKey tree_depth{"tree_depth"};
inline constexpr StatKey root_actions{"root_actions"};
inline constexpr StatKey safe_actions{"safe_actions"};
inline constexpr StatKey best_q{"best_q"};
inline constexpr StatKey obstacles_modelled{"obstacles_modelled"};

// mcts_vo_plus (also simulations ... obstacles_modelled and nothing_safe).
inline constexpr StatKey predicted_traps{"predicted_traps"};
inline constexpr StatKey two_step_dropped{"two_step_dropped"};

// The VO fallback, shared by every VO planner (planners/vo/escape).
inline constexpr StatKey nothing_safe{"nothing_safe"};
inline constexpr StatKey escape_actions{"escape_actions"};
inline constexpr StatKey escape_margin{"escape_margin"};

// vo_planner.
inline constexpr StatKey safe_forward_length{"safe_forward_length"};
inline constexpr StatKey safe_backward_length{"safe_backward_length"};
inline constexpr StatKey safe_primitives{"safe_primitives"};

// straight.
inline constexpr StatKey heading_error{"heading_error"};

// dwa.
inline constexpr StatKey candidates{"candidates"};
inline constexpr StatKey feasible{"feasible"};
inline constexpr StatKey cost{"cost"};
inline constexpr StatKey yaw_rate{"yaw_rate"};
inline constexpr StatKey stuck{"stuck"};
inline constexpr StatKey boxed_in{"boxed_in"};
inline constexpr StatKey clearance{"clearance"};

// nmpc and nmpc_reference.
inline constexpr StatKey iterations{"iterations"};
inline constexpr StatKey final_cost{"final_cost"};
inline constexpr StatKey converged{"converged"};
inline constexpr StatKey violation{"violation"};
inline constexpr StatKey solve_time{"solve_time"};
inline constexpr StatKey shielded{"shielded"};
inline constexpr StatKey warm_start{"warm_start"};
inline constexpr StatKey start{"start"};

}  // namespace vomcts::plan_stat
