#pragma once
// The report's figures in the style of the paper's Figures 3 and 4: collision
// rate, discounted return (mean +- std band), success rate and planning time
// per step (mean +- std band, log scale) against the x parameter (m), one line
// per planner, planners without that parameter drawn flat and dashed. Drawn
// by gnuplot (pngcairo) from data files written beside the PNGs.
#include <string>
#include <vector>

#include "sweep/summary.hpp"

namespace vomcts {

/// Throws vomcts::Error saying how to install gnuplot when `gnuplot` (on PATH)
/// does not run or lacks the pngcairo terminal.
void require_gnuplot();

/// Draws every figure set for every scenario into `dir`/<scenario>/ as
/// <set>_{collision,return,success,time}.png and <set>_metric_<name>.png for
/// each metric the set names (mean or rate with its 95% band), with <set>.gp and data/*.dat
/// beside them; returns the PNG paths. Each PNG is written under a temporary
/// name and renamed once gnuplot succeeded.
std::vector<std::string> draw_figures(const std::vector<GroupSummary>& groups, const SweepInfo& info,
                                      const std::string& dir);

/// The files draw_figures writes for one figure set in a scenario's folder,
/// relative to it: <set>.gp, a PNG per panel, data/<set>_<label>.dat per
/// planner. The spec loader checks that no two sets share one (they would
/// overwrite each other's figures), so a report never fails or loses a
/// figure over names the spec gave.
std::vector<std::string> figure_files(const FigureSet& set);

/// The figure sets to draw: the info's, or one set "all" with every planner.
std::vector<FigureSet> figure_sets(const std::vector<GroupSummary>& groups, const SweepInfo& info);

}  // namespace vomcts
