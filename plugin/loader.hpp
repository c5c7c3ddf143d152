#pragma once
// Loads planner plugins (core/plugin.hpp, docs/sdk.md) and registers their
// planners. A plugin stays loaded until the process ends: its planners'
// code lives in it.
#include <deque>
#include <string>
#include <vector>

namespace vomcts {

struct LoadedPlugin {
  std::string file;                   ///< absolute path, links followed
  std::string hash;                   ///< FNV-1a 64 of the file's bytes, 16 hex digits
  std::vector<std::string> planners;  ///< names it registered
};

/// Loads the plugin at `path` and registers its planners, all or none. Loading
/// the same file again (after following links) returns the first load. Throws
/// vomcts::Error naming `path` when the file is missing, is not a shared
/// library, lacks the entry symbol, was built against another plugin ABI,
/// its registration throws or registers nothing, or a planner name is taken
/// (by a built-in or another plugin) or invalid.
const LoadedPlugin& load_plugin(const std::string& path);

struct PlannerInfo;

/// Empty when a plugin may register `info`, else why not: the registry's
/// rules (a new, plain name, a factory, valid parameter declarations) and the
/// plugin's texts (declaration docs, parameter names `--set` can set, no
/// control characters where `vomcts planners` prints them).
std::string plugin_planner_problem(const PlannerInfo& info);

/// load_plugin for each path, in order.
void load_plugins(const std::vector<std::string>& paths);

/// Every plugin loaded so far, in load order.
const std::deque<LoadedPlugin>& loaded_plugins();

}  // namespace vomcts
