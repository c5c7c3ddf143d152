#pragma once
// Helpers of the crowd tests: worlds from YAML text and the positions of every
// obstacle at each sub-step of a macro-step (the world moves them straight).
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace vomcts::crowd_test {

inline Scenario scenario_from(const std::string& yaml) { return parse_scenario(yaml, "test.yaml"); }

/// Positions by id at the start of the current step.
inline std::map<int, Vec2> positions(const World& w) {
  std::map<int, Vec2> out;
  for (const ObstacleState& o : w.obstacles()) out[o.id] = o.position;
  return out;
}

/// Smallest centre distance minus the radii sum over all pairs, sampled at
/// `substeps` points of the straight motion from `a` to `b` (same ids).
inline double min_gap(const std::map<int, Vec2>& a, const std::map<int, Vec2>& b, double radius,
                      int substeps) {
  double best = 1e300;
  for (int k = 0; k <= substeps; ++k) {
    const double f = static_cast<double>(k) / substeps;
    std::vector<Vec2> p;
    for (const auto& [id, pa] : a)
      if (b.count(id)) p.push_back(pa + f * (b.at(id) - pa));
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) best = std::min(best, (p[i] - p[j]).norm() - 2 * radius);
  }
  return best;
}

/// Smallest centre distance minus the radii sum over all pairs of obstacles
/// during the last macro-step of `w`, at `samples` + 1 evenly spaced points of
/// it, on the paths the world moved them along.
inline double min_gap_within_last_step(const World& w, int samples) {
  double best = 1e300;
  for (int k = 0; k <= samples; ++k) {
    const std::vector<ObstacleState> o = w.obstacles_within_last_step(static_cast<double>(k) / samples);
    for (std::size_t i = 0; i < o.size(); ++i)
      for (std::size_t j = i + 1; j < o.size(); ++j)
        best = std::min(best, (o[i].position - o[j].position).norm() - o[i].radius - o[j].radius);
  }
  return best;
}

}  // namespace vomcts::crowd_test
