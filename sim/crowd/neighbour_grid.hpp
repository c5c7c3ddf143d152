#pragma once
// A uniform grid over agent positions for k-nearest-neighbour queries within a
// range. Rebuilt from scratch each update (a counting sort: O(N)). Cells are a
// fraction of the typical query range, so that in a dense knot of agents a
// query reads the few cells around the point rather than every agent within
// the range; cells are visited nearest first and skipped once they cannot hold
// a point nearer than the k-th found (the answer does not depend on the order).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace vomcts {

class NeighbourGrid {
 public:
  /// One neighbour found by a query.
  struct Hit {
    double distance_sq = 0.0;  ///< m^2
    std::uint32_t index = 0;
  };

  /// Indexes `points` for queries of about `typical_range` m (any range works;
  /// longer ones read more cells). The cells are grown when the points are so
  /// spread that the grid would exceed ~4 cells per point.
  void build(const std::vector<Vec2>& points, double typical_range);

  /// The up to `k` points nearest to `p` with distance^2 < range^2, excluding
  /// index `self`, nearest first; ties by index so the answer does not depend
  /// on the build or visiting order. `accept(index)` filters.
  template <typename Accept>
  void nearest(const Vec2& p, double range, int k, std::uint32_t self, Accept accept,
               std::vector<Hit>& out) const;

 private:
  /// A point in cell order: its position copied beside its index, so a query
  /// reads one contiguous run per cell.
  struct Entry {
    Vec2 position;
    std::uint32_t index = 0;
  };
  static bool before(const Hit& a, const Hit& b) {
    return a.distance_sq < b.distance_sq || (a.distance_sq == b.distance_sq && a.index < b.index);
  }
  /// The cell column (row) holding coordinate offset `t` (m from the origin),
  /// clamped to the grid: build and queries share it.
  static int cell_of(double t, double inv_cell, int count) {
    const double c = std::floor(t * inv_cell);
    return !(c > 0.0) ? 0 : (c >= count - 1 ? count - 1 : static_cast<int>(c));  // NaN: cell 0
  }
  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0;
  double inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;  ///< cell c holds entries_[start_[c] .. start_[c + 1])
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> cell_scratch_;
};

template <typename Accept>
void NeighbourGrid::nearest(const Vec2& p, double range, int k, std::uint32_t self, Accept accept,
                            std::vector<Hit>& out) const {
  out.clear();
  if (k <= 0 || entries_.empty()) return;
  const auto full = static_cast<std::size_t>(k);
  const double range_sq = range * range;
  // Cells are skipped on a lower bound of their distance to p; the bound is
  // lowered by `slack` so that rounding in the cell boundaries (about 1e-16
  // relative) can never skip a point that the exact test would keep.
  const Vec2 rel = p - origin_;
  const double slack = 1e-9 * (cell_ + range + std::abs(rel.x()) + std::abs(rel.y()) +
                               std::abs(origin_.x()) + std::abs(origin_.y()));
  const int cx = cell_of(rel.x(), inv_cell_, nx_), cy = cell_of(rel.y(), inv_cell_, ny_);
  const int x0 = cell_of(rel.x() - range - slack, inv_cell_, nx_);
  const int x1 = cell_of(rel.x() + range + slack, inv_cell_, nx_);
  const int y0 = cell_of(rel.y() - range - slack, inv_cell_, ny_);
  const int y1 = cell_of(rel.y() + range + slack, inv_cell_, ny_);
  // Gap (m, >= 0) along one axis between p and cell column/row i.
  const auto gap = [&](double t, int i) {
    const double lo = i * cell_, hi = lo + cell_;
    return std::max(0.0, std::max(lo - t, t - hi) - slack);
  };
  const auto scan = [&](int x, int y) {
    const double gx = gap(rel.x(), x), gy = gap(rel.y(), y);
    const double bound = gx * gx + gy * gy;
    if (bound >= range_sq || (out.size() == full && bound > out.back().distance_sq)) return;
    const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
    for (std::uint32_t s = start_[c]; s < start_[c + 1]; ++s) {
      const Entry& e = entries_[s];
      if (e.index == self) continue;
      const double d2 = (e.position - p).squaredNorm();
      if (d2 >= range_sq) continue;
      const Hit h{d2, e.index};
      if (out.size() == full && !before(h, out.back())) continue;
      if (!accept(e.index)) continue;
      // Insertion keeps the list sorted (k is small, about 10): the farthest
      // drops out when full, the nearer ones shift up by one.
      if (out.size() < full) out.emplace_back();
      auto at = out.end() - 1;
      for (; at != out.begin() && before(h, *(at - 1)); --at) *at = *(at - 1);
      *at = h;
    }
  };
  // Square rings of cells around p's cell, nearest first. Every cell of ring
  // r > 0 is at least (r - 1) cells away from p along some axis.
  const int rings = std::max({cx - x0, x1 - cx, cy - y0, y1 - cy});
  for (int r = 0; r <= rings; ++r) {
    if (r > 1 && out.size() == full) {
      const double ring_gap = std::max(0.0, (r - 1) * cell_ - slack);
      if (ring_gap * ring_gap > out.back().distance_sq) break;
    }
    const int ya = cy - r, yb = cy + r, xa = cx - r, xb = cx + r;
    for (int y = std::max(ya, y0); y <= std::min(yb, y1); ++y) {
      if (y == ya || y == yb) {
        for (int x = std::max(xa, x0); x <= std::min(xb, x1); ++x) scan(x, y);
      } else {
        if (xa >= x0) scan(xa, y);
        if (xb <= x1 && xb != xa) scan(xb, y);
      }
    }
  }
}

}  // namespace vomcts
