#include "sweep/spec.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <cctype>
#include <set>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/rng.hpp"
#include "planners/registry.hpp"
#include "plugin/loader.hpp"
#include "sim/atomic_file.hpp"
#include "sim/planner_choice.hpp"
#include "sim/record.hpp"
#include "sim/scenario_override.hpp"
#include "core/limits.hpp"
#include "sim/yaml_reader.hpp"
#include "sweep/figures.hpp"

namespace vomcts {

namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& base, const std::string& file) {
  const fs::path p(file);
  return p.is_absolute() ? file : (fs::path(base) / p).lexically_normal().string();
}

/// An obstacle file the spec names, for a scenario document that resolves
/// relative paths against the scenario's own folder: absolute, so it means
/// what the spec meant wherever the scenario file lives.
std::string absolute_for_scenario(const std::string& path) {
  return fs::absolute(fs::path(path)).lexically_normal().string();
}

/// Names that go into keys and file names: no separators, no spaces.
/// One "{seed...}" field of a playback file pattern: "{seed}", or "{seed:0N}"
/// / "{seed:N}" (zero-padded to N digits, 1 <= N <= 20). `ok` is false for a
/// field that starts "{seed" but is none of those. (Hand-parsed: std::regex
/// trips gcc's -Wmaybe-uninitialized in the sanitizer build.)
struct SeedField {
  std::size_t pos = 0;  ///< where "{seed" starts
  std::size_t len = 0;  ///< characters the field spans (5 when malformed)
  int width = 0;        ///< 0: no padding
  bool ok = false;
};

std::optional<SeedField> next_seed_field(const std::string& p, std::size_t from) {
  const std::size_t at = p.find("{seed", from);
  if (at == std::string::npos) return std::nullopt;
  SeedField f;
  f.pos = at;
  f.len = 5;
  std::size_t i = at + 5;
  if (i < p.size() && p[i] == '}') {
    f.len = i + 1 - at;
    f.ok = true;
  } else if (i < p.size() && p[i] == ':') {
    ++i;
    if (i + 1 < p.size() && p[i] == '0' && std::isdigit(static_cast<unsigned char>(p[i + 1]))) ++i;
    const std::size_t digits = i;
    int width = 0;
    while (i < p.size() && i - digits < 3 && std::isdigit(static_cast<unsigned char>(p[i])))
      width = 10 * width + (p[i++] - '0');
    if (i > digits && i < p.size() && p[i] == '}' && width >= 1 && width <= 20) {
      f.len = i + 1 - at;
      f.width = width;
      f.ok = true;
    }
  }
  return f;
}

/// Why `pattern` is not a valid playback pattern, or "" when it is.
std::string seed_pattern_error(const std::string& pattern) {
  bool any = false;
  for (auto f = next_seed_field(pattern, 0); f; f = next_seed_field(pattern, f->pos + f->len)) {
    if (!f->ok)
      return detail::concat("malformed field at character ", f->pos + 1,
                            ": expected {seed} or {seed:0N} with N from 1 to 20");
    any = true;
  }
  return any ? "" : "the file pattern needs {seed} (or {seed:02}): one obstacle file per seed";
}

/// Every "{seed}" / "{seed:0N}" of a checked pattern replaced by `seed`.
std::string expand_seed(const std::string& pattern, std::uint64_t seed) {
  std::string out;
  std::size_t last = 0;
  for (auto f = next_seed_field(pattern, 0); f; f = next_seed_field(pattern, f->pos + f->len)) {
    if (!f->ok) continue;  // seed_pattern_error() refused it at load time
    std::string digits = std::to_string(seed);
    if (digits.size() < static_cast<std::size_t>(f->width))
      digits.insert(0, static_cast<std::size_t>(f->width) - digits.size(), '0');
    out += pattern.substr(last, f->pos - last) + digits;
    last = f->pos + f->len;
  }
  return out + pattern.substr(last);
}

/// The position of the first element equal to an earlier one, or v.size().
/// O(n log n) with 8 bytes per element (lists here may have 10^6 entries).
template <typename T>
std::size_t first_repeat(const std::vector<T>& v) {
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::size_t first = v.size();
  for (std::size_t k = 1; k < order.size(); ++k)
    if (v[order[k]] == v[order[k - 1]]) first = std::min(first, order[k]);
  return first;
}

/// Reads `seeds:` (a list of integers, or {from, to} inclusive, or {from, count}).
std::vector<std::uint64_t> read_seeds(const YamlReader& r, const YAML::Node& n,
                                      const std::string& field) {
  std::vector<std::uint64_t> seeds;
  constexpr long kMax = limits::kMaxSeed;
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      long v = 0;
      const std::string f = field + "[" + std::to_string(i) + "]";
      if (!read_decimal_integer(n[i], v))
        r.fail(n[i], f, "expected a non-negative integer seed");
      if (v < 0 || v > kMax) r.fail(n[i], f, detail::concat(v, " is out of range [0, 2^62]"));
      seeds.push_back(static_cast<std::uint64_t>(v));
    }
  } else if (n.IsMap()) {
    r.check_keys(n, field, {"from", "to", "count"});
    const long from = r.integer(n, "from", field, 0, 0, kMax);
    if (n["to"].IsDefined() == n["count"].IsDefined())
      r.fail(n, field, "give exactly one of to (inclusive) or count");
    // A range longer than a sweep may have cells is refused before it is listed.
    constexpr long kMaxCount = static_cast<long>(limits::kSweepCells);
    const long to = n["to"].IsDefined()
                        ? r.integer(n, "to", field, 0, from, std::min(kMax, from + kMaxCount - 1))
                        : from + r.integer(n, "count", field, 0, 1, kMaxCount) - 1;
    if (to > kMax) r.fail(n, field, detail::concat("the last seed, ", to, ", is above 2^62"));
    for (long s = from; s <= to; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
  } else {
    r.fail(n, field, "expected a list of seeds or {from: A, to: B} / {from: A, count: N}");
  }
  if (seeds.empty()) r.fail(n, field, "no seeds");
  if (n.IsSequence())
    if (const std::size_t i = first_repeat(seeds); i < seeds.size())
      r.fail(n, field, detail::concat("seed ", seeds[i], " listed twice"));
  return seeds;
}

struct PlannerEntry {
  PlannerLabel label;
  std::optional<YAML::Node> node;  ///< for messages; dropped with the tree
  std::string field;
  /// Defaults plus `params:`, and the grid (spec order): one copy per entry,
  /// shared by its cell groups on every scenario.
  std::shared_ptr<const Params> params;
  std::shared_ptr<const std::vector<GridAxis>> grid;
  /// The entry's `params:` as "name=value", spec order: a scenario whose
  /// `planner:` block names this planner gets them over its block's values.
  std::vector<std::string> assignments;
  std::vector<std::uint64_t> seeds;
  int max_steps = 0;
};

PlannerEntry read_planner(const YamlReader& r, const YAML::Node& n, const std::string& field,
                          const std::vector<std::uint64_t>& default_seeds) {
  PlannerEntry e;
  e.node = n;
  e.field = field;
  if (n.IsScalar()) {
    e.label.planner_name = n.Scalar();
  } else {
    r.check_keys(n, field, {"name", "label", "params", "grid", "seeds", "max_steps"});
    e.label.planner_name = r.text(r.required(n, "name", field), field + ".name");
  }
  const YAML::Node at_name = n.IsScalar() ? n : n["name"];
  const YAML::Node m = n.IsMap() ? n : YAML::Node(YAML::NodeType::Map);
  Params params;
  std::vector<GridAxis> grid;
  try {
    params = default_params(e.label.planner_name);
  } catch (const Error& err) {
    r.fail(at_name, field + ".name", err.what());
  }
  e.label.label = r.text(m, "label", field, e.label.planner_name);
  if (!is_plain_name(e.label.label))
    r.fail(m["label"].IsDefined() ? m["label"] : at_name, field + ".label",
           "'" + e.label.label + "' must be letters, digits and _ . + - only (it names files)");
  if (const YAML::Node p = m["params"]; p.IsDefined()) {
    r.require_map(p, field + ".params");
    for (const auto& kv : p) {
      const std::string f = field + ".params." + kv.first.Scalar();
      try {
        params.set(kv.first.Scalar(), r.text(kv.second, f));
        e.assignments.push_back(kv.first.Scalar() + "=" + r.text(kv.second, f));
      } catch (const Error& err) {
        r.fail(kv.second, f, err.what());
      }
    }
  }
  if (const YAML::Node g = m["grid"]; g.IsDefined()) {
    r.require_map(g, field + ".grid");
    for (const auto& kv : g) {
      const std::string name = kv.first.Scalar();
      const std::string f = field + ".grid." + name;
      if (m["params"].IsDefined() && m["params"][name].IsDefined())
        r.fail(kv.first, f, "set in both params and grid");
      if (!kv.second.IsSequence() || kv.second.size() == 0)
        r.fail(kv.second, f, "expected a non-empty list of values");
      std::vector<std::string> values;
      values.reserve(kv.second.size());
      Params probe = params;
      for (std::size_t i = 0; i < kv.second.size(); ++i) {
        const std::string fi = f + "[" + std::to_string(i) + "]";
        const std::string v = r.text(kv.second[i], fi);
        if (v.find_first_of("/,= ") != std::string::npos)
          r.fail(kv.second[i], fi, "grid values may not contain '/', ',', '=' or spaces");
        try {
          probe.set(name, v);
        } catch (const Error& err) {
          r.fail(kv.second[i], fi, err.what());
        }
        values.push_back(v);
      }
      if (const std::size_t i = first_repeat(values); i < values.size())
        r.fail(kv.second[i], f + "[" + std::to_string(i) + "]", "'" + values[i] + "' listed twice");
      grid.push_back({name, std::move(values)});
    }
  }
  e.params = std::make_shared<const Params>(std::move(params));
  e.grid = std::make_shared<const std::vector<GridAxis>>(std::move(grid));
  e.seeds = m["seeds"].IsDefined() ? read_seeds(r, m["seeds"], field + ".seeds") : default_seeds;
  e.max_steps = static_cast<int>(r.integer(m, "max_steps", field, 0, 0, limits::kEpisodeSteps));
  return e;
}

constexpr std::size_t kMaxCells = limits::kSweepCells;

/// The value index of each axis at grid point `point` (last axis fastest).
std::vector<std::size_t> point_indices(const std::vector<GridAxis>& grid, std::uint64_t point) {
  std::vector<std::size_t> at(grid.size());
  for (std::size_t k = grid.size(); k-- > 0;) {
    at[k] = static_cast<std::size_t>(point % grid[k].values.size());
    point /= grid[k].values.size();
  }
  return at;
}

void hash_playback(Fnv1a64& h, const Scenario& s) {
  std::set<const PlaybackData*> seen;
  for (const ObstacleSpec& o : s.obstacles) {
    const PlaybackData* d = o.behaviour.playback.get();
    if (!d || !seen.insert(d).second) continue;
    for (const auto& [id, track] : d->positions) {
      h.add_i64(id);
      for (const Vec2& p : track) {
        h.add_double(p.x());
        h.add_double(p.y());
      }
    }
  }
}

/// Why `path`, which is not a regular file, cannot be read: " not found",
/// " is a directory, not a file", " is not a regular file".
std::string not_a_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) return " is a directory, not a file";
  if (fs::exists(st)) return " is not a regular file";
  return " not found";
}

/// One scenario entry's scenario for one seed (playback) or for all seeds.
struct Variant {
  std::shared_ptr<const Scenario> scenario;
  std::uint64_t content_hash = 0;
  bool overridden = false;  ///< differs from the scenario file as written
  /// The overrides merged, in order, as `vomcts run --override` takes them.
  std::shared_ptr<const std::vector<std::string>> overrides;
};

/// A scenario entry's variants: one for every seed, or one per seed (playback).
struct Variants {
  std::optional<Variant> every_seed;
  std::map<std::uint64_t, Variant> by_seed;
  /// nullptr: the seed's playback file is absent (noted, its cells skipped).
  const Variant* find(std::uint64_t seed) const {
    if (every_seed) return &*every_seed;
    const auto it = by_seed.find(seed);
    return it == by_seed.end() ? nullptr : &it->second;
  }
};

class SpecLoader {
 public:
  SpecLoader(const std::string& name, const std::string& base) : r_(name), name_(name), base_(base) {}

  /// `document` is taken: its tree is released once read (see below).
  Sweep load(std::optional<YAML::Node>& document) {
    Sweep sw;
    sw.path = name_;
    std::vector<PlannerEntry> planners;
    std::vector<ScenarioEntry> entries;
    std::vector<Variants> variants;
    double total = 0;
    {
      const YAML::Node root = *document;
      if (!root.IsDefined() || root.IsNull()) r_.fail(root, "(file)", "empty sweep spec");
      r_.check_keys(root, "", {"name", "description", "scenarios", "planners", "seeds", "overrides",
                               "records", "report", "plugins"});
      read_plugins(root["plugins"], sw.plugins);
      sw.name = r_.text(root, "name", "", fs::path(name_).stem().string());
      sw.description = r_.text(root, "description", "", "");
      sw.keep_records = r_.boolean(root, "records", "", false);
      const std::vector<std::uint64_t> seeds =
          read_seeds(r_, r_.required(root, "seeds", ""), "seeds");
      if (const YAML::Node o = root["overrides"]; o.IsDefined()) {
        r_.require_map(o, "overrides");
        global_overrides_ = o;
      }

      const YAML::Node pl = r_.required(root, "planners", "");
      if (!pl.IsSequence() || pl.size() == 0) r_.fail(pl, "planners", "expected a non-empty list");
      std::set<std::string> labels;
      for (std::size_t j = 0; j < pl.size(); ++j) {
        planners.push_back(read_planner(r_, pl[j], "planners[" + std::to_string(j) + "]", seeds));
        if (!labels.insert(planners.back().label.label).second)
          r_.fail(pl[j], "planners[" + std::to_string(j) + "]",
                  "label '" + planners.back().label.label +
                      "' used twice (give each entry its own `label:`)");
      }
      read_report(root["report"], planners, sw.report);
      for (PlannerEntry& p : planners) {
        for (const GridAxis& axis : *p.grid) p.label.has_x = p.label.has_x || axis.name == sw.report.x;
        sw.planners.push_back(p.label);
      }
      const YAML::Node sc = r_.required(root, "scenarios", "");
      if (!sc.IsSequence() || sc.size() == 0) r_.fail(sc, "scenarios", "expected a non-empty list");
      // Counted before anything is built: a typo of a few zeros must be an
      // error naming the entry, not gigabytes of cells.
      for (std::size_t i = 0; i < sc.size(); ++i)
        for (const PlannerEntry& p : planners) check_cell_count(p, total);

      std::set<std::string> scenario_names;
      for (std::size_t i = 0; i < sc.size(); ++i) {
        const std::string field = "scenarios[" + std::to_string(i) + "]";
        entries.push_back(read_scenario_entry(sc[i], field));
        if (!scenario_names.insert(entries.back().name).second)
          r_.fail(sc[i], field, "scenario name '" + entries.back().name + "' used twice (give it a `name:`)");
        sw.scenario_names.push_back(entries.back().name);
      }
      for (const ScenarioEntry& e : entries) variants.push_back(build_variants(e, planners, sw.notes));

    }
    // Every check that names a place in the file is done: the YAML tree
    // (~0.5 KB per node, up to kYamlNodes) goes before the cells are built.
    document.reset();
    global_overrides_.reset();
    for (ScenarioEntry& e : entries) e.forget_yaml();
    for (PlannerEntry& p : planners) p.node.reset();
    sw.cells.reserve(static_cast<std::size_t>(total));
    for (std::size_t i = 0; i < entries.size(); ++i)
      for (const PlannerEntry& p : planners) add_cells(entries[i], p, variants[i], sw.cells);
    return sw;
  }

 private:
  struct ScenarioEntry {
    std::optional<YAML::Node> node;  ///< for messages; dropped with the tree
    std::string field;
    std::string name;
    std::string file;       ///< resolved
    std::optional<YAML::Node> overrides;
    std::string playback;   ///< resolved pattern, "" when none
    bool skip_missing = false;
    /// Drops every handle into the spec's YAML tree (which keeps it alive).
    void forget_yaml() {
      node.reset();
      overrides.reset();
    }
  };

  ScenarioEntry read_scenario_entry(const YAML::Node& n, const std::string& field) {
    ScenarioEntry e;
    e.node = n;
    e.field = field;
    const YAML::Node m = n.IsMap() ? n : YAML::Node(YAML::NodeType::Map);
    if (n.IsMap()) r_.check_keys(n, field, {"file", "name", "overrides", "playback", "if_missing"});
    // (A YAML::Node is a handle: assigning to one rewrites the node it refers to.)
    const YAML::Node at_file = n.IsMap() ? r_.required(n, "file", field) : n;
    e.file = resolve(base_, r_.text(at_file, n.IsMap() ? field + ".file" : field));
    if (!fs::is_regular_file(e.file))
      r_.fail(at_file, field, "scenario file " + e.file + not_a_file(e.file));
    e.name = r_.text(m, "name", field, fs::path(e.file).stem().string());
    if (!is_plain_name(e.name))
      r_.fail(m["name"].IsDefined() ? m["name"] : n, field + ".name",
              "'" + e.name + "' must be letters, digits and _ . + - only (it names files)");
    if (const YAML::Node o = m["overrides"]; o.IsDefined()) {
      r_.require_map(o, field + ".overrides");
      e.overrides = o;
    }
    if (m["playback"].IsDefined()) {
      const std::string pattern = r_.text(m["playback"], field + ".playback");
      if (const std::string why = seed_pattern_error(pattern); !why.empty())
        r_.fail(m["playback"], field + ".playback", why);
      e.playback = resolve(base_, pattern);
    }
    e.skip_missing = r_.choice(m, "if_missing", field, "error", {"error", "skip"}) == "skip";
    if (m["if_missing"].IsDefined() && e.playback.empty())
      r_.fail(m["if_missing"], field + ".if_missing", "only meaningful with playback");
    return e;
  }

  /// The scenario file's document with the spec's and the entry's overrides
  /// (and, for playback, the seed's obstacle file) merged in.
  Variant build_variant(const ScenarioEntry& e, const std::string* playback_file) {
    const std::string scenario_dir = fs::path(e.file).parent_path().string();
    YAML::Node doc = load_yaml(read_text_file(e.file, limits::kScenarioFileBytes), e.file);
    const bool overridden = global_overrides_ || e.overrides || playback_file != nullptr;
    auto texts = std::make_shared<std::vector<std::string>>();
    auto merge = [&](const YAML::Node& over) {
      merge_scenario_override(doc, over, base_);
      texts->push_back(override_text(over, base_));
    };
    if (global_overrides_) merge(*global_overrides_);
    if (e.overrides) merge(*e.overrides);
    if (playback_file) {
      YAML::Node entry(YAML::NodeType::Map);
      entry["playback"] = absolute_for_scenario(*playback_file);
      YAML::Node over(YAML::NodeType::Map);
      over["obstacles"].push_back(entry);
      merge(over);
    }
    Scenario s;
    try {
      s = parse_scenario_node(doc, e.file, scenario_dir.empty() ? "." : scenario_dir);
    } catch (const Error& err) {
      if (!overridden) throw;
      // Point at the override when it alone is wrong (its marks are in this spec).
      for (const std::optional<YAML::Node>& o : {global_overrides_, e.overrides})
        if (o) parse_scenario_node(*o, name_, base_);
      r_.fail(*e.node, e.field,
              std::string("the scenario with the spec's overrides is not valid: ") + err.what());
    }
    s.path = e.file;
    // Obstacle files enter the hash by content (hash_playback), not by path:
    // the path is absolute, and a moved checkout must still resume its runs.
    nlohmann::json content = yaml_to_json(doc);
    if (content.contains("obstacles") && content["obstacles"].is_array())
      for (nlohmann::json& o : content["obstacles"])
        if (o.is_object()) o.erase("playback");
    Fnv1a64 h;
    for (const char c : content.dump()) h.add_u64(static_cast<unsigned char>(c));
    hash_playback(h, s);
    Variant v;
    v.content_hash = h.value();
    v.scenario = std::make_shared<const Scenario>(std::move(s));
    v.overridden = overridden;
    v.overrides = std::move(texts);
    return v;
  }

  /// Seed -> scenario. Without playback every seed shares one variant; with
  /// playback each seed of any planner entry gets its own obstacle file.
  Variants build_variants(const ScenarioEntry& e, const std::vector<PlannerEntry>& planners,
                          std::vector<std::string>& notes) {
    Variants out;
    if (e.playback.empty()) {
      out.every_seed = build_variant(e, nullptr);
      return out;
    }
    std::set<std::uint64_t> seeds;
    for (const PlannerEntry& p : planners) seeds.insert(p.seeds.begin(), p.seeds.end());
    std::vector<std::uint64_t> missing;
    for (std::uint64_t s : seeds) {
      const std::string file = expand_seed(e.playback, s);
      if (!fs::is_regular_file(file)) {
        if (!e.skip_missing)
          r_.fail((*e.node)["playback"], e.field + ".playback",
                  detail::concat("obstacle file ", file, " (seed ", s, ")", not_a_file(file)));
        missing.push_back(s);
        continue;
      }
      out.by_seed[s] = build_variant(e, &file);
    }
    if (!missing.empty())
      notes.push_back(detail::concat(
          name_, ": ", e.field, " (", e.name, "): ", missing.size(), " of ", seeds.size(),
          " obstacle files not found (first: ", expand_seed(e.playback, missing.front()),
          "): their cells are skipped"));
    return out;
  }

  /// Adds the entry's cells to `total`; fails naming the entry past the cap.
  void check_cell_count(const PlannerEntry& p, double& total) const {
    double count = static_cast<double>(p.seeds.size());
    for (const GridAxis& axis : *p.grid) count *= static_cast<double>(axis.values.size());
    total += count;
    if (total > static_cast<double>(kMaxCells))
      r_.fail(*p.node, p.field,
              detail::concat("the sweep would have more than ", kMaxCells, " cells (this entry: ",
                             count < 1e18 ? std::to_string(static_cast<long long>(count)) : detail::concat(count),
                             " = seeds x grid points); split it into several specs"));
  }

  void add_cells(const ScenarioEntry& e, const PlannerEntry& p, const Variants& variants,
                 std::vector<Cell>& cells) {
    const PlannerInfo& info = find_planner(p.label.planner_name);
    const std::shared_ptr<const std::vector<GridAxis>>& grid = p.grid;
    // Where each grid axis sits among the planner's parameters (values() order).
    std::vector<int> axis_of_param;
    for (const auto& [name, value] : p.params->values()) {
      int axis = -1;
      for (std::size_t k = 0; k < grid->size(); ++k)
        if ((*grid)[k].name == name) axis = static_cast<int>(k);
      axis_of_param.push_back(axis);
    }
    // Without playback every seed has the one variant: one group per entry.
    std::map<const Scenario*, std::shared_ptr<const CellGroup>> groups;
    std::uint64_t points = 1;
    for (const GridAxis& axis : *grid) points *= axis.values.size();
    std::vector<std::size_t> at(grid->size(), 0);  // the current point, an odometer
    for (std::uint64_t point = 0; point < points; ++point) {
      std::string prefix = e.name + "/" + p.label.label + "/";
      for (std::size_t k = 0; k < grid->size(); ++k)
        prefix += (k ? "," : "") + (*grid)[k].name + "=" + (*grid)[k].values[at[k]];
      prefix += grid->empty() ? "-/" : "/";
      const Variant* config_of = nullptr;  // the variant `config` was computed for
      std::uint64_t config = 0;
      for (std::size_t i = 0; i < p.seeds.size(); ++i) {
        const Variant* variant = variants.find(p.seeds[i]);
        if (!variant) continue;  // playback file absent: noted, skipped
        std::shared_ptr<const CellGroup>& group = groups[variant->scenario.get()];
        if (!group) group = make_group(e, p, entry_params(p, *variant->scenario), grid, info, *variant);
        if (variant != config_of) {  // once per grid point, unless playback varies it by seed
          config_of = variant;
          // The config of old sweeps: the scenario's content, the planner, every
          // parameter (grid values in place) in name order, max_steps, a plugin.
          Fnv1a64 h;
          h.add_u64(variant->content_hash);
          h.add_u64(hash_name(group->planner_name));
          std::size_t j = 0;
          for (const auto& [name, value] : group->base_params->values()) {
            const int axis = axis_of_param[j++];
            h.add_u64(hash_name(name));
            h.add_u64(hash_name(axis < 0 ? value : (*grid)[static_cast<std::size_t>(axis)].values[at[static_cast<std::size_t>(axis)]]));
          }
          h.add_i64(group->max_steps);
          // Only for plugin planners: built-in cells keep the configs of old sweeps.
          if (!group->plugin_hash.empty()) h.add_u64(hash_name(group->plugin_hash));
          config = h.value();
        }
        Cell c;
        c.key = prefix + std::to_string(p.seeds[i]);
        c.group = group;
        c.grid_point = point;
        c.seed = p.seeds[i];
        c.seed_index = static_cast<int>(i);
        c.config = config;
        cells.push_back(std::move(c));
      }
      for (std::size_t k = grid->size(); k-- > 0;) {  // next point, last axis fastest
        if (++at[k] < (*grid)[k].values.size()) break;
        at[k] = 0;
      }
    }
  }

  /// The entry's settings on `scenario` by the rule `vomcts run` follows
  /// (resolve_planner): the shared defaults-plus-params copy, unless the
  /// scenario's `planner:` block names this planner with settings of its own.
  static std::shared_ptr<const Params> entry_params(const PlannerEntry& p, const Scenario& scenario) {
    if (scenario.planner.name != p.label.planner_name || scenario.planner.params.empty()) return p.params;
    return std::make_shared<const Params>(
        resolve_planner(scenario, p.label.planner_name, p.assignments, p.field + ".params").params);
  }

  static std::shared_ptr<const CellGroup> make_group(const ScenarioEntry& e, const PlannerEntry& p,
                                                     const std::shared_ptr<const Params>& base,
                                                     const std::shared_ptr<const std::vector<GridAxis>>& grid,
                                                     const PlannerInfo& info, const Variant& variant) {
    auto g = std::make_shared<CellGroup>();
    g->scenario = e.name;
    g->planner = p.label.label;
    g->planner_name = p.label.planner_name;
    g->base_params = base;
    g->grid = grid;
    g->max_steps = p.max_steps;
    g->world = variant.scenario;
    g->overridden = variant.overridden;
    g->overrides = variant.overrides;
    g->plugin_file = info.plugin_file;
    g->plugin_hash = info.plugin_hash;
    return g;
  }

  /// `plugins:` a list of plugin files, relative to the spec, loaded now.
  void read_plugins(const YAML::Node& n, std::vector<std::string>& out) const {
    if (!n.IsDefined()) return;
    if (!n.IsSequence()) r_.fail(n, "plugins", "expected a list of plugin files (.so)");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string field = "plugins[" + std::to_string(i) + "]";
      out.push_back(resolve(base_, r_.text(n[i], field)));
      try {
        load_plugin(out.back());
      } catch (const Error& e) {
        r_.fail(n[i], field, e.what());
      }
    }
  }

  /// A list of planner labels, each one an entry's.
  std::vector<std::string> read_labels(const YAML::Node& list, const std::string& field,
                                       const std::vector<PlannerEntry>& planners) const {
    if (!list.IsSequence()) r_.fail(list, field, "expected a list of planner labels");
    std::vector<std::string> out;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string label = r_.text(list[k], field + "[" + std::to_string(k) + "]");
      const bool known = std::any_of(planners.begin(), planners.end(),
                                     [&](const PlannerEntry& p) { return p.label.label == label; });
      if (!known) r_.fail(list[k], field, "no planner entry is labelled '" + label + "'");
      out.push_back(label);
    }
    return out;
  }

  /// `metric: spl` or `metric: [spl, jerk_mean]`: names from the metric table.
  std::vector<MetricId> read_metrics(const YAML::Node& n, const std::string& field) const {
    std::vector<MetricId> out;
    const bool list = n.IsSequence();
    for (std::size_t k = 0; k < (list ? n.size() : 1); ++k) {
      const YAML::Node item = list ? n[k] : n;
      const std::string name = r_.text(item, field);
      const auto id = metric_from_name(name);
      if (!id) r_.fail(item, field, "unknown metric '" + name + "' (known: " + metric_names() + ")");
      out.push_back(*id);
    }
    return out;
  }

  void read_report(const YAML::Node& n, const std::vector<PlannerEntry>& planners,
                   ReportSpec& rep) {
    std::set<std::string> grid_keys;
    for (const PlannerEntry& p : planners)
      for (const GridAxis& axis : *p.grid) grid_keys.insert(axis.name);
    const YAML::Node m = n.IsDefined() ? n : YAML::Node(YAML::NodeType::Map);
    if (n.IsDefined()) r_.check_keys(n, "report", {"x", "x_label", "x_log", "figures"});
    rep.x = r_.text(m, "x", "report", grid_keys.size() == 1 ? *grid_keys.begin() : "");
    if (!rep.x.empty() && !grid_keys.count(rep.x))
      r_.fail(m["x"], "report.x", "'" + rep.x + "' is not a grid parameter of any planner");
    rep.x_label = r_.text(m, "x_label", "report", rep.x);
    rep.x_log = r_.boolean(m, "x_log", "report", true);
    if (const YAML::Node f = m["figures"]; f.IsDefined()) {
      if (!f.IsSequence()) r_.fail(f, "report.figures", "expected a list of figure sets");
      for (std::size_t i = 0; i < f.size(); ++i) {
        const std::string field = "report.figures[" + std::to_string(i) + "]";
        r_.check_keys(f[i], field, {"name", "title", "planners", "no_band", "metric"});
        FigureSet set;
        set.name = r_.text(r_.required(f[i], "name", field), field + ".name");
        if (!is_plain_name(set.name))
          r_.fail(f[i]["name"], field + ".name", "letters, digits and _ . + - only");
        set.title = r_.text(f[i], "title", field, set.name);
        set.planners = read_labels(r_.required(f[i], "planners", field), field + ".planners", planners);
        if (set.planners.empty())
          r_.fail(f[i]["planners"], field + ".planners", "expected a non-empty list of planner labels");
        if (const YAML::Node nb = f[i]["no_band"]; nb.IsDefined())
          set.no_band = read_labels(nb, field + ".no_band", planners);
        if (const YAML::Node mn = f[i]["metric"]; mn.IsDefined()) set.metrics = read_metrics(mn, field + ".metric");
        for (const FigureSet& other : rep.figures)
          if (other.name == set.name) r_.fail(f[i]["name"], field + ".name", "used twice");
        // Names chosen here become file names: two sets must not write one file.
        for (std::size_t j = 0; j < rep.figures.size(); ++j)
          for (const std::string& mine : figure_files(set))
            for (const std::string& theirs : figure_files(rep.figures[j]))
              if (mine == theirs)
                r_.fail(f[i]["name"], field + ".name",
                        detail::concat("'", set.name, "' would write ", mine, ", as report.figures[", j, "] ('",
                                       rep.figures[j].name, "') does: rename one"));
        rep.figures.push_back(std::move(set));
      }
    }
  }

  YamlReader r_;
  std::string name_;
  std::string base_;
  std::optional<YAML::Node> global_overrides_;
};

}  // namespace

Sweep parse_sweep(const std::string& yaml_text, const std::string& name_for_errors,
                  const std::string& base_dir) {
  // The only handle to the tree: load() releases it before building cells.
  std::optional<YAML::Node> document;
  document.emplace(load_yaml(yaml_text, name_for_errors));
  return with_yaml_errors(name_for_errors, [&] { return SpecLoader(name_for_errors, base_dir).load(document); });
}

Sweep load_sweep(const std::string& path) {
  const std::string base = fs::path(path).parent_path().string();
  return parse_sweep(read_text_file(path, limits::kSweepSpecBytes), path, base.empty() ? "." : base);
}

std::vector<const Cell*> shard_cells(const std::vector<Cell>& cells, int index, int count) {
  VOMCTS_CHECK(count >= 1 && index >= 1 && index <= count, "shard ", index, "/", count,
               ": expected 1 <= i <= N");
  std::vector<const Cell*> out;
  out.reserve(cells.size() / static_cast<std::size_t>(count) + 1);
  for (std::size_t j = static_cast<std::size_t>(index - 1); j < cells.size();
       j += static_cast<std::size_t>(count))
    out.push_back(&cells[j]);
  return out;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : parse_integer(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_integer(text.substr(slash + 1));
  VOMCTS_CHECK(i && n && *n >= 1 && *n <= 1000000 && *i >= 1 && *i <= *n, "--shard '", text,
               "': expected i/N with 1 <= i <= N (e.g. 1/4)");
  return {static_cast<int>(*i), static_cast<int>(*n)};
}

std::map<std::string, std::string> Cell::grid() const {
  std::map<std::string, std::string> out;
  const std::vector<GridAxis>& axes = *group->grid;
  const std::vector<std::size_t> at = point_indices(axes, grid_point);
  for (std::size_t k = 0; k < axes.size(); ++k) out[axes[k].name] = axes[k].values[at[k]];
  return out;
}

Params Cell::params() const {
  Params p = *group->base_params;
  for (const auto& [name, value] : grid()) p.set(name, value);
  return p;
}

std::string Cell::config_text() const { return hash_hex(config); }

std::string rerun_command(const Cell& cell) {
  const CellGroup& g = *cell.group;
  // One word for a POSIX shell: as it is when plain, else in single quotes
  // (each ' as '\'').
  auto quoted = [](const std::string& text) {
    const bool plain = !text.empty() && text.find_first_not_of(
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./=:,+-@%") == std::string::npos;
    if (plain) return text;
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
  };
  std::string cmd = "vomcts run " + quoted(g.world->path);
  if (g.overrides)
    for (const std::string& o : *g.overrides) cmd += " --override " + quoted(o);
  if (!g.plugin_file.empty()) cmd += " --plugin " + quoted(g.plugin_file);
  cmd += " --planner " + g.planner_name;
  // Every setting `vomcts run` would not pick by itself on this scenario
  // (its defaults, or the scenario's own planner: block).
  for (const std::string& a : settings_beyond_scenario(*g.world, {g.planner_name, cell.params()}))
    cmd += " --set " + quoted(a);
  cmd += " --seed " + std::to_string(cell.seed);
  if (g.max_steps > 0) cmd += " --max-steps " + std::to_string(g.max_steps);
  return cmd;
}

}  // namespace vomcts
