#pragma once
// An obstacle entry's declared `max_speed` (a number, or `from_data`) and its
// `speed_check` (error | warn): one reading and one check for every loader of
// moving obstacles (behaviours, playback files, recorded pedestrians;
// docs/scenarios.md, "max_speed").
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "sim/yaml_reader.hpp"

namespace vomcts {

struct SpeedDeclaration {
  double value = 0.2;       ///< m/s, when a number is given (or the default)
  bool from_data = false;   ///< max_speed: from_data
  bool warn_only = false;   ///< speed_check: warn
};

/// Reads `max_speed` and `speed_check` of entry `e`.
SpeedDeclaration read_speed_declaration(const YamlReader& r, const YAML::Node& e, const std::string& field);

/// The max_speed planners are told for an obstacle that moves at `known`
/// (when known): the declaration, unless that is below `known` (an error
/// naming `what`, or with speed_check: warn the world's counted warning), or
/// `from_data` (then `known`).
double checked_max_speed(const YamlReader& r, const YAML::Node& e, const std::string& field,
                         const SpeedDeclaration& d, std::optional<double> known, const std::string& what);

}  // namespace vomcts
