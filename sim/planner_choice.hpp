#pragma once
// Which planner an episode runs, with which settings: the one rule every
// entry point (`vomcts run`, `test`, `sweep` cells, Python's run_episode and
// sweep) resolves through, so a (scenario, seed, planner settings) names one
// episode whoever starts it (docs/experiments.md, "What names an episode").
#include <string>
#include <vector>

#include "core/params.hpp"
#include "sim/expectation.hpp"
#include "sim/scenario.hpp"

namespace vomcts {

/// The planner the README's default run uses when neither the caller nor the
/// scenario names one.
std::string default_planner_name();

struct PlannerChoice {
  std::string name;
  Params params;
};

/// The planner of an episode and its settings. The planner: `requested` when
/// not empty, else the scenario's `planner:` block, else default_planner_name().
/// Its settings, each later one winning:
///   1. the planner's declared defaults;
///   2. the scenario's `planner: params:`, only when that block names this planner;
///   3. `assignments` ("name=value"), in order: `--set`, a sweep entry's
///      `params:` then its grid values, Python's keyword arguments.
/// Errors name the scenario block's file:line:col, or `origin` and the
/// assignment ("--set k=v: ...").
PlannerChoice resolve_planner(const Scenario& scenario, const std::string& requested,
                              const std::vector<std::string>& assignments,
                              const std::string& origin = "--set");

/// The settings of `choice` that differ from what resolve_planner(scenario,
/// choice.name, {}) picks by itself, as "name=value" in name order: the
/// `--set` flags that make `vomcts run` reproduce the choice.
std::vector<std::string> settings_beyond_scenario(const Scenario& scenario, const PlannerChoice& choice);

/// `vomcts check`'s planner rule, also run by `test` before any case: the
/// scenario's `planner:` block and every case's expect.planner / expect.params
/// name a registered planner and valid parameters; errors point at
/// file:line:col of the value.
void check_planner_blocks(const Scenario& scenario, const std::vector<Expectation>& cases);

/// A scenario file loaded as every command that runs or draws it does: the
/// scenario, its `expect:` cases and check_planner_blocks.
Scenario load_checked_scenario(const std::string& path);

}  // namespace vomcts
