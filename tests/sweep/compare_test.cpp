// The metric set in sweep rows, summary.csv and `vomcts compare`: synthetic
// sweeps whose answers are known, and a sweep folder written before the
// metric set (tests/data/v0/sweep).
#include "sweep/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "core/error.hpp"
#include "sweep/spec.hpp"
#include "sweep/stats.hpp"
#include "sweep/summary.hpp"
#include "sweep_fixture.hpp"

namespace vomcts {
namespace {

using nlohmann::json;
using test::ScratchDir;
using test::shell;
namespace fs = std::filesystem;


/// A sweep row as the runner writes it, with the given metric values.
json row(const std::string& planner, std::uint64_t seed, const std::string& outcome,
         const std::map<std::string, double>& metrics, const std::string& grid_value = "") {
  json r;
  r["key"] = "s/" + planner + "/" + grid_value + "/" + std::to_string(seed);
  r["scenario"] = "s";
  r["planner"] = planner;
  r["planner_name"] = planner;
  r["grid"] = grid_value.empty() ? json::object() : json{{"simulations", grid_value}};
  r["seed"] = seed;
  r["outcome"] = outcome;
  r["steps"] = 10;
  r["discounted_return"] = 0.0;
  r["collided_while_moving"] = outcome == "collision";
  r["any_collision"] = outcome == "collision";
  r["contacts"] = 0;
  r["contacts_missed_by_step_end"] = 0;
  json m = json::object();
  for (const auto& [k, v] : metrics) m[k] = v;
  r["metrics"] = m;
  return r;
}

/// The CSV's cell in column `name` of data line `line` (1-based after the header).
std::string csv_cell(const std::string& csv, int line, const std::string& name) {
  std::istringstream in(csv);
  std::string header, text;
  std::getline(in, header);
  for (int k = 0; k < line; ++k) std::getline(in, text);
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream cells(s);
    while (std::getline(cells, cell, ',')) out.push_back(cell);
    if (!s.empty() && s.back() == ',') out.emplace_back();
    return out;
  };
  const auto names = split(header), cells = split(text);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i < cells.size() ? cells[i] : "";
  ADD_FAILURE() << "no column " << name;
  return "";
}

TEST(SummaryMetrics, RatesGetWilsonMeansGetStudentT) {
  std::vector<json> rows;
  const double spl[] = {0.9, 0.8, 0.0, 0.7};
  for (int s = 0; s < 4; ++s)
    rows.push_back(row("a", s, s == 2 ? "timeout" : "success",
                       {{"success", s == 2 ? 0.0 : 1.0}, {"spl", spl[s]}, {"jerk_mean", 0.5}}));
  const auto groups = summarize_rows(rows, {});
  ASSERT_EQ(groups.size(), 1u);
  const MetricSummary& success = groups[0].metric(MetricId::success);
  EXPECT_EQ(success.n, 4);
  EXPECT_DOUBLE_EQ(success.mean, 0.75);
  EXPECT_DOUBLE_EQ(success.ci_low, wilson_interval(3, 4).first);
  EXPECT_DOUBLE_EQ(success.ci_high, wilson_interval(3, 4).second);
  const MetricSummary& s = groups[0].metric(MetricId::spl);
  const MeanSummary expected = summarize({0.9, 0.8, 0.0, 0.7});
  EXPECT_DOUBLE_EQ(s.mean, 0.6);
  EXPECT_DOUBLE_EQ(s.ci_low, expected.ci_low);
  EXPECT_DOUBLE_EQ(s.ci_high, expected.ci_high);
  // A constant has a zero-width interval; a metric no row has is empty, n 0.
  EXPECT_DOUBLE_EQ(groups[0].metric(MetricId::jerk_mean).ci_low, 0.5);
  EXPECT_EQ(groups[0].metric(MetricId::time_to_collision_min).n, 0);

  const std::string csv = summary_csv(groups, {});
  for (const char* part : {"spl", "time_to_goal", "path_length_ratio", "jerk", "path_irregularity",
                           "near_miss", "personal_space"})
    EXPECT_NE(csv.substr(0, csv.find('\n')).find(part), std::string::npos) << part;
  EXPECT_EQ(csv_cell(csv, 1, "spl_mean"), "0.6");
  EXPECT_EQ(csv_cell(csv, 1, "spl_n"), "4");
  EXPECT_EQ(csv_cell(csv, 1, "success_mean"), "0.75");
  EXPECT_EQ(csv_cell(csv, 1, "time_to_collision_min_mean"), "");
  EXPECT_EQ(csv_cell(csv, 1, "time_to_collision_min_n"), "0");
}

TEST(Stats, McNemarExact) {
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_NEAR(mcnemar_exact_p(0, 10), 2.0 / 1024.0, 1e-15);
  EXPECT_NEAR(mcnemar_exact_p(1, 4), 2.0 * (1 + 5) / 32.0, 1e-15);  // 0.375
  EXPECT_EQ(mcnemar_exact_p(3, 3), 1.0);
  EXPECT_EQ(mcnemar_exact_p(4, 1), mcnemar_exact_p(1, 4));
  EXPECT_GT(mcnemar_exact_p(2000, 2100), 0.0);  // large counts stay finite
}

TEST(Stats, BootstrapIsSeededAndBracketsTheMean) {
  std::vector<double> v;
  for (int k = 0; k < 40; ++k) v.push_back(k % 7 * 0.5);
  const auto a = bootstrap_mean_interval(v, 2000, 5), b = bootstrap_mean_interval(v, 2000, 5);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, bootstrap_mean_interval(v, 2000, 6));
  const double mean = summarize(v).mean;
  EXPECT_LT(a.first, mean);
  EXPECT_GT(a.second, mean);
  // Close to the normal-theory interval for a sample this size.
  const MeanSummary t = summarize(v);
  EXPECT_NEAR(a.first, t.ci_low, 0.15);
  EXPECT_NEAR(a.second, t.ci_high, 0.15);
  EXPECT_EQ(bootstrap_mean_interval({2.0, 2.0, 2.0}, 100, 1), std::make_pair(2.0, 2.0));
}

std::vector<json> dominated_sweep() {
  // "worse" never succeeds; "better" always does, with SPL 0.25 higher; seed 9 only "better" ran.
  std::vector<json> rows;
  for (std::uint64_t s = 0; s < 10; ++s) {
    rows.push_back(row("worse", s, "timeout", {{"success", 0.0}, {"spl", 0.0}, {"jerk_mean", 0.1 * s}}));
    rows.push_back(row("better", s, "success", {{"success", 1.0}, {"spl", 0.25}, {"jerk_mean", 0.1 * s}}));
    rows.push_back(row("twin", s, "timeout", {{"success", 0.0}, {"spl", 0.0}, {"jerk_mean", 0.1 * s}}));
  }
  rows.push_back(row("better", 10, "success", {{"success", 1.0}, {"spl", 0.25}}));
  return rows;
}

const PairedMetric& metric_of(const PairedGroup& g, MetricId id) {
  for (const PairedMetric& m : g.metrics)
    if (m.metric == id) return m;
  throw std::runtime_error("metric missing");
}

TEST(Compare, ADominatingPlannerOnEverySeed) {
  CompareOptions o;
  o.baseline = "worse";
  o.against = "better";
  const auto groups = compare_rows(dominated_sweep(), o);
  ASSERT_EQ(groups.size(), 1u);
  const PairedGroup& g = groups[0];
  EXPECT_EQ(g.pairs, 10);
  EXPECT_EQ(g.against_unpaired, 1);
  ASSERT_EQ(g.outcome_changes.size(), 10u);
  EXPECT_EQ(g.outcome_changes[3].seed, 3u);
  EXPECT_EQ(g.outcome_changes[3].baseline, "timeout");
  const PairedMetric& s = metric_of(g, MetricId::success);
  EXPECT_EQ(s.difference, 1.0);
  EXPECT_EQ(s.ci_low, 1.0);
  EXPECT_EQ(s.ci_high, 1.0);
  EXPECT_EQ(s.against_only, 10);
  EXPECT_EQ(s.baseline_only, 0);
  EXPECT_NEAR(s.mcnemar_p, 2.0 / 1024.0, 1e-15);
  EXPECT_EQ(s.discordant_seeds.size(), 10u);
  const PairedMetric& spl = metric_of(g, MetricId::spl);
  EXPECT_DOUBLE_EQ(spl.difference, 0.25);
  EXPECT_DOUBLE_EQ(spl.ci_low, 0.25);
  EXPECT_TRUE(std::isnan(spl.mcnemar_p));
  // A metric neither row has: no pairs, no interval.
  EXPECT_EQ(metric_of(g, MetricId::time_to_goal).pairs, 0);
}

TEST(Compare, IdenticalPlannersGiveZeroAndPOne) {
  CompareOptions o;
  o.baseline = "worse";
  o.against = "twin";
  o.metrics = {MetricId::success, MetricId::jerk_mean};
  const auto groups = compare_rows(dominated_sweep(), o);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_TRUE(groups[0].outcome_changes.empty());
  ASSERT_EQ(groups[0].metrics.size(), 2u);
  for (const PairedMetric& m : groups[0].metrics) {
    EXPECT_EQ(m.difference, 0.0);
    EXPECT_EQ(m.ci_low, 0.0);
    EXPECT_EQ(m.ci_high, 0.0);
  }
  EXPECT_EQ(groups[0].metrics[0].mcnemar_p, 1.0);
  const std::string csv = compare_csv(groups, o);
  EXPECT_EQ(csv_cell(csv, 1, "metric"), "success");
  EXPECT_EQ(csv_cell(csv, 1, "mcnemar_p"), "1");
  EXPECT_EQ(csv_cell(csv, 2, "difference"), "0");
}

/// Seeds 0-2: "tree" and "mcts" at simulations 10 and 100, "vo" at one point.
std::vector<json> two_grid_rows() {
  std::vector<json> rows;
  for (std::uint64_t s = 0; s < 3; ++s) {
    for (const char* m : {"10", "100"}) {
      rows.push_back(row("tree", s, "success", {{"success", 1.0}}, m));
      rows.push_back(row("mcts", s, "timeout", {{"success", 0.0}}, m));
    }
    rows.push_back(row("vo", s, "collision", {{"success", 0.0}}));
  }
  return rows;
}

TEST(Compare, GridPointsPairByValueOrAgainstASingleOne) {
  const std::vector<json> rows = two_grid_rows();
  CompareOptions o;
  o.baseline = "mcts";
  o.against = "tree";
  auto groups = compare_rows(rows, o);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].baseline_params, "simulations=10");
  EXPECT_EQ(groups[0].against_params, "simulations=10");
  o.baseline = "vo";
  groups = compare_rows(rows, o);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[1].baseline_params, "");
  EXPECT_EQ(groups[1].against_params, "simulations=100");
  EXPECT_EQ(groups[1].pairs, 3);
  o.baseline = "nobody";
  EXPECT_THROW(compare_rows(rows, o), Error);
}

TEST(Compare, AtAndScenarioSelectOneGridPoint) {
  const std::vector<json> rows = two_grid_rows();
  CompareOptions o;
  o.baseline = "mcts";
  o.against = "tree";
  o.at = {"simulations=100.0"};  // by value, not text
  auto groups = compare_rows(rows, o);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].against_params, "simulations=100");
  EXPECT_EQ(groups[0].pairs, 3);
  o.baseline = "vo";  // one grid point: not filtered, matched to the selected one
  groups = compare_rows(rows, o);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].baseline_params, "");
  EXPECT_EQ(groups[0].against_params, "simulations=100");
  const auto message = [&](CompareOptions bad) {
    try {
      compare_rows(rows, bad);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CompareOptions bad = o;
  bad.at = {"simulations=50"};
  EXPECT_NE(message(bad).find("grid points: simulations=10 simulations=100"), std::string::npos) << message(bad);
  bad.at = {"depth=3"};
  EXPECT_NE(message(bad).find("neither planner's grid has 'depth'"), std::string::npos) << message(bad);
  bad.at = {"simulations"};
  EXPECT_NE(message(bad).find("expected NAME=VALUE"), std::string::npos) << message(bad);
  bad = o;
  bad.at.clear();
  bad.scenario = "nowhere";
  EXPECT_NE(message(bad).find("--scenario nowhere: no such scenario"), std::string::npos) << message(bad);
  bad.scenario = "s";
  EXPECT_EQ(compare_rows(rows, bad).size(), 2u);
}

std::string old_sweep() { return std::string(VOMCTS_SOURCE_DIR) + "/tests/data/v0/sweep"; }

TEST(OldSweep, ReportsWithWhatItsRowsSupport) {
  ScratchDir dir("oldsweep");
  fs::copy(old_sweep(), dir / "run");
  const auto [out, rc] = shell(std::string(VOMCTS_BINARY) + " report --no-figures " + dir / "run" +
                               " --metrics success,spl,path_length");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("| spl |"), std::string::npos) << out;
  const std::string csv = read_text_file(dir / "run/summary.csv");
  EXPECT_EQ(csv_cell(csv, 1, "success_n"), "3");
  EXPECT_EQ(csv_cell(csv, 1, "path_length_n"), "3");
  EXPECT_EQ(csv_cell(csv, 1, "planning_time_median_n"), "3");
  EXPECT_EQ(csv_cell(csv, 1, "spl_n"), "0");  // needs start and goal, which the old rows lack
  EXPECT_EQ(csv_cell(csv, 1, "spl_mean"), "");
}

TEST(CompareCli, WritesTableAndCsvAndRefusesBadInput) {
  ScratchDir dir("comparecli");
  fs::copy(old_sweep(), dir / "run");
  const std::string bin = VOMCTS_BINARY;
  auto [out, rc] = shell(bin + " compare " + dir / "run" + " --baseline vo_planner --against mcts_vo_tree");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("| success |"), std::string::npos) << out;
  EXPECT_NE(out.find("outcome differs on"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "run/compare.csv"));
  fs::remove(dir / "run/compare.csv");
  std::tie(out, rc) = shell(bin + " compare " + dir / "run" + " --baseline vo_planner --against mcts_vo_tree --metric spl,warp");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("unknown metric 'warp'"), std::string::npos) << out;
  std::tie(out, rc) = shell(bin + " compare " + dir / "run" + " --baseline vo_planner --against nobody");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("nobody"), std::string::npos) << out;
  std::tie(out, rc) = shell(bin + " compare " + dir / "run" +
                            " --baseline vo_planner --against mcts_vo_tree --out " + dir / "run/episodes.jsonl");
  EXPECT_EQ(rc, 1) << out;
  EXPECT_FALSE(fs::exists(dir / "run/compare.csv"));
  EXPECT_EQ(read_text_file(dir / "run/episodes.jsonl"), read_text_file(old_sweep() + "/episodes.jsonl"));
}

TEST(SpecMetrics, FigureMetricsByName) {
  const std::string base = test::tiny_spec() + "report:\n  figures:\n    - name: f\n      planners: [mcts]\n";
  const Sweep s = parse_sweep(base + "      metric: [spl, jerk_mean]\n", "m.yaml", ".");
  ASSERT_EQ(s.report.figures.size(), 1u);
  EXPECT_EQ(s.report.figures[0].metrics, (std::vector<MetricId>{MetricId::spl, MetricId::jerk_mean}));
  EXPECT_EQ(parse_sweep(base + "      metric: spl\n", "m.yaml", ".").report.figures[0].metrics.size(), 1u);
  try {
    parse_sweep(base + "      metric: warp\n", "m.yaml", ".");
    FAIL() << "accepted an unknown metric";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown metric 'warp'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vomcts
