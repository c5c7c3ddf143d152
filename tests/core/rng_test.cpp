#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace vomcts {
namespace {

TEST(Rng, KnownFirstWordsOfSplitMix64) {
  // SplitMix64 seeded with 0: published reference outputs.
  Rng rng(0);
  EXPECT_EQ(rng.next_u64(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.next_u64(), 0x6e789e6aa1b965f4ULL);
}

TEST(Rng, UniformMomentsAndRange) {
  Rng rng(derive_seed(7, "test"));
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
}

TEST(Rng, DerivedStreamsDiffer) {
  EXPECT_NE(derive_seed(1, "obstacles"), derive_seed(1, "planner"));
  EXPECT_NE(derive_seed(1, "planner", 0), derive_seed(1, "planner", 1));
  EXPECT_NE(derive_seed(1, "planner"), derive_seed(2, "planner"));
  EXPECT_EQ(derive_seed(1, "planner", 3), derive_seed(1, "planner", 3));
}

TEST(Rng, BelowIsUniformOverSmallRange) {
  Rng rng(derive_seed(3, "below"));
  int counts[5] = {};
  for (int i = 0; i < 50000; ++i) ++counts[rng.below(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace
}  // namespace vomcts
