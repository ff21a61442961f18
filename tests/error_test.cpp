#include <thmc/error.hpp>

#include <gtest/gtest.h>

namespace {

TEST(ErrorMessages, NameTheParameterWithTheShortestRoundTripValue) {
  try {
    thmc::detail::require_in_range("bond.poisson_ratio", 0.6, -1.0, 0.5, "", true);
    FAIL() << "expected thmc::invalid_argument";
  } catch (const thmc::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "thmc: invalid bond.poisson_ratio = 0.6 (must be in (-1, 0.5])");
    EXPECT_EQ(e.parameter(), "bond.poisson_ratio");
    EXPECT_EQ(e.value(), static_cast<long double>(0.6));
  }
  EXPECT_EQ(thmc::detail::shortest_decimal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(thmc::detail::shortest_decimal(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(thmc::detail::shortest_decimal(1e300 * 1e10), "inf");
}

}  // namespace
