// Numbers in messages (core/error.hpp): one function, format_number, writes
// every number for people: the shortest text that reads back exactly, in
// plain decimals where those are short.
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "core/rng.hpp"

namespace vomcts {
namespace {

TEST(FormatNumber, ReadsNaturally) {
  const std::pair<double, const char*> cases[] = {
      {0.2, "0.2"},           {1.2, "1.2"},
      {0.0001, "0.0001"},     {1e6, "1000000"},
      {100000, "100000"},     {1e-7, "0.0000001"},
      {-2.5e-5, "-0.000025"}, {1e11, "100000000000"},
      {1.5e-10, "1.5e-10"},   {1e12, "1e+12"},
      {1e20, "1e+20"},        {0.1 + 0.2, "0.30000000000000004"},
      {0.0, "0"},             {-0.0, "-0"},
      {10.0, "10"},           {1234567.0, "1234567"},
      {std::numeric_limits<double>::infinity(), "inf"},
  };
  for (const auto& [v, text] : cases) EXPECT_EQ(format_real(v), text) << v;
  EXPECT_EQ(format_number(0.1f), "0.1");  // a float in its own shortest form
  EXPECT_EQ(format_number(1e6f), "1000000");
}

TEST(FormatNumber, MessagesUseIt) {
  EXPECT_EQ(detail::concat("gamma ", 1.2, " not in [", 0.0001, ", ", 1e6, "]"), "gamma 1.2 not in [0.0001, 1000000]");
  EXPECT_EQ(detail::concat(0.1f, " ", 2.5e-12), "0.1 2.5e-12");
  try {
    VOMCTS_CHECK(false, "x is ", 1e-4);
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "x is 0.0001");
  }
}

TEST(FormatNumber, EveryTextReadsBackAsTheSameValue) {
  Rng rng(20261215);
  for (int k = 0; k < 200000; ++k) {
    // Raw bits cover every exponent; decimals near the switch-over too.
    const double v = k % 2 ? std::bit_cast<double>(rng.next_u64())
                           : std::ldexp(rng.uniform(-1.0, 1.0), static_cast<int>(rng.below(80)) - 40);
    if (!std::isfinite(v)) continue;
    const std::string text = format_real(v);
    double back = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), back);
    ASSERT_TRUE(ec == std::errc() && end == text.data() + text.size()) << text;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(v)) << text;
    char shortest[64];
    const auto s = std::to_chars(shortest, shortest + sizeof shortest, v);
    const auto shortest_size = static_cast<std::size_t>(s.ptr - shortest);
    // Never longer than the shortest form, unless written out within the decimal budget.
    ASSERT_TRUE(text.size() == shortest_size || text.size() <= kDecimalNumberChars) << text;
  }
}

}  // namespace
}  // namespace vomcts
