#pragma once
// Two reference planners with no search: `straight` and `stop`.
#include <vector>

#include "planners/registry.hpp"

namespace vomcts {

/// Adds `straight` (head for the goal at full speed within the turn window)
/// and `stop` (speed 0, keep the heading).
void append_simple_planners(std::vector<PlannerInfo>& out);

}  // namespace vomcts
