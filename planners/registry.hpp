#pragma once
// The planner registry: each planner declares its parameters once; the CLI and
// scenario files set them by name; `vomcts planners` lists them.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/planner.hpp"

namespace vomcts {

struct PlannerInfo {
  std::string name;
  std::string doc;  ///< one line
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Planner>(const Params&)> make;
};

/// Every planner vomcts ships, in listing order.
const std::vector<PlannerInfo>& planner_registry();

/// The entry named `name`; throws vomcts::Error listing the known names.
const PlannerInfo& find_planner(const std::string& name);

/// Default parameters of `name`.
Params default_params(const std::string& name);

/// Builds `name` with `params` (from default_params(name), possibly modified).
std::unique_ptr<Planner> make_planner(const std::string& name, const Params& params);

}  // namespace vomcts
