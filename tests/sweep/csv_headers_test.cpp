// Every table the project writes names each column once (issue 31): a
// reader keyed by name (csv.DictReader, pandas) must not pair a value with
// another column's. The end-to-end test runs each command that writes one
// and reads every .csv and .dat file it left.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "sweep/compare.hpp"
#include "sweep/summary.hpp"
#include "sweep_fixture.hpp"

namespace vomcts {
namespace {

using test::ScratchDir;
using test::shell;
namespace fs = std::filesystem;

/// The names of a CSV header line (RFC 4180 quoting), or of a gnuplot data
/// file's "# a b c" line.
std::vector<std::string> header_names(const std::string& line, bool data_file) {
  std::vector<std::string> out;
  if (data_file) {
    std::istringstream in(line.substr(1));
    for (std::string w; in >> w;) out.push_back(w);
    return out;
  }
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cell += '"', ++i;
      else if (c == '"') quoted = false;
      else cell += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

/// The header of a file's text: a CSV's first line not starting with '#'
/// (export-obstacles writes comment lines first), a data file's first line.
std::vector<std::string> header_of(const std::string& text, bool data_file) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (data_file || line.empty() || line[0] != '#') return header_names(line, data_file);
  return {};
}

/// The names that appear more than once, "" when none.
std::string repeated(const std::vector<std::string>& names) {
  std::map<std::string, int> count;
  std::string out;
  for (const std::string& n : names)
    if (++count[n] == 2) out += (out.empty() ? "" : ", ") + n;
  return out;
}

TEST(CsvHeaders, SummaryNamesEachColumnOnce) {
  const std::vector<std::string> columns = summary_csv_columns({});
  EXPECT_EQ(repeated(columns), "");
  // The older rates' intervals are named after them; the metric set keeps <metric>_ci95_*.
  for (const char* name : {"success_rate_ci95_lo", "collision_rate_ci95_hi", "success_ci95_lo", "collision_ci95_hi"})
    EXPECT_EQ(std::count(columns.begin(), columns.end(), name), 1) << name;
  // A report x named like another column is written grid_<name>.
  SweepInfo info;
  for (const std::string x : {"episodes", "spl_mean", "scenario"}) {
    info.report.x = x;
    const std::vector<std::string> c = summary_csv_columns(info);
    EXPECT_EQ(repeated(c), "") << x;
    EXPECT_EQ(c[kSummaryXColumn], "grid_" + x);
  }
  info.report.x = "simulations";
  EXPECT_EQ(summary_csv_columns(info)[kSummaryXColumn], "simulations");
  // Every data line has as many fields as the header (csv_field quotes a comma).
  GroupSummary g;
  g.scenario = "a,b";
  g.params = "m=1,c=2";
  const std::string csv = summary_csv({g}, info);
  std::istringstream in(csv);
  std::string head, line;
  std::getline(in, head);
  std::getline(in, line);
  EXPECT_EQ(header_names(line, false).size(), header_names(head, false).size());
}

TEST(CsvHeaders, FigureMetricListedTwiceIsDrawnOnce) {
  const SweepInfo info = parse_sweep_info(
      R"({"report": {"figures": [{"name": "f", "planners": ["a"], "metrics": ["spl", "success", "spl"]}]}})",
      "sweep.json");
  ASSERT_EQ(info.report.figures.size(), 1u);
  EXPECT_EQ(info.report.figures[0].metrics, (std::vector<MetricId>{MetricId::spl, MetricId::success}));
}

/// A sweep, its report (with figures when gnuplot runs), a comparison, a
/// record and its obstacle export, all in `dir`.
void write_every_table(const ScratchDir& dir, bool figures) {
  const std::string bin = VOMCTS_BINARY;
  // The figure set names success and collision, which the data files' fixed
  // columns name too.
  test::write_text(dir / "spec.yaml", "name: headers\n"
                                      "scenarios: [" + test::paper_scenario() + "]\n"
                                      "seeds: [0, 1]\n"
                                      "planners:\n"
                                      "  - {name: mcts_vo_tree, grid: {simulations: [5, 10]}, max_steps: 8}\n"
                                      "  - {name: vo_planner, max_steps: 8}\n"
                                      "report:\n"
                                      "  figures: [{name: f, planners: [mcts_vo_tree, vo_planner], "
                                      "metric: [success, collision, spl]}]\n");
  auto [out, rc] = shell(bin + " sweep " + dir / "spec.yaml" + " --out " + dir / "run" + " --jobs 1");
  ASSERT_EQ(rc, 0) << out;
  std::tie(out, rc) = shell(bin + " report " + (figures ? "" : "--no-figures ") + dir / "run");
  ASSERT_EQ(rc, 0) << out;
  std::tie(out, rc) = shell(bin + " compare " + dir / "run" + " --baseline vo_planner --against mcts_vo_tree");
  ASSERT_EQ(rc, 0) << out;
  std::tie(out, rc) = shell(bin + " run " + test::paper_scenario() +
                            " --planner vo_planner --seed 0 --max-steps 5 --out " + dir / "r.json");
  ASSERT_EQ(rc, 0) << out;
  std::tie(out, rc) = shell(bin + " export-obstacles " + dir / "r.json" + " --csv " + dir / "obstacles.csv");
  ASSERT_EQ(rc, 0) << out;
}

TEST(CsvHeaders, NoTableTheCommandsWriteRepeatsAName) {
  const bool figures = shell("gnuplot --version").second == 0;
  ScratchDir dir("csvheaders");
  ASSERT_NO_FATAL_FAILURE(write_every_table(dir, figures));
  std::set<std::string> csv_files;
  int data_files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.path())) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".csv" && ext != ".dat")) continue;
    const std::vector<std::string> names = header_of(read_text_file(e.path().string()), ext == ".dat");
    EXPECT_GE(names.size(), 3u) << e.path();
    EXPECT_EQ(repeated(names), "") << e.path();
    if (ext == ".csv") csv_files.insert(e.path().filename().string());
    else ++data_files;
  }
  EXPECT_EQ(csv_files, (std::set<std::string>{"summary.csv", "compare.csv", "obstacles.csv"}));
  if (figures) EXPECT_EQ(data_files, 2);  // one per planner of the figure set
  else std::cout << "gnuplot not installed: figure data files not checked\n";
}

}  // namespace
}  // namespace vomcts
