// Aggregation: statistics checked against values computed by hand and
// against published Student-t quantiles; a fixed jsonl through summary.csv.
#include "sweep/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sweep/results.hpp"
#include "sweep/stats.hpp"

namespace vomcts {
namespace {

TEST(Stats, StudentTQuantilesMatchTables) {
  // Two-sided 95% critical values (any statistics table).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.30265273, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 3), 3.18244631, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.22813885, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.04227246, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.975, 49), 2.00957524, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.95, 5), 2.01504837, 1e-7);
  EXPECT_NEAR(student_t_quantile(0.025, 4), -2.77644511, 1e-7);
  // The CDF: symmetric, and the Cauchy case (dof 1) in closed form.
  EXPECT_NEAR(student_t_cdf(1.0, 1), 0.75, 1e-12);
  EXPECT_NEAR(student_t_cdf(-0.7, 7) + student_t_cdf(0.7, 7), 1.0, 1e-12);
  EXPECT_NEAR(student_t_cdf(0.0, 6), 0.5, 1e-15);
}

TEST(Stats, MeanStdAndIntervalByHand) {
  // 1, 2, 3, 6: mean 3, squared deviations 4 + 1 + 0 + 9 = 14, var 14/3,
  // std 2.1602469, half width t(0.975, 3) * std / 2 = 3.1824463 * 1.0801234.
  const MeanSummary m = summarize({1, 2, 3, 6});
  EXPECT_EQ(m.n, 4);
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.std, 2.1602469, 1e-7);
  EXPECT_NEAR(m.ci_low, 3.0 - 3.4374339, 1e-6);
  EXPECT_NEAR(m.ci_high, 3.0 + 3.4374339, 1e-6);
  const MeanSummary one = summarize({5});
  EXPECT_DOUBLE_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isnan(one.std));
  EXPECT_TRUE(std::isnan(one.ci_low));
  EXPECT_TRUE(std::isnan(summarize({}).mean));
}

TEST(Stats, WilsonIntervalAndMedian) {
  const auto [lo, hi] = wilson_interval(2, 4);  // z = 1.959964: centre 0.5, half z / (1 + z^2/4) * sqrt(1/16 + z^2/64) = 0.349961
  EXPECT_NEAR(lo, 0.150039, 1e-6);
  EXPECT_NEAR(hi, 0.849961, 1e-6);
  const auto [lo0, hi0] = wilson_interval(0, 50);  // [0, z^2 / (n + z^2)]
  EXPECT_DOUBLE_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 3.8414588 / 53.8414588, 1e-7);
  EXPECT_DOUBLE_EQ(median({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

/// A fixed episodes.jsonl: planner "a" at m = 10 (4 episodes) and m = 20 (1),
/// baseline "b" (2), listed in an order unlike the spec's.
const char* kRows = R"(
{"key":"s/b/-/0","scenario":"s","planner":"b","planner_name":"dwa","grid":{},"seed":0,"outcome":"collision","steps":9,"discounted_return":-1.5,"collided_while_moving":false,"any_collision":true,"contacts":1,"contacts_missed_by_step_end":1,"planning_ns":[100,300]}
{"key":"s/a/m=10/0","scenario":"s","planner":"a","planner_name":"mcts","grid":{"m":"10"},"seed":0,"outcome":"success","steps":2,"discounted_return":1,"collided_while_moving":false,"any_collision":false,"contacts":0,"contacts_missed_by_step_end":0,"planning_ns":[1000,3000]}
{"key":"s/a/m=20/0","scenario":"s","planner":"a","planner_name":"mcts","grid":{"m":"20"},"seed":0,"outcome":"out_of_bounds","steps":4,"discounted_return":-7,"collided_while_moving":false,"any_collision":false,"contacts":1,"contacts_missed_by_step_end":0,"planning_ns":[7,7,7,7]}
{"key":"s/a/m=10/1","scenario":"s","planner":"a","planner_name":"mcts","grid":{"m":"10"},"seed":1,"outcome":"success","steps":1,"discounted_return":2,"collided_while_moving":false,"any_collision":false,"contacts":0,"contacts_missed_by_step_end":0,"planning_ns":[2000]}
{"key":"s/a/m=10/2","scenario":"s","planner":"a","planner_name":"mcts","grid":{"m":"10"},"seed":2,"outcome":"collision","steps":3,"discounted_return":3,"collided_while_moving":true,"any_collision":true,"contacts":2,"contacts_missed_by_step_end":1,"planning_ns":[4000,5000,6000]}
{"key":"s/a/m=10/3","scenario":"s","planner":"a","planner_name":"mcts","grid":{"m":"10"},"seed":3,"outcome":"timeout","steps":0,"discounted_return":6,"collided_while_moving":false,"any_collision":false,"contacts":0,"contacts_missed_by_step_end":0,"planning_ns":[]}
{"key":"s/b/-/1","scenario":"s","planner":"b","planner_name":"dwa","grid":{},"seed":1,"outcome":"success","steps":30,"discounted_return":0.5,"collided_while_moving":false,"any_collision":false,"contacts":0,"contacts_missed_by_step_end":0,"planning_ns":[200]}
)";

SweepInfo fixed_info() {
  SweepInfo info;
  info.scenarios = {"s"};
  info.planners = {{"a", "mcts", true}, {"b", "dwa", false}};
  info.report.x = "m";
  return info;
}

std::vector<GroupSummary> fixed_groups() {
  const RowsFile f = parse_rows(std::string(kRows).substr(1), "fixed.jsonl");
  EXPECT_EQ(f.rows.size(), 7u);
  return summarize_rows(f.rows, fixed_info());
}

TEST(Summary, GroupsAndOrdersAsTheSpec) {
  const auto g = fixed_groups();
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].planner, "a");
  EXPECT_EQ(*g[0].x, 10.0);
  EXPECT_EQ(*g[1].x, 20.0);
  EXPECT_EQ(g[2].planner, "b");
  EXPECT_FALSE(g[2].x.has_value());
}

TEST(Summary, RatesReturnsTimesAndStepsByHand) {
  const GroupSummary a = fixed_groups()[0];
  EXPECT_EQ(a.episodes, 4);
  EXPECT_DOUBLE_EQ(a.rate(a.successes), 0.5);
  EXPECT_DOUBLE_EQ(a.rate(a.collisions_moving), 0.25);
  EXPECT_DOUBLE_EQ(a.rate(a.collisions_any), 0.25);
  EXPECT_DOUBLE_EQ(a.rate(a.timeouts), 0.25);
  EXPECT_DOUBLE_EQ(a.rate(a.out_of_bounds), 0.0);
  EXPECT_NEAR(a.success_ci.first, 0.150039, 1e-6);
  // Returns 1, 2, 3, 6 as in MeanStdAndIntervalByHand.
  EXPECT_DOUBLE_EQ(a.discounted_return.mean, 3.0);
  EXPECT_NEAR(a.discounted_return.std, 2.1602469, 1e-7);
  EXPECT_NEAR(a.discounted_return.ci_high, 6.4374339, 1e-6);
  // Every step pooled: 1, 3, 2, 4, 5, 6 us -> median 3.5 us, mean 3.5 us.
  EXPECT_EQ(a.planning_steps, 6);
  EXPECT_NEAR(a.plan_time_median, 3.5e-6, 1e-15);
  EXPECT_NEAR(a.plan_time_mean, 3.5e-6, 1e-15);
  // Successful episodes took 2 and 1 steps.
  EXPECT_DOUBLE_EQ(a.steps_to_goal_mean, 1.5);
  EXPECT_EQ(a.contacts, 2);
  EXPECT_EQ(a.contacts_missed_by_step_end, 1);
  const GroupSummary b = fixed_groups()[2];
  EXPECT_DOUBLE_EQ(b.rate(b.collisions_any), 0.5);
  EXPECT_DOUBLE_EQ(b.rate(b.collisions_moving), 0.0);  // a stopped robot was hit
  EXPECT_DOUBLE_EQ(b.discounted_return.mean, -0.5);
  EXPECT_NEAR(b.discounted_return.std, std::sqrt(2.0), 1e-12);  // (-1.5, 0.5): ss 2, n - 1 = 1
  EXPECT_NEAR(b.discounted_return.ci_low, -0.5 - 12.7062047 * std::sqrt(2.0) / std::sqrt(2.0), 1e-6);
  EXPECT_DOUBLE_EQ(b.plan_time_median, 200e-9);
}

TEST(Summary, CsvHasOneLinePerGroupAndEmptyFieldsForUndefinedValues) {
  const std::string csv = summary_csv(fixed_groups(), fixed_info());
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("scenario,planner,planner_name,params,m,episodes,success_rate,", 0), 0u) << header;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("s,a,mcts,m=10,10,4,0.5,0.150039,0.849961,0.25,", 0), 0u) << lines[0];
  // m = 20 has one episode: std and interval are empty, not 0 or nan.
  EXPECT_NE(lines[1].find(",-7,,,,"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind("s,b,dwa,,,2,0.5,", 0), 0u) << lines[2];
  EXPECT_EQ(csv.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace vomcts
