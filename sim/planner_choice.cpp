#include "sim/planner_choice.hpp"

#include "core/error.hpp"
#include "planners/registry.hpp"

namespace vomcts {

std::string default_planner_name() {
  for (const PlannerInfo& p : planner_registry())
    if (p.name == "mcts_vo_tree") return p.name;
  return "straight";
}

PlannerChoice resolve_planner(const Scenario& scenario, const std::string& requested,
                              const std::vector<std::string>& assignments, const std::string& origin) {
  const PlannerDefaults& block = scenario.planner;
  PlannerChoice c;
  c.name = !requested.empty() ? requested : !block.name.empty() ? block.name : default_planner_name();
  try {
    c.params = default_params(c.name);
  } catch (const Error& e) {
    if (!requested.empty() || block.name_at.empty()) throw;
    throw Error(block.name_at + ": " + e.what());
  }
  if (block.name == c.name) {
    for (const auto& [k, v] : block.params) {
      try {
        c.params.set(k, v);
      } catch (const Error& e) {
        const auto at = block.params_at.find(k);
        throw Error(at != block.params_at.end() ? at->second + ": " + e.what()
                                                : detail::concat(scenario.path, ": planner.params: ", e.what()));
      }
    }
  }
  for (const std::string& a : assignments) {
    try {
      c.params.set_assignment(a);
    } catch (const Error& e) {
      throw Error(detail::concat(origin, " ", a, ": ", e.what(), " (planner ", c.name, ")"));
    }
  }
  return c;
}

std::vector<std::string> settings_beyond_scenario(const Scenario& scenario, const PlannerChoice& choice) {
  const Params picked = resolve_planner(scenario, choice.name, {}).params;
  std::vector<std::string> out;
  for (const auto& [k, v] : choice.params.values())
    if (picked.values().at(k) != v) out.push_back(k + "=" + v);
  return out;
}

void check_planner_blocks(const Scenario& scenario, const std::vector<Expectation>& cases) {
  if (!scenario.planner.name.empty()) resolve_planner(scenario, "", {});
  for (const Expectation& e : cases) {
    const std::string name = e.planner.empty() ? scenario.planner.name : e.planner;
    if (name.empty()) continue;  // `vomcts test` says so when it runs the case
    PlannerChoice c;
    try {
      c = resolve_planner(scenario, name, {});
    } catch (const Error& err) {
      if (e.planner.empty()) throw;
      throw Error(e.planner_at + ": " + err.what());
    }
    for (std::size_t k = 0; k < e.params.size(); ++k) {
      try {
        c.params.set_assignment(e.params[k]);
      } catch (const Error& err) {
        throw Error(detail::concat(k < e.params_at.size() ? e.params_at[k] : e.planner_at, ": ",
                                   err.what(), " (planner ", c.name, ")"));
      }
    }
  }
}

Scenario load_checked_scenario(const std::string& path) {
  RegressionFile file = load_regression_file(path);
  check_planner_blocks(file.scenario, file.cases);
  return std::move(file.scenario);
}

}  // namespace vomcts
