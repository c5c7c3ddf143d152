#pragma once
// A sweep spec (docs/experiments.md): scenarios x planners (with parameter
// grids) x seeds, loaded from YAML and expanded into cells. A cell is one
// episode, named by a key built from what it runs, never from its position:
// the key decides resume, sharding and grouping, and the episode seed is the
// cell's seed value itself, so every planner meets the same obstacle sets.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"

namespace vomcts {

/// One parameter a planner entry's grid sweeps, with its values in spec order.
struct GridAxis {
  std::string name;
  std::vector<std::string> values;
};

/// What the cells of one planner entry on one scenario share (every seed, or
/// one seed's playback variant). Held once and pointed to by its cells, so a
/// cell costs its key and a few numbers whatever the grid's shape: a sweep at
/// the cap of 10^6 cells plans in ~250 MB (docs/hardening.md, kSweepCells).
struct CellGroup {
  std::string scenario;      ///< the scenario entry's name
  std::string planner;       ///< the planner entry's label (tables, figures)
  std::string planner_name;  ///< registry name
  /// The entry's settings on this scenario as `vomcts run` resolves them
  /// (resolve_planner: defaults, the scenario's `planner:` block when it names
  /// this planner, then the entry's `params:`); a cell's grid values go on
  /// top. Shared by the entry's groups unless a scenario block differs (a
  /// Params copy holds the planner's declarations: ~5 KB).
  std::shared_ptr<const Params> base_params;
  /// The grid, spec order, last axis fastest; empty: one grid point.
  std::shared_ptr<const std::vector<GridAxis>> grid;
  int max_steps = 0;         ///< 0: the scenario's
  std::shared_ptr<const Scenario> world;  ///< scenario with overrides (and playback) applied
  bool overridden = false;   ///< the spec changed the scenario file's content
  /// The spec's overrides (and playback file) as merged, in order, each as
  /// `vomcts run --override` takes it: what the rerun command names.
  std::shared_ptr<const std::vector<std::string>> overrides;
  std::string plugin_file;   ///< the planner's plugin file, "" for a built-in planner
  std::string plugin_hash;   ///< its content hash (part of the config: a changed plugin is not resumed)
};

/// One episode of a sweep: ~130 bytes with its key.
struct Cell {
  std::string key;           ///< "scenario/planner/k=v,k=v/seed": unique, stable
  std::shared_ptr<const CellGroup> group;  ///< never null
  std::uint64_t grid_point = 0;  ///< index into the group's grid, last axis fastest
  std::uint64_t seed = 0;    ///< episode seed (= the listed seed)
  /// Hash over everything besides the key that decides the result: a row
  /// whose config differs was made with other settings (resume refuses it).
  std::uint64_t config = 0;
  int seed_index = 0;        ///< position in its seed list (for scheduling only)

  /// The values the grid chose for this cell, name -> value text.
  std::map<std::string, std::string> grid() const;
  /// Every parameter: the group's base with this cell's grid values set.
  Params params() const;
  /// `config` as the 16 hex digits rows carry.
  std::string config_text() const;
};

/// A figure set of the report: which planner labels it draws.
struct FigureSet {
  std::string name;                   ///< file-name prefix, e.g. "comparison"
  std::string title;                  ///< e.g. "Figure 3: comparison"
  std::vector<std::string> planners;  ///< labels, drawing order
  std::vector<std::string> no_band;   ///< labels drawn without the return's std band (the paper's NMPC)
  std::vector<MetricId> metrics;      ///< extra panels, one per metric (docs/metrics.md), `metric:` in the spec
};

struct ReportSpec {
  std::string x;                 ///< grid parameter on the x axis ("" : none)
  std::string x_label;           ///< axis title
  bool x_log = true;             ///< log-scaled x axis
  std::vector<FigureSet> figures;  ///< empty: one set with every planner
};

/// A planner entry of the spec, as listed (for reports).
struct PlannerLabel {
  std::string label;
  std::string planner_name;
  bool has_x = false;  ///< its grid sweeps the report's x parameter
};

struct Sweep {
  std::string path;         ///< the spec file
  std::string name;
  std::string description;
  bool keep_records = false;  ///< write DIR/records/<key>.json per episode
  std::vector<std::string> scenario_names;  ///< in spec order
  std::vector<PlannerLabel> planners;       ///< in spec order
  ReportSpec report;
  std::vector<Cell> cells;  ///< spec order: scenario, planner, grid (last key fastest), seed
  std::vector<std::string> notes;  ///< e.g. cells skipped because a playback file is absent
  std::vector<std::string> plugins;  ///< the spec's plugin files, resolved (loaded by load_sweep)
};

/// Loads and expands a spec; throws vomcts::Error as "file:line:col: field: what".
/// Paths in it resolve against the spec's folder. Its `plugins:` are loaded
/// (plugin/loader.hpp) before its planners are looked up.
Sweep load_sweep(const std::string& path);
/// Same from text; `name_for_errors` names it and `base_dir` anchors its paths.
Sweep parse_sweep(const std::string& yaml_text, const std::string& name_for_errors,
                  const std::string& base_dir);

/// The cells of shard `index` (1-based) of `count`: every count-th cell in
/// spec order, starting at index - 1. Deterministic for a given spec. The
/// pointers are into `cells` (no copies: a sweep may have 10^6 cells).
std::vector<const Cell*> shard_cells(const std::vector<Cell>& cells, int index, int count);

/// "i/N" -> (i, N), 1 <= i <= N; throws vomcts::Error otherwise.
std::pair<int, int> parse_shard(const std::string& text);

/// The shell command that reruns one cell alone and reproduces its hash:
/// `vomcts run` on the scenario file with the spec's overrides (--override),
/// the plugin, every setting `run` would not pick by itself (--set), the seed
/// and the step limit.
std::string rerun_command(const Cell& cell);

}  // namespace vomcts
