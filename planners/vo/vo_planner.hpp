#pragma once
// VO_PLANNER (REFERENCE.md §5): each step, the VO goal-directed sampler of
// Algorithm 3 with epsilon 0. Safe by construction, no search.
#include <vector>

#include "planners/registry.hpp"

namespace vomcts {

/// Registers `vo_planner`.
void append_vo_planners(std::vector<PlannerInfo>& out);

}  // namespace vomcts
