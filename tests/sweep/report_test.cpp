// `vomcts report`: summary.csv and PNG figures from a sweep folder, and a
// clear message (with no partial output) when gnuplot is missing.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <sstream>

#include "sweep/figures.hpp"
#include "sweep/runner.hpp"
#include "sweep_fixture.hpp"

namespace vomcts {
namespace {

using test::ScratchDir;
using test::shell;
namespace fs = std::filesystem;


void make_sweep(const std::string& dir, const std::string& extra = "") {
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = 2;
  o.progress = false;
  run_sweep(parse_sweep(test::tiny_spec() + extra, "tiny.yaml", "."), o);
}

bool is_png(const std::string& path) {
  const std::string head = read_text_file(path).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(Report, WithoutGnuplotSaysHowToInstallItAndWritesNothing) {
  ScratchDir dir("nognuplot");
  make_sweep(dir / "out");
  const auto [out, rc] = shell("PATH=/nonexistent " + std::string(VOMCTS_BINARY) + " report " + dir / "out");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("gnuplot"), std::string::npos) << out;
  EXPECT_NE(out.find("apt-get install gnuplot-nox"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out/summary.csv"));
  // --no-figures needs no gnuplot.
  const auto [out2, rc2] =
      shell("PATH=/nonexistent " + std::string(VOMCTS_BINARY) + " report --no-figures " + dir / "out");
  EXPECT_EQ(rc2, 0) << out2;
  EXPECT_TRUE(fs::exists(dir / "out/summary.csv"));
}

TEST(Report, DrawsEveryFigureSetAsPng) {
  if (shell("gnuplot --version").second != 0) GTEST_SKIP() << "gnuplot not installed";
  ScratchDir dir("figures");
  make_sweep(dir / "out",
             "report:\n  figures:\n    - {name: tree, planners: [mcts_vo_tree]}\n"
             "    - {name: both, title: Both, planners: [mcts_vo_tree, mcts], no_band: [mcts], metric: [spl, "
             "jerk_mean]}\n");
  const auto [out, rc] = shell(std::string(VOMCTS_BINARY) + " report " + dir / "out");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("| paper | mcts_vo_tree | 5 | 3 |"), std::string::npos) << out;  // the printed table
  for (const char* set : {"tree", "both"})
    for (const char* metric : {"collision", "return", "success", "time"}) {
      const std::string png = dir / ("out/figures/paper/" + std::string(set) + "_" + metric + ".png");
      ASSERT_TRUE(fs::exists(png)) << png;
      EXPECT_TRUE(is_png(png)) << png;
      EXPECT_GT(fs::file_size(png), 2000u) << png;
      EXPECT_LT(fs::file_size(png), 200000u) << png;
      EXPECT_FALSE(fs::exists(png + ".tmp"));
    }
  // The data behind the lines: one row per m, sorted by m.
  const std::string dat = read_text_file(dir / "out/figures/paper/data/both_mcts.dat");
  EXPECT_EQ(dat.find("\n5 "), dat.find('\n'));
  EXPECT_NE(dat.find("\n10 "), std::string::npos) << dat;
  // no_band drops only that planner's return band.
  const std::string gp = read_text_file(dir / "out/figures/paper/both.gp");
  EXPECT_EQ(gp.find("both_mcts.dat' using 1:($4-$5):($4+$5)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("both_mcts_vo_tree.dat' using 1:($4-$5):($4+$5)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("both_mcts.dat' using 1:10:11"), std::string::npos) << gp;  // rates keep theirs
  // Figures by metric name: mean at column 14 (then 17) with its 95% band beside it.
  for (const char* metric : {"spl", "jerk_mean"}) {
    const std::string png = dir / ("out/figures/paper/both_metric_" + std::string(metric) + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_TRUE(is_png(png)) << png;
  }
  EXPECT_FALSE(fs::exists(dir / "out/figures/paper/tree_metric_spl.png"));
  EXPECT_NE(gp.find("both_mcts.dat' using 1:15:16 with filledcurves"), std::string::npos) << gp;
  EXPECT_NE(gp.find("both_mcts.dat' using 1:17 with"), std::string::npos) << gp;
  EXPECT_NE(dat.find(" metric_spl metric_spl_lo metric_spl_hi metric_jerk_mean"), std::string::npos) << dat;
}

TEST(Report, PlannersWithoutTheXParameterAreFlatOverTheXRange) {
  if (shell("gnuplot --version").second != 0) GTEST_SKIP() << "gnuplot not installed";
  ScratchDir dir("flat");
  SweepOptions o;
  o.out_dir = dir / "out";
  o.progress = false;
  run_sweep(parse_sweep("scenarios: [" + test::paper_scenario() +
                            "]\nseeds: [1, 2]\nplanners:\n  - {name: mcts, grid: {simulations: [4, "
                            "8]}, max_steps: 20}\n  - vo_planner\n",
                        "flat.yaml", "."),
            o);
  const auto [out, rc] = shell(std::string(VOMCTS_BINARY) + " report " + dir / "out");
  ASSERT_EQ(rc, 0) << out;
  std::istringstream dat(read_text_file(dir / "out/figures/paper/data/all_vo_planner.dat"));
  std::string header, first, second, extra;
  std::getline(dat, header);
  std::getline(dat, first);
  std::getline(dat, second);
  EXPECT_FALSE(std::getline(dat, extra));
  EXPECT_EQ(first.rfind("4 ", 0), 0u) << first;   // from the smallest m ...
  EXPECT_EQ(second.rfind("8 ", 0), 0u) << second;  // ... to the largest, same values
  EXPECT_EQ(first.substr(first.find(' ')), second.substr(second.find(' ')));
  EXPECT_NE(read_text_file(dir / "out/figures/paper/all.gp").find("all_vo_planner.dat' using 1:3 with lines dt 2"),
            std::string::npos);
}

TEST(Report, AFigureFolderThatCannotBeMadeFailsBeforeTheSummaryIsWritten) {
  if (shell("gnuplot --version").second != 0) GTEST_SKIP() << "gnuplot not installed";
  ScratchDir dir("figures_blocked");
  make_sweep(dir / "out");
  test::write_text(dir / "out/figures", "a file where the figure folder goes");
  const auto [out, rc] = shell(std::string(VOMCTS_BINARY) + " report " + dir / "out");
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("--figures " + dir / "out/figures"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "out/summary.csv"));
}

TEST(Report, MissingFolderIsAClearError) {
  const auto [out, rc] = shell(std::string(VOMCTS_BINARY) + " report --no-figures /nonexistent/dir");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(out.find("/nonexistent/dir/episodes.jsonl: not found"), std::string::npos) << out;
}

}  // namespace
}  // namespace vomcts
