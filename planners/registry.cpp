#include "planners/registry.hpp"

#include "core/error.hpp"
#include "planners/dwa.hpp"
#include "planners/mcts/mcts.hpp"
#include "planners/nmpc.hpp"
#include "planners/simple.hpp"
#include "planners/vo/vo_planner.hpp"

namespace vomcts {

const std::vector<PlannerInfo>& planner_registry() {
  static const std::vector<PlannerInfo> registry = [] {
    std::vector<PlannerInfo> all;
    // One line per planner family; each declares its own parameters.
    append_simple_planners(all);
    append_mcts_planners(all);
    append_vo_planners(all);
    append_dwa_planners(all);
    append_nmpc_planners(all);
    return all;
  }();
  return registry;
}

const PlannerInfo& find_planner(const std::string& name) {
  std::string known;
  for (const PlannerInfo& info : planner_registry()) {
    if (info.name == name) return info;
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw Error(detail::concat("unknown planner '", name, "' (known: ", known, ")"));
}

Params default_params(const std::string& name) { return Params(find_planner(name).params); }

std::unique_ptr<Planner> make_planner(const std::string& name, const Params& params) {
  return find_planner(name).make(params);
}

}  // namespace vomcts
