// RoundToStored: the values a timeseries.h5 with fewer significand bits holds.
#include "src/base/stored_rounding.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace rebdyn {
namespace {

TEST(StoredRounding, KeepsExactlyTheGivenBitsAndRoundsToNearestTiesAway) {
  // 1 + 2^-14 + 2^-15 with 14 bits: the dropped 2^-15 is a tie, rounded up (away from zero).
  EXPECT_EQ(RoundToStored(1.0 + std::ldexp(1.0, -14) + std::ldexp(1.0, -15), 14),
            1.0 + std::ldexp(1.0, -13));
  EXPECT_EQ(RoundToStored(-(1.0 + std::ldexp(1.0, -15)), 14), -(1.0 + std::ldexp(1.0, -14)));
  // Below the tie: down.
  EXPECT_EQ(RoundToStored(1.0 + std::ldexp(1.0, -16), 14), 1.0);
  // A carry into the exponent: 2 - 2^-20 with 14 bits is 2.
  EXPECT_EQ(RoundToStored(2.0 - std::ldexp(1.0, -20), 14), 2.0);
  // 23 bits is float32 as is; 52 is the double itself; 30 bits of a double.
  EXPECT_EQ(RoundToStored(0.1, 23), static_cast<double>(0.1F));
  EXPECT_EQ(RoundToStored(0.1, 52), 0.1);
  const auto low = std::bit_cast<std::uint64_t>(RoundToStored(0.1, 30)) & ((1ULL << 22) - 1);
  EXPECT_EQ(low, 0U);
  EXPECT_NEAR(RoundToStored(0.1, 30), 0.1, 0.1 * std::ldexp(1.0, -31));
}

TEST(StoredRounding, ErrorBoundIdempotenceMonotonicityAndSign) {
  std::mt19937_64 random(20261221);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int bits : {2, 10, 14, 17, 23, 24, 40, 51}) {
    // float32 storage adds the float conversion's 2^-24 to the bound.
    const double bound = std::ldexp(1.0, -(bits + 1)) + (bits <= 23 ? std::ldexp(1.0, -24) : 0.0);
    double previous_value = 0.0, previous_rounded = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double v = std::ldexp(mantissa(random), exponent(random));
      const double r = RoundToStored(v, bits);
      ASSERT_LE(std::fabs(r - v), bound * std::fabs(v)) << v << " bits " << bits;
      ASSERT_EQ(RoundToStored(r, bits), r) << v << " bits " << bits;
      ASSERT_EQ(RoundToStored(-v, bits), -r);
      if (std::fabs(v) >= std::fabs(previous_value)) {
        ASSERT_GE(std::fabs(r), std::fabs(previous_rounded)) << v << " bits " << bits;
      } else {
        ASSERT_LE(std::fabs(r), std::fabs(previous_rounded)) << v << " bits " << bits;
      }
      previous_value = v;
      previous_rounded = r;
    }
  }
}

TEST(StoredRounding, NonFiniteValuesPassAndFloatOverflowIsInfinite) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isnan(RoundToStored(std::numeric_limits<double>::quiet_NaN(), 14)));
  EXPECT_EQ(RoundToStored(inf, 14), inf);
  EXPECT_EQ(RoundToStored(-inf, 40), -inf);
  EXPECT_EQ(RoundToStored(1e300, 14), inf);  // beyond float32's range
  EXPECT_EQ(RoundToStored(0.0, 14), 0.0);
}

}  // namespace
}  // namespace rebdyn
