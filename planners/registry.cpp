#include "planners/registry.hpp"

#include "core/error.hpp"
#include "planners/dwa.hpp"
#include "planners/mcts/mcts.hpp"
#include "planners/mcts_vo_plus.hpp"
#include "planners/nmpc.hpp"
#include "planners/simple.hpp"
#include "planners/vo/vo_planner.hpp"

namespace vomcts {

namespace {
std::deque<PlannerInfo>& mutable_registry() {
  static std::deque<PlannerInfo> registry = [] {
    std::vector<PlannerInfo> all;
    // One line per planner family; each declares its own parameters.
    append_simple_planners(all);
    append_mcts_planners(all);
    append_mcts_vo_plus_planners(all);
    append_vo_planners(all);
    append_dwa_planners(all);
    append_nmpc_planners(all);
    return std::deque<PlannerInfo>(std::make_move_iterator(all.begin()),
                                   std::make_move_iterator(all.end()));
  }();
  return registry;
}

std::string origin(const PlannerInfo& info) {
  return info.plugin_file.empty() ? "built in" : "from plugin " + info.plugin_file;
}
}  // namespace

const std::deque<PlannerInfo>& planner_registry() { return mutable_registry(); }

std::string registration_problem(const PlannerInfo& info) {
  if (!is_plain_name(info.name))
    return "planner name '" + info.name + "' must be non-empty letters, digits and _ . + - only";
  if (!info.make) return "planner '" + info.name + "' has no factory (PlannerInfo::make is empty)";
  for (const PlannerInfo& other : planner_registry())
    if (other.name == info.name)
      return "planner name '" + info.name + "' is taken (" + origin(other) + ")";
  try {
    Params check(info.params);  // validates the declarations and their defaults
  } catch (const std::exception& e) {
    return "planner '" + info.name + "': invalid parameter declarations: " + e.what();
  }
  return "";
}

void register_planner(PlannerInfo info) {
  const std::string problem = registration_problem(info);
  if (!problem.empty()) throw Error(problem);
  mutable_registry().push_back(std::move(info));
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
  const PlannerInfo& info = find_planner(name);
  if (info.plugin_file.empty()) return info.make(params);
  // A plugin's code is not ours: what it throws is reported with its file.
  std::unique_ptr<Planner> planner;
  try {
    planner = info.make(params);
  } catch (const std::exception& e) {
    throw Error("planner '" + name + "' (plugin " + info.plugin_file + "): its factory threw: " + e.what());
  } catch (...) {
    throw Error("planner '" + name + "' (plugin " + info.plugin_file +
                "): its factory threw something that is not a std::exception");
  }
  VOMCTS_CHECK(planner != nullptr, "planner '", name, "' (plugin ", info.plugin_file,
               "): its factory returned no planner");
  return planner;
}

}  // namespace vomcts
