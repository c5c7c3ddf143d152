#include "sim/crowd/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace vomcts {

namespace {
/// Cells per typical query range. A knot of agents at crowd densities (2-6
/// per m^2) puts the k = 10 nearest within about 1 m: 0.75 m cells for 3 m
/// ranges let a query there read a few cells instead of every agent within
/// 3 m (2, 3, 4 and 6 measured alike within noise in bench/crowd_bench.cpp).
constexpr double kCellsPerRange = 4.0;
}  // namespace

void NeighbourGrid::build(const std::vector<Vec2>& points, double typical_range) {
  Vec2 lo = Vec2::Constant(0.0), hi = Vec2::Constant(0.0);
  if (!points.empty()) lo = hi = points.front();
  for (const Vec2& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  cell_ = std::max(typical_range / kCellsPerRange, 1e-6);
  // Sparse scenes (a circle of agents) would make a dense grid mostly empty:
  // grow the cell until the grid has at most ~4 cells per point.
  const double cap = 4.0 * static_cast<double>(points.size()) + 16.0;
  while (((hi.x() - lo.x()) / cell_ + 1.0) * ((hi.y() - lo.y()) / cell_ + 1.0) > cap) cell_ *= 2.0;
  inv_cell_ = 1.0 / cell_;
  origin_ = lo;
  nx_ = static_cast<int>((hi.x() - lo.x()) * inv_cell_) + 1;
  ny_ = static_cast<int>((hi.y() - lo.y()) * inv_cell_) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  // Counting sort: count per cell, running sums (start_[c] = end of cell c),
  // then fill each cell from its end walking the points backwards, which
  // leaves start_[c] at the cell's beginning and its points in index order.
  start_.assign(cells + 1, 0);
  cell_scratch_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 rel = points[i] - lo;
    const int x = cell_of(rel.x(), inv_cell_, nx_), y = cell_of(rel.y(), inv_cell_, ny_);
    cell_scratch_[i] = static_cast<std::uint32_t>(y * nx_ + x);
    ++start_[cell_scratch_[i]];
  }
  for (std::size_t c = 1; c < cells; ++c) start_[c] += start_[c - 1];
  start_[cells] = static_cast<std::uint32_t>(points.size());
  entries_.resize(points.size());
  for (std::size_t i = points.size(); i-- > 0;)
    entries_[--start_[cell_scratch_[i]]] = {points[i], static_cast<std::uint32_t>(i)};
}

}  // namespace vomcts
