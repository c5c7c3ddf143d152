#include "core/params.hpp"

#include <gtest/gtest.h>

namespace vomcts {
namespace {

// A default's text is part of every sweep config and record header: a change
// in how numbers are shown to people must not change it (old sweeps would no
// longer resume). 0.000000001 is how format_number shows 1e-09.
TEST(Params, RealDefaultsKeepTheirShortestRoundTripText) {
  const Params p({ParamSpec::real("tolerance", 1e-9, 0, 1, "relative"),
                  ParamSpec::real("big", 1e6, 0, 1e9, "m"), ParamSpec::real("c", 0.1, 0, 10, "-")});
  EXPECT_EQ(p.values().at("tolerance"), "1e-09");
  EXPECT_EQ(p.values().at("big"), "1e+06");
  EXPECT_EQ(p.values().at("c"), "0.1");
  EXPECT_EQ(format_real(1e-9), "0.000000001");  // the display form differs, on purpose
}

TEST(Params, SetKeepsTheTextAsGivenAndRefusesBadValues) {
  Params p({ParamSpec::real("c", 0.5, 0, 10, "-"), ParamSpec::integer("n", 3, 1, 9, "-")});
  p.set("c", "2.50");
  EXPECT_EQ(p.values().at("c"), "2.50");
  EXPECT_DOUBLE_EQ(p.real("c"), 2.5);
  EXPECT_THROW(p.set("c", "11"), Error);
  EXPECT_THROW(p.set("n", "1.5"), Error);
  EXPECT_THROW(p.set("nosuch", "1"), Error);
}

}  // namespace
}  // namespace vomcts
