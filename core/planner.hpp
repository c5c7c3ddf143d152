#pragma once
// The one interface every planner implements. A planner sees the world only
// through a const Snapshot and returns an Action plus statistics; it never
// sees the physics engine.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/action.hpp"
#include "core/params.hpp"
#include "core/rng.hpp"
#include "core/snapshot.hpp"

namespace vomcts {

/// A closed angle interval [lo, hi] (rad), lo <= hi, with lo in [-pi, pi) and
/// hi possibly past pi when it wraps. Used for VO safe / forbidden headings.
struct AngleInterval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};

/// One root action of a search planner, for overlays and analysis.
struct RootActionStat {
  Action action;
  double q = 0.0;    ///< mean discounted return of the action
  int visits = 0;    ///< simulations through it
};

/// The name of one per-step planner statistic. Built-in planners declare
/// theirs once as constants (planners/stat_keys.hpp) that writers and readers
/// share, so a misspelt key is a compile error; the constructor is explicit
/// so that a bare string literal cannot pass for a declared key.
struct StatKey {
  constexpr explicit StatKey(std::string_view key) : name(key) {}
  std::string_view name;
};

/// A planner's named statistics of one decision, the record's per-step
/// "scalars". Reading a key that was not written throws (naming it and the
/// keys present) instead of returning a silent 0, as std::map::operator[]
/// would; `find` is the explicit "maybe".
class StatScalars {
 public:
  using Map = std::map<std::string, double, std::less<>>;
  void set(StatKey key, double value) { values_.insert_or_assign(std::string(key.name), value); }
  /// The value of `key`; throws vomcts::Error when it is absent.
  double at(StatKey key) const;
  /// The value of `key`, or nullptr when it is absent.
  const double* find(StatKey key) const {
    const auto it = values_.find(key.name);
    return it == values_.end() ? nullptr : &it->second;
  }
  bool contains(StatKey key) const { return values_.count(key.name) != 0; }
  bool empty() const { return values_.empty(); }
  std::size_t size() const { return values_.size(); }
  /// Every statistic by name, in name order (what the record stores).
  const Map& values() const { return values_; }
  /// Rebuilds from stored names (a record read back); names are as written.
  static StatScalars from_values(Map values) {
    StatScalars s;
    s.values_ = std::move(values);
    return s;
  }
  /// Removes the non-finite values; returns their names.
  std::vector<std::string> drop_non_finite();
  bool operator==(const StatScalars& other) const { return values_ == other.values_; }

 private:
  Map values_;
};

/// What a planner reports about one decision. `scalars` is the "small map"
/// stored per step in the record; the vectors feed the renderer's overlays.
struct PlanStats {
  StatScalars scalars;
  std::vector<AngleInterval> safe_forward;   ///< VO-safe headings at v_max, if computed
  std::vector<AngleInterval> safe_backward;  ///< VO-safe action headings at the backward speed (the robot moves along heading + pi)
  bool vo_computed = false;                  ///< the two lists above are meaningful
  std::vector<RootActionStat> root_actions;
};

struct PlanResult {
  Action action;
  PlanStats stats;
};

/// Abstract planner. Implementations are deterministic functions of
/// (snapshot, rng stream, their own warm-start state since reset()).
class Planner {
 public:
  virtual ~Planner() = default;
  /// Registry name, e.g. "mcts_vo_tree".
  virtual const std::string& name() const = 0;
  /// Forget any state kept between steps (warm starts); called at episode start.
  virtual void reset() {}
  /// Decide the action for this step. `rng` is a stream derived from
  /// (episode seed, "planner", step) by the caller.
  virtual PlanResult plan(const Snapshot& snapshot, Rng& rng) = 0;
  /// The robot models whose commands this planner returns. The episode loop
  /// refuses to start a scenario of another model, naming the supported ones.
  /// By default only the paper's: a planner says when it knows more.
  virtual bool supports(Kinematics model) const { return model == Kinematics::heading_jump; }
};

/// A planner's declaration: its name, its parameters (declared once, set by
/// name from tools and scenario files) and how to build it. Built-in planners
/// and plugins' planners alike are registered as one of these
/// (planners/registry.hpp, core/plugin.hpp).
struct PlannerInfo {
  std::string name;  ///< letters, digits and _ . + - only
  std::string doc;   ///< one line
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Planner>(const Params&)> make;
  /// Set by vomcts when a plugin registers the planner (whatever the plugin
  /// wrote here is replaced): the plugin file and the FNV-1a 64 hash of its
  /// bytes (16 hex digits). Both empty for a built-in planner.
  std::string plugin_file = {};
  std::string plugin_hash = {};
};

}  // namespace vomcts
