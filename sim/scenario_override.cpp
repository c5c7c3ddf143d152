#include "sim/scenario_override.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "sim/atomic_file.hpp"
#include "sim/planner_choice.hpp"
#include "sim/yaml_reader.hpp"

namespace vomcts {

namespace {

namespace fs = std::filesystem;

std::string absolute_against(const std::string& dir, const std::string& file) {
  const fs::path p(file);
  const fs::path joined = p.is_absolute() ? p : fs::path(dir.empty() ? "." : dir) / p;
  return fs::absolute(joined).lexically_normal().string();
}

/// A top-level `obstacles:` list with its playback paths made absolute.
YAML::Node absolute_obstacles(const YAML::Node& list, const std::string& over_dir) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (const YAML::Node& entry : list) {
    if (entry.IsMap() && entry["playback"].IsScalar()) {
      YAML::Node copy(YAML::NodeType::Map);
      for (const auto& f : entry) copy[f.first.Scalar()] = f.second;
      copy["playback"] = absolute_against(over_dir, entry["playback"].Scalar());
      out.push_back(copy);
    } else {
      out.push_back(entry);
    }
  }
  return out;
}

void merge_map(YAML::Node base, const YAML::Node& over, const std::string& over_dir, bool root) {
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    if (root && key == "obstacles" && kv.second.IsSequence()) {
      base[key] = absolute_obstacles(kv.second, over_dir);
    } else if (kv.second.IsMap()) {
      if (!base[key].IsMap()) base[key] = YAML::Node(YAML::NodeType::Map);
      merge_map(base[key], kv.second, over_dir, false);
    } else {
      base[key] = kv.second;
    }
  }
}

}  // namespace

void merge_scenario_override(YAML::Node doc, const YAML::Node& over, const std::string& over_dir) {
  merge_map(doc, over, over_dir, true);
}

std::string override_text(const YAML::Node& over, const std::string& over_dir) {
  YAML::Node copy(YAML::NodeType::Map);
  merge_map(copy, over, over_dir, true);
  YAML::Emitter e;
  e << YAML::Flow << copy;
  return e.c_str();
}

Scenario load_overridden_scenario(const std::string& path, const std::vector<std::string>& overrides,
                                  const std::string& origin) {
  if (overrides.empty()) return load_checked_scenario(path);
  const std::string dir = fs::path(path).parent_path().string();
  YAML::Node doc = load_yaml(read_text_file(path, limits::kScenarioFileBytes), path);
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    const std::string name = detail::concat(origin, "[", i, "]");
    const YAML::Node over = load_yaml(overrides[i], name);
    VOMCTS_CHECK(over.IsMap(), name, ": expected a YAML map of scenario keys, e.g. '{episode: {max_steps: 50}}'");
    merge_scenario_override(doc, over, ".");
  }
  Scenario s;
  try {
    s = with_yaml_errors(path, [&] { return parse_scenario_node(doc, path, dir.empty() ? "." : dir); });
  } catch (const Error& e) {
    // A line:col may be an override's, not the file's: say both are merged.
    throw Error(detail::concat(path, " with ", origin, " merged (", overrides.size(),
                               " override(s); a line:col may be in one of them): ", e.what()));
  }
  s.path = path;
  check_planner_blocks(s, {});
  return s;
}

}  // namespace vomcts
