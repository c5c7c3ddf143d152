#include "sweep/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/error.hpp"
#include "core/params.hpp"
#include "core/rng.hpp"
#include "sweep/results.hpp"
#include "sweep/stats.hpp"
#include "sweep/summary.hpp"

namespace vomcts {

namespace {

using nlohmann::json;

struct Episode {
  std::string outcome;
  EpisodeMetrics metrics;
};

/// seed -> episode, for one (scenario, label, grid point).
using SeedMap = std::map<std::uint64_t, Episode>;
/// scenario -> grid point -> seeds.
using LabelRows = std::map<std::string, std::map<std::string, SeedMap>>;

LabelRows rows_of(const std::vector<json>& rows, const std::string& label) {
  LabelRows out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& r = rows[i];
    if (r.value("planner", std::string()) != label || is_error_row(r)) continue;
    const std::string where = detail::concat("row ", i + 1, " (", r.value("key", "?"), ")");
    VOMCTS_CHECK(r.contains("scenario") && r["scenario"].is_string() && r.contains("seed") &&
                     r["seed"].is_number_unsigned() && r.contains("outcome") && r["outcome"].is_string(),
                 where, ": expected string 'scenario' and 'outcome' and a non-negative integer 'seed'");
    SeedMap& seeds = out[r["scenario"].get<std::string>()][row_grid_key(r)];
    const std::uint64_t seed = r["seed"].get<std::uint64_t>();
    VOMCTS_CHECK(!seeds.count(seed), where, ": seed ", seed,
                 " appears twice for this planner and grid point; compare needs one episode per seed");
    seeds[seed] = {r["outcome"].get<std::string>(), row_metrics(r, where)};
  }
  VOMCTS_CHECK(!out.empty(), "no rows of planner '", label, "' in this sweep");
  return out;
}

/// Which grid points of the baseline meet which of the other planner.
std::vector<std::pair<std::string, std::string>> grid_pairs(const std::map<std::string, SeedMap>& b,
                                                            const std::map<std::string, SeedMap>& a) {
  std::vector<std::pair<std::string, std::string>> out;
  std::set<std::string> bk, ak;
  for (const auto& [k, v] : b) bk.insert(k);
  for (const auto& [k, v] : a) ak.insert(k);
  if (bk != ak && bk.size() == 1) {
    for (const std::string& k : ak) out.emplace_back(*bk.begin(), k);
  } else if (bk != ak && ak.size() == 1) {
    for (const std::string& k : bk) out.emplace_back(k, *ak.begin());
  } else {
    for (const std::string& k : bk)
      if (ak.count(k)) out.emplace_back(k, k);
  }
  // In the order of the swept values (m = 10, 20, ..., 100, not as text), by the varying side.
  const auto value = [](const std::string& point) {
    const std::size_t eq = point.find('=');
    const auto v = point.find(',') == std::string::npos && eq != std::string::npos
                       ? parse_real(point.substr(eq + 1))
                       : std::nullopt;
    return std::make_pair(v.value_or(HUGE_VAL), point);
  };
  std::stable_sort(out.begin(), out.end(), [&](const auto& x, const auto& y) {
    return std::make_pair(value(x.second), value(x.first)) < std::make_pair(value(y.second), value(y.first));
  });
  return out;
}

/// "k=v,k=v" -> {k: v}.
std::map<std::string, std::string> grid_values(const std::string& point) {
  std::map<std::string, std::string> out;
  std::size_t begin = 0;
  while (begin < point.size()) {
    const std::size_t comma = std::min(point.find(',', begin), point.size());
    const std::string kv = point.substr(begin, comma - begin);
    const std::size_t eq = kv.find('=');
    if (eq != std::string::npos) out[kv.substr(0, eq)] = kv.substr(eq + 1);
    begin = comma + 1;
  }
  return out;
}

bool same_value(const std::string& a, const std::string& b) {
  const auto x = parse_real(a), y = parse_real(b);
  return x && y ? *x == *y : a == b;
}

/// Whether a pair of grid points passes every `--at k=v`; `keyed` is set
/// when either side has a key asked for.
bool selected(const std::string& bp, const std::string& ap, const std::vector<std::pair<std::string, std::string>>& at,
              std::set<std::string>& keyed) {
  const auto b = grid_values(bp), a = grid_values(ap);
  for (const auto& [k, v] : at) {
    for (const auto* side : {&b, &a}) {
      const auto it = side->find(k);
      if (it == side->end()) continue;
      keyed.insert(k);
      if (!same_value(it->second, v)) return false;
    }
  }
  return true;
}

PairedMetric paired(MetricId id, const SeedMap& b, const SeedMap& a, const CompareOptions& o,
                    std::uint64_t stream) {
  PairedMetric pm;
  pm.metric = id;
  const bool binary = metric_info(id).kind == MetricKind::binary;
  std::vector<double> diffs;
  double sb = 0.0, sa = 0.0;
  for (const auto& [seed, eb] : b) {
    const auto it = a.find(seed);
    if (it == a.end()) continue;
    const auto& vb = eb.metrics[id];
    const auto& va = it->second.metrics[id];
    if (!vb || !va) continue;
    sb += *vb;
    sa += *va;
    diffs.push_back(*va - *vb);
    if (binary && (*vb != 0.0) != (*va != 0.0)) {
      ++(*vb != 0.0 ? pm.baseline_only : pm.against_only);
      pm.discordant_seeds.push_back(seed);
    }
  }
  pm.pairs = static_cast<int>(diffs.size());
  const double nan = std::nan("");
  pm.baseline_mean = pm.pairs ? sb / pm.pairs : nan;
  pm.against_mean = pm.pairs ? sa / pm.pairs : nan;
  pm.difference = pm.pairs ? (sa - sb) / pm.pairs : nan;
  std::tie(pm.ci_low, pm.ci_high) = bootstrap_mean_interval(diffs, o.resamples, stream);
  pm.mcnemar_p = binary ? mcnemar_exact_p(pm.baseline_only, pm.against_only) : nan;
  return pm;
}

}  // namespace

std::vector<PairedGroup> compare_rows(const std::vector<json>& rows, const CompareOptions& o) {
  VOMCTS_CHECK(o.baseline != o.against, "--baseline and --against name the same planner '", o.baseline, "'");
  const LabelRows base = rows_of(rows, o.baseline);
  const LabelRows other = rows_of(rows, o.against);
  std::vector<MetricId> metrics = o.metrics;
  if (metrics.empty())
    for (const MetricInfo& m : metric_table()) metrics.push_back(m.id);

  std::vector<std::pair<std::string, std::string>> at;
  for (const std::string& kv : o.at) {
    const std::size_t eq = kv.find('=');
    VOMCTS_CHECK(eq != std::string::npos && eq > 0 && eq + 1 < kv.size(), "--at: expected NAME=VALUE, got '",
                 kv.substr(0, 64), "'");
    at.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  std::set<std::string> keyed;   // --at keys some grid point has
  std::set<std::string> points;  // what there is, for the error message
  bool scenario_found = o.scenario.empty();

  std::vector<PairedGroup> out;
  for (const auto& [scenario, b_grid] : base) {
    const auto a_it = other.find(scenario);
    if (a_it == other.end()) continue;
    if (!o.scenario.empty() && scenario != o.scenario) continue;
    scenario_found = true;
    for (const auto& [bp, ap] : grid_pairs(b_grid, a_it->second)) {
      for (const std::string& p : {bp, ap})
        if (!p.empty()) points.insert(p);
      if (!selected(bp, ap, at, keyed)) continue;
      const SeedMap& b = b_grid.at(bp);
      const SeedMap& a = a_it->second.at(ap);
      PairedGroup g;
      g.scenario = scenario;
      g.baseline_params = bp;
      g.against_params = ap;
      for (const auto& [seed, eb] : b) {
        const auto it = a.find(seed);
        if (it == a.end()) {
          ++g.baseline_unpaired;
          continue;
        }
        ++g.pairs;
        if (eb.outcome != it->second.outcome) g.outcome_changes.push_back({seed, eb.outcome, it->second.outcome});
      }
      g.against_unpaired = static_cast<int>(a.size()) - g.pairs;
      if (g.pairs == 0) continue;
      // Each (group, metric) draws its own stream, so adding a metric or a
      // grid point never changes another's interval.
      const std::string group_name = scenario + "/" + bp + "/" + ap;
      for (const MetricId id : metrics)
        g.metrics.push_back(paired(id, b, a, o,
                                   derive_seed(o.seed, group_name, static_cast<std::uint64_t>(id))));
      out.push_back(std::move(g));
    }
  }
  if (!scenario_found) {
    std::string names;
    for (const auto& [scenario, grid] : base)
      if (other.count(scenario)) names += (names.empty() ? "" : ", ") + scenario;
    throw Error(detail::concat("--scenario ", o.scenario, ": no such scenario with rows of both planners (there: ",
                               names.empty() ? "none" : names, ")"));
  }
  std::string point_list;
  for (const std::string& p : points) point_list += (point_list.empty() ? "" : " ") + p;
  for (const auto& [k, v] : at)
    VOMCTS_CHECK(keyed.count(k), "--at ", k, "=", v, ": neither planner's grid has '", k, "' (grid points: ",
                 point_list.empty() ? "none" : point_list, ")");
  VOMCTS_CHECK(!out.empty(), "planners '", o.baseline, "' and '", o.against,
               "' share no (scenario, grid point, seed) cell to pair",
               at.empty() && o.scenario.empty() ? std::string() : " among the cells --at / --scenario select (grid points: " + (point_list.empty() ? std::string("none") : point_list) + ")");
  return out;
}

std::string compare_csv(const std::vector<PairedGroup>& groups, const CompareOptions& o) {
  std::string csv =
      "scenario,baseline,baseline_params,against,against_params,metric,unit,pairs,baseline_mean,"
      "against_mean,difference,difference_ci95_lo,difference_ci95_hi,baseline_only,against_only,"
      "mcnemar_p,discordant_seeds\n";
  for (const PairedGroup& g : groups) {
    for (const PairedMetric& m : g.metrics) {
      const MetricInfo& info = metric_info(m.metric);
      const bool binary = info.kind == MetricKind::binary;
      std::string seeds;
      for (const std::uint64_t s : m.discordant_seeds) seeds += (seeds.empty() ? "" : " ") + std::to_string(s);
      const std::vector<std::string> cells = {
          g.scenario, o.baseline, g.baseline_params, o.against, g.against_params, info.name, info.unit,
          std::to_string(m.pairs), csv_number(m.baseline_mean), csv_number(m.against_mean), csv_number(m.difference),
          csv_number(m.ci_low), csv_number(m.ci_high), binary ? std::to_string(m.baseline_only) : "",
          binary ? std::to_string(m.against_only) : "", csv_number(m.mcnemar_p), seeds};
      std::string line;
      for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? "," : "") + csv_field(cells[k]);
      csv += line + "\n";
    }
  }
  return csv;
}

}  // namespace vomcts
