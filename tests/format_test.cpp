// Numbers for people: a fixed count of significant digits or of decimals, as printf's %g
// and %f write them (the expected texts are printf's rules worked by hand).
#include <gtest/gtest.h>

#include <cmath>

#include "support/format.h"

namespace solverlab {
namespace {

// One rounding for orders everywhere (a legend cut 4.0196 to "4.01"
// while the summary showed "4.02").
TEST(Format, OrdersAreRoundedToTwoDecimals) {
  EXPECT_EQ(format_order(4.0196), "4.02");
  EXPECT_EQ(format_order(1.9996), "2.00");
  EXPECT_EQ(format_order(3.7502), "3.75");
  EXPECT_EQ(format_order(0.994), "0.99");
}

TEST(Format, SignificantDigitsFollowPercentG) {
  EXPECT_EQ(format_significant(2 * std::sqrt(2.0), 4), "2.828");
  EXPECT_EQ(format_significant(1.23456e-5, 3), "1.23e-05");  // exponent below -4: scientific
  EXPECT_EQ(format_significant(123456, 3), "1.23e+05");      // exponent >= digits: scientific
  EXPECT_EQ(format_significant(2, 4), "2");                  // trailing zeros dropped
  EXPECT_EQ(format_significant(0.000123, 2), "0.00012");
}

TEST(Format, FixedDecimalsFollowPercentF) {
  EXPECT_EQ(format_fixed(1.5, 2), "1.50");
  EXPECT_EQ(format_fixed(12.75, 1), "12.8");  // 12.75 is exact in binary: round half to even
  EXPECT_EQ(format_fixed(1234.4, 0), "1234");
}

// The expected texts are the numbers rounded by hand to 3 significant digits (%.3g).
TEST(Format, RoundNumbersInTextRoundsOnlyLongDecimals) {
  EXPECT_EQ(round_numbers_in("fitted order=1.0057952534280628; error ratio=10.26894841294451", 3),
            "fitted order=1.01; error ratio=10.3");
  EXPECT_EQ(round_numbers_in("dt=0.016666666666666666, e=0.8", 3), "dt=0.0167, e=0.8");
  EXPECT_EQ(round_numbers_in("impact time error / t0=1.0327115305072179e-14", 3),
            "impact time error / t0=1.03e-14");
  EXPECT_EQ(round_numbers_in("change=-0.6666666519316323.", 3), "change=-0.667.");  // sentence end
  EXPECT_EQ(round_numbers_in("10000 steps, threshold 1e-04, k=1.5", 3), "10000 steps, threshold 1e-04, k=1.5");
  EXPECT_EQ(round_numbers_in("rk4 and mclachlan4.25, Boost 1.74.0, 0x1p3", 3),
            "rk4 and mclachlan4.25, Boost 1.74.0, 0x1p3");  // names, versions, hex untouched
  EXPECT_EQ(round_numbers_in("2.71828", 6), "2.71828");
  EXPECT_EQ(round_numbers_in("2.718281", 6), "2.71828");
}

}  // namespace
}  // namespace solverlab
