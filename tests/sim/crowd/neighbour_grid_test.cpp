// The neighbour grid (sim/crowd/neighbour_grid.cpp) against a brute-force
// answer: its cells, rings and pruning must never change which neighbours an
// agent sees, nor their order (ORCA's half-planes follow that order).
#include "sim/crowd/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

namespace vomcts {
namespace {

using Hit = NeighbourGrid::Hit;

std::vector<Hit> brute_force(const std::vector<Vec2>& pts, const Vec2& p, double range, int k,
                             std::uint32_t self, std::uint32_t refused_mod) {
  std::vector<Hit> all;
  for (std::uint32_t j = 0; j < pts.size(); ++j) {
    const double d2 = (pts[j] - p).squaredNorm();
    if (j != self && d2 < range * range && j % 7 != refused_mod) all.push_back({d2, j});
  }
  std::sort(all.begin(), all.end(), [](const Hit& a, const Hit& b) {
    return a.distance_sq < b.distance_sq || (a.distance_sq == b.distance_sq && a.index < b.index);
  });
  if (static_cast<int>(all.size()) > k) all.resize(static_cast<std::size_t>(std::max(k, 0)));
  return all;
}

TEST(NeighbourGrid, MatchesBruteForceInKnotsRingsAndTies) {
  Rng rng(2024);
  NeighbourGrid grid;
  std::vector<Hit> got;
  for (int trial = 0; trial < 40; ++trial) {
    // Half the points in a dense 2 m knot, the rest spread up to 60 m (so
    // the grid grows its cells), some duplicated (ties) or on cell borders.
    const int n = 1 + static_cast<int>(rng.uniform(0.0, 600.0));
    const double spread = rng.uniform(1.0, 60.0);
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) {
      Vec2 q(rng.uniform(-spread, spread), rng.uniform(-spread, spread));
      if (rng.uniform(0.0, 1.0) < 0.5) q = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
      if (i > 0 && i % 13 == 0) q = pts[static_cast<std::size_t>(i - 1)];
      if (i % 17 == 0) q = Vec2(0.75 * std::round(q.x() / 0.75), 0.75 * std::round(q.y() / 0.75));
      pts.push_back(q);
    }
    const double typical = rng.uniform(0.5, 4.0);
    grid.build(pts, typical);
    for (int q = 0; q < n; q += 3) {
      const auto self = static_cast<std::uint32_t>(q);
      // Ranges below, at and (supported, slower) above the typical one.
      const double range = typical * rng.uniform(0.1, 2.5);
      const int k = static_cast<int>(rng.uniform(0.0, 16.0));
      const std::uint32_t refused = static_cast<std::uint32_t>(trial % 7);
      grid.nearest(pts[self], range, k, self, [&](std::uint32_t j) { return j % 7 != refused; }, got);
      const std::vector<Hit> want = brute_force(pts, pts[self], range, k, self, refused);
      ASSERT_EQ(got.size(), want.size()) << "trial " << trial << " query " << q;
      for (std::size_t h = 0; h < want.size(); ++h) {
        EXPECT_EQ(got[h].index, want[h].index) << "trial " << trial << " query " << q << " rank " << h;
        EXPECT_EQ(got[h].distance_sq, want[h].distance_sq);
      }
    }
  }
}

TEST(NeighbourGrid, QueryOutsideTheIndexedBoxAndEmptyGrid) {
  NeighbourGrid grid;
  std::vector<Hit> got;
  grid.build({}, 3.0);
  grid.nearest(Vec2(0, 0), 3.0, 10, 0, [](std::uint32_t) { return true; }, got);
  EXPECT_TRUE(got.empty());
  const std::vector<Vec2> pts = {Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)};
  grid.build(pts, 3.0);
  // A point 1.5 m beyond the box still finds what lies within range (1.5 and
  // 2.5 m away, not 3.5 m).
  grid.nearest(Vec2(3.5, 0), 3.0, 10, 99, [](std::uint32_t) { return true; }, got);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].index, 2u);
  EXPECT_EQ(got[1].index, 1u);
}

}  // namespace
}  // namespace vomcts
