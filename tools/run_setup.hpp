#pragma once
// Shared by the commands that run episodes: choose the planner and its
// parameters from (scenario defaults, --planner, --set), in that order.
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/planner.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace vomcts::cli {

/// The planner the README's default run uses when a scenario names none.
std::string default_planner_name();

struct PlannerChoice {
  std::string name;
  Params params;
};

/// `requested` empty: the scenario's planner, else the default. The scenario's
/// params apply only to the planner it names; `assignments` ("k=v") last.
PlannerChoice choose_planner(const Scenario& scenario, const std::string& requested,
                             const std::vector<std::string>& assignments);

/// "success steps=93 return=-3.212 plan_mean=0.41ms plan_max=0.9ms hash=..."
std::string one_line_summary(const EpisodeRecord& record);

}  // namespace vomcts::cli
