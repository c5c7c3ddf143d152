#include "sweep/figures.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "sim/atomic_file.hpp"
#include "sim/record.hpp"

extern char** environ;

namespace vomcts {

namespace {

namespace fs = std::filesystem;

/// Runs `gnuplot args...` (found on PATH); returns its exit status, or -1
/// when it could not be started. Output is silenced when `quiet`.
int run_gnuplot(const std::vector<std::string>& args, bool quiet) {
  std::vector<std::string> argv_s = {"gnuplot"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The paper's colours where it names them (blue MCTS, orange MCTS_VO2, red
/// MCTS_VO_ROLLOUT, green MCTS_VO_TREE); the rest of the same palette after.
std::string colour_for(const std::string& planner_name, int fallback_index) {
  static const std::map<std::string, std::string> paper = {
      {"mcts", "#1f77b4"},       {"mcts_vo2", "#ff7f0e"}, {"mcts_vo_tree", "#2ca02c"},
      {"mcts_vo_rollout", "#d62728"}, {"vo_planner", "#9467bd"}, {"dwa", "#8c564b"},
      {"nmpc", "#e377c2"},       {"nmpc_reference", "#e377c2"}};
  static const char* others[] = {"#7f7f7f", "#bcbd22", "#17becf", "#1f77b4", "#ff7f0e",
                                 "#2ca02c", "#d62728", "#9467bd"};
  const auto it = paper.find(planner_name);
  return it != paper.end() ? it->second : others[fallback_index % 8];
}

/// `s` as a gnuplot single-quoted string: the one escape there is '' for a
/// quote; a line break (which such a string cannot hold) becomes a space.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "'";
}

/// A name from the data (a row's scenario, a planner label) as one path
/// component inside the report folder: letters, digits and _ . + - kept,
/// anything else (a '/', an absolute path, "..") replaced by '_', and a
/// hash of the original appended when anything changed, so two names never
/// share a file.
std::string file_component(const std::string& name) {
  std::string out;
  for (const char c : name)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '+' || c == '-' ? c : '_';
  if (out.empty() || out.find_first_not_of('.') == std::string::npos) out = "_" + out;
  if (out == name) return out;
  Fnv1a64 h;
  for (const char c : name) h.add_u64(static_cast<unsigned char>(c));
  return out + "_" + hash_hex(h.value()).substr(0, 8);
}

/// The four panels every set draws (the paper's), before its metric panels.
constexpr const char* kFixedPanels[] = {"collision", "return", "success", "time"};

/// "metric_spl": the panel of a metric ("metric_" keeps it apart from the fixed ones).
std::string metric_panel(MetricId id) { return std::string("metric_") + metric_info(id).name; }

std::string png_name(const std::string& set, const std::string& panel) { return set + "_" + panel + ".png"; }
std::string data_name(const std::string& set, const std::string& label) {
  return file_component(set + "_" + label + ".dat");
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

struct Series {
  std::string label;
  std::string colour;
  bool flat = false;  ///< no x: drawn as a horizontal line over the x range
  bool band = true;   ///< draw the return's std band
  std::string data;   ///< data file path
};

/// Columns: 1 x, 2 success, 3 collision (moving), 4 return mean, 5 return std,
/// 6 plan mean (s), 7 plan std (s), 8 plan median (s), 9 any collision,
/// 10-11 success Wilson 95% interval, 12-13 collision Wilson 95% interval.
/// Then per metric of the set: mean, 95% low, 95% high (NaN when undefined:
/// gnuplot leaves the point out; a missing interval falls back to the mean).
std::string data_line(double x, const GroupSummary& g, const std::vector<MetricId>& metrics) {
  auto f = [](double v) { return std::isfinite(v) ? num(v) : std::string("0"); };
  std::string line = num(x) + " " + f(g.rate(g.successes)) + " " + f(g.rate(g.collisions_moving)) + " " +
         f(g.discounted_return.mean) + " " + f(g.discounted_return.std) + " " +
         f(g.plan_time_mean) + " " + f(g.plan_time_std) + " " + f(g.plan_time_median) + " " +
         f(g.rate(g.collisions_any)) + " " + f(g.success_ci.first) + " " + f(g.success_ci.second) +
         " " + f(g.collision_ci.first) + " " + f(g.collision_ci.second);
  for (const MetricId id : metrics) {
    const MetricSummary& m = g.metric(id);
    auto or_mean = [&m](double v) { return std::isfinite(v) ? v : m.mean; };
    for (const double v : {m.mean, or_mean(m.ci_low), or_mean(m.ci_high)})
      line += " " + (std::isfinite(v) ? num(v) : std::string("NaN"));
  }
  return line + "\n";
}

/// The first data column of the i-th metric of a set (1-based, after the 13 fixed ones).
int metric_column(std::size_t i) { return 14 + 3 * static_cast<int>(i); }

}  // namespace

void require_gnuplot() {
  const int rc = run_gnuplot({"-e", "set terminal pngcairo"}, true);
  if (rc == 0) return;
  throw Error(rc < 0 ? "gnuplot not found on PATH: the report draws its figures with it. Install it "
                       "with `sudo apt-get install gnuplot-nox` (Debian/Ubuntu; scripts/setup.sh "
                       "does), or pass --no-figures for summary.csv only"
                     : "gnuplot runs but lacks the pngcairo terminal: install `gnuplot-nox` "
                       "(Debian/Ubuntu), or pass --no-figures for summary.csv only");
}

std::vector<std::string> figure_files(const FigureSet& set) {
  std::vector<std::string> out = {set.name + ".gp"};
  for (const char* p : kFixedPanels) out.push_back(png_name(set.name, p));
  for (const MetricId id : set.metrics) out.push_back(png_name(set.name, metric_panel(id)));
  for (const std::string& label : set.planners) out.push_back("data/" + data_name(set.name, label));
  return out;
}

std::vector<FigureSet> figure_sets(const std::vector<GroupSummary>& groups, const SweepInfo& info) {
  if (!info.report.figures.empty()) return info.report.figures;
  FigureSet all{"all", info.name.empty() ? "all planners" : info.name, {}, {}, {}};
  for (const PlannerLabel& p : info.planners) all.planners.push_back(p.label);
  for (const GroupSummary& g : groups)
    if (std::find(all.planners.begin(), all.planners.end(), g.planner) == all.planners.end())
      all.planners.push_back(g.planner);
  return {all};
}

std::vector<std::string> draw_figures(const std::vector<GroupSummary>& groups, const SweepInfo& info,
                                      const std::string& dir) {
  std::vector<std::string> scenarios = info.scenarios;
  for (const GroupSummary& g : groups)
    if (std::find(scenarios.begin(), scenarios.end(), g.scenario) == scenarios.end())
      scenarios.push_back(g.scenario);
  const std::vector<FigureSet> sets = figure_sets(groups, info);
  const std::string x_label = info.report.x_label.empty() ? "x" : info.report.x_label;
  std::vector<std::string> pngs;

  for (const std::string& scenario : scenarios) {
    const fs::path sdir = fs::absolute(fs::path(dir) / file_component(scenario));
    fs::create_directories(sdir / "data");
    for (const FigureSet& set : sets) {
      // The x range and ticks come from the swept planners of this set.
      std::set<double> xs;
      for (const GroupSummary& g : groups)
        if (g.scenario == scenario && g.x &&
            std::find(set.planners.begin(), set.planners.end(), g.planner) != set.planners.end())
          xs.insert(*g.x);
      const bool log_x = info.report.x_log && !xs.empty() && *xs.begin() > 0;
      const double x_lo = xs.empty() ? 0.0 : *xs.begin();
      const double x_hi = xs.empty() ? 1.0 : (xs.size() == 1 ? x_lo + 1.0 : *xs.rbegin());

      // metric_<name>: the fixed columns already say success and collision
      // (the rates of summary.csv), and a data file names each column once.
      std::string metric_header;
      for (const MetricId id : set.metrics)
        for (const char* part : {"", "_lo", "_hi"})
          metric_header += " metric_" + std::string(metric_info(id).name) + part;
      std::vector<Series> series;
      for (std::size_t k = 0; k < set.planners.size(); ++k) {
        std::vector<const GroupSummary*> mine;
        for (const GroupSummary& g : groups)
          if (g.scenario == scenario && g.planner == set.planners[k]) mine.push_back(&g);
        if (mine.empty()) continue;
        Series s;
        s.label = set.planners[k];
        s.colour = colour_for(mine.front()->planner_name, static_cast<int>(k));
        s.band = std::find(set.no_band.begin(), set.no_band.end(), s.label) == set.no_band.end();
        s.flat = std::none_of(mine.begin(), mine.end(), [](const GroupSummary* g) { return g->x.has_value(); });
        std::string text;
        if (s.flat) {
          // One group (or the first) drawn flat, like the paper's baselines.
          text = data_line(x_lo, *mine.front(), set.metrics) + data_line(x_hi, *mine.front(), set.metrics);
        } else {
          std::vector<const GroupSummary*> swept;
          for (const GroupSummary* g : mine)
            if (g->x) swept.push_back(g);
          std::sort(swept.begin(), swept.end(),
                    [](const GroupSummary* a, const GroupSummary* b) { return *a->x < *b->x; });
          for (const GroupSummary* g : swept) text += data_line(*g->x, *g, set.metrics);
        }
        s.data = (sdir / "data" / data_name(set.name, s.label)).string();
        write_file_atomically(s.data, "# x success collision return_mean return_std plan_mean "
                                      "plan_std plan_median any_collision success_lo success_hi collision_lo collision_hi" +
                                      metric_header + "\n" + text);
        series.push_back(std::move(s));
      }
      if (series.empty()) continue;

      std::string gp;
      // noenhanced: planner names keep their underscores (no subscripts).
      gp += "set terminal pngcairo size 760,480 font 'DejaVu Sans,11' linewidth 1.5 noenhanced\n";
      gp += "set grid lc rgb '#dddddd'\nset key outside right top reverse Left samplen 2.5\n";
      gp += "set border 3\nset tics nomirror\n";
      gp += "set xlabel " + quoted(x_label) + "\n";
      gp += log_x ? "set logscale x\n" : "unset logscale x\n";
      gp += "set xrange [" + num(log_x ? x_lo / 1.15 : x_lo) + ":" + num(log_x ? x_hi * 1.15 : x_hi) + "]\n";
      if (!xs.empty() && xs.size() <= 12) {
        std::string tics;
        for (double x : xs) tics += (tics.empty() ? "" : ", ") + num(x);
        gp += "set xtics (" + tics + ")\n";
      }
      gp += "set style fill transparent solid 0.15 noborder\nset format y '%g'\n";
      struct Panel {
        std::string metric;
        std::string title;
        std::string column;  // gnuplot using-expression for the line
        std::string band;    // lower:upper, or empty
        bool log_y;
        std::string yrange;
      };
      std::vector<Panel> panels = {
          {kFixedPanels[0], "collision rate, robot moving (95% Wilson band)", "3", "12:13", false,
           "[-0.02:1.02]"},
          {kFixedPanels[1], "discounted return (mean +- std)", "4", "($4-$5):($4+$5)", false, "[*:*]"},
          {kFixedPanels[2], "success rate (95% Wilson band)", "2", "10:11", false, "[-0.02:1.02]"},
          {kFixedPanels[3], "planning time per step, s (mean +- std)", "($6>0?$6:1/0)",
           "($6-$7>$6/20?$6-$7:$6/20):($6+$7)", true, "[*:*]"}};
      for (std::size_t i = 0; i < set.metrics.size(); ++i) {
        const MetricInfo& m = metric_info(set.metrics[i]);
        const int c = metric_column(i);
        const bool rate = m.kind == MetricKind::binary;
        panels.push_back({metric_panel(set.metrics[i]),
                          std::string(m.name) + (std::string(m.unit) == "1" ? "" : std::string(", ") + m.unit) +
                              (rate ? " (95% Wilson band)" : " (mean, 95% t band)"),
                          std::to_string(c), std::to_string(c + 1) + ":" + std::to_string(c + 2), false,
                          rate ? "[-0.02:1.02]" : "[*:*]"});
      }
      std::vector<std::pair<std::string, std::string>> renames;
      for (const Panel& p : panels) {
        const std::string png = (sdir / png_name(set.name, p.metric)).string();
        const std::string tmp = png + ".tmp";
        renames.emplace_back(tmp, png);
        gp += "\nset output " + quoted(tmp) + "\n";
        gp += "set title " + quoted(set.title + ": " + p.title) + "\n";
        gp += "set yrange " + p.yrange + "\n";
        gp += p.log_y ? "set logscale y\n" : "unset logscale y\n";
        std::string plot;
        for (const Series& s : series) {
          const std::string c = "lc rgb '" + s.colour + "'";
          if (!p.band.empty() && (s.band || p.metric != "return"))
            plot += (plot.empty() ? "" : ", \\\n     ") + quoted(s.data) + " using 1:" + p.band +
                    " with filledcurves " + c + " notitle";
        }
        for (const Series& s : series) {
          const std::string c = "lc rgb '" + s.colour + "'";
          const std::string style = s.flat ? " with lines dt 2 lw 2 " : " with linespoints pt 7 ps 0.8 lw 2 ";
          plot += (plot.empty() ? "" : ", \\\n     ") + quoted(s.data) + " using 1:" + p.column +
                  style + c + " title " + quoted(s.label);
        }
        gp += "plot " + plot + "\n";
      }
      gp += "set output\n";
      const std::string script = (sdir / (set.name + ".gp")).string();
      write_file_atomically(script, gp);
      const int rc = run_gnuplot({script}, false);
      VOMCTS_CHECK(rc == 0, "gnuplot failed on ", script, " (exit ", rc, ")");
      for (const auto& [tmp, png] : renames) {
        fs::rename(tmp, png);
        pngs.push_back(png);
      }
    }
  }
  return pngs;
}

}  // namespace vomcts
