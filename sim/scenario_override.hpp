#pragma once
// Scenario overrides: YAML maps merged into a scenario file's document before
// it is read. The sweep's `overrides:` / `playback:` entries and
// `vomcts run --override` use this one merge, so a sweep cell's rerun command
// names exactly the scenario the cell ran. Not a stable SDK header (yaml-cpp).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sim/scenario.hpp"

namespace vomcts {

/// Merges `over` into the scenario document `doc`: maps key by key, anything
/// else replaced; a top-level `obstacles:` list replaces the document's, with
/// each entry's relative `playback:` path made absolute against `over_dir`
/// (so it means what the override meant wherever the scenario file lives).
/// Nodes of `over` are shared, never changed.
void merge_scenario_override(YAML::Node doc, const YAML::Node& over, const std::string& over_dir);

/// `over` as one line of flow YAML with its playback paths absolute (against
/// `over_dir`): what `--override` takes to merge the same map.
std::string override_text(const YAML::Node& over, const std::string& over_dir);

/// The scenario file `path` with `overrides` (flow or block YAML maps, their
/// relative paths against the working folder) merged in order, read and
/// checked as load_checked_scenario() does. Errors name `origin` ("--override")
/// and the override's index.
Scenario load_overridden_scenario(const std::string& path, const std::vector<std::string>& overrides,
                                  const std::string& origin = "--override");

}  // namespace vomcts
