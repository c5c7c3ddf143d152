#pragma once
// The planner registry: each planner declares its parameters once; the CLI and
// scenario files set them by name; `vomcts planners` lists them. Built-in
// planners are registered on first use; plugins (plugin/loader.hpp) and a
// user's own program (register_planner) add theirs before episodes run.
#include <deque>
#include <memory>
#include <string>

#include "core/params.hpp"
#include "core/planner.hpp"

namespace vomcts {

/// Every registered planner: the built-ins in listing order, then the added
/// ones in the order they were added. Entries never move (a deque), so a
/// reference from find_planner stays valid. Registration is not thread-safe:
/// register before running episodes on several threads.
const std::deque<PlannerInfo>& planner_registry();

/// Why `info` cannot be registered ("" when it can): an empty or non-plain
/// name, no factory, invalid parameter declarations, or a name already taken
/// (the message says by whom: built in, or which plugin file).
std::string registration_problem(const PlannerInfo& info);

/// Adds `info` to the registry; throws vomcts::Error with registration_problem().
void register_planner(PlannerInfo info);

/// The entry named `name`; throws vomcts::Error listing the known names.
const PlannerInfo& find_planner(const std::string& name);

/// Default parameters of `name`.
Params default_params(const std::string& name);

/// "real" / "int" / "bool" / "choice": a parameter's type as `vomcts
/// planners` (and the Python vomcts.planners()) list it.
const char* param_type_name(ParamType type);

/// Builds `name` with `params` (from default_params(name), possibly modified).
/// A plugin planner's factory that throws, or returns nothing, becomes a
/// vomcts::Error naming the planner and its plugin file.
std::unique_ptr<Planner> make_planner(const std::string& name, const Params& params);

}  // namespace vomcts
