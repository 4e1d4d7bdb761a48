// Tick values and labels at round numbers (src/ticks.h).
#include "ticks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motid::internal {
namespace {

TEST(Ticks, NiceStepsAreOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(NiceStep(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(NiceStep(10.0, 4), 2.5);
  EXPECT_DOUBLE_EQ(NiceStep(7.0, 6), 2.0);
  EXPECT_DOUBLE_EQ(NiceStep(0.003, 3), 0.001);
  EXPECT_DOUBLE_EQ(NiceStep(900.0, 2), 500.0);
}

TEST(Ticks, LinearTicksAreMultiplesOfTheStepInsideTheRange) {
  const AxisTicks t = LinearTicks(-0.06, 1.06, 7);
  ASSERT_EQ(t.major.size(), 6u);
  const char* labels[] = {"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(t.major[k].value, 0.2 * k, 1e-12);
    EXPECT_EQ(t.major[k].mantissa, labels[k]);
    EXPECT_TRUE(t.major[k].exponent.empty());
  }
  const AxisTicks s = LinearTicks(-3.2, 2.9, 8);
  EXPECT_EQ(s.major.front().mantissa, "-3");
  EXPECT_EQ(s.major.back().mantissa, "2");
  // Step 2 would leave only 0 inside [-1.68, 1.68].
  EXPECT_EQ(LinearTicks(-1.68, 1.68, 3).major.size(), 3u);
}

TEST(Ticks, LabelsUseTheDecimalsOfTheStepAndNeverNegativeZero) {
  EXPECT_EQ(FormatTickValue(-1e-17, 0.5), "0.0");
  EXPECT_EQ(FormatTickValue(0.0, 1e-5), "0");
  EXPECT_EQ(FormatTickValue(0.25, 0.05), "0.25");
  EXPECT_EQ(FormatTickValue(1.5, 0.25), "1.50");
  EXPECT_EQ(FormatTickValue(120.0, 20.0), "120");
  EXPECT_EQ(FormatTickValue(2.5e6, 5e5), "2.5e6");
  EXPECT_EQ(FormatTickValue(-3e-5, 1e-5), "-3e-5");
}

TEST(Ticks, LogTicksAreDecadesWithMinorTicks) {
  const AxisTicks t = LogTicks(4.5e-4, 2.5e2, 10);
  ASSERT_EQ(t.major.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(std::log10(t.major[k].value), k - 3, 1e-12);
    EXPECT_EQ(t.major[k].mantissa, "10");
    EXPECT_EQ(t.major[k].exponent, std::to_string(k - 3));
  }
  EXPECT_NEAR(t.minor.front(), 5e-4, 1e-15);
  EXPECT_NEAR(t.minor.back(), 2e2, 1e-10);
}

TEST(Ticks, ManyDecadesAreThinnedToEveryKth) {
  const AxisTicks t = LogTicks(1e-12, 1e3, 6);
  ASSERT_EQ(t.major.size(), 6u);
  EXPECT_EQ(t.major.front().exponent, "-12");
  EXPECT_EQ(t.major[1].exponent, "-9");
  EXPECT_TRUE(t.minor.empty());
}

TEST(Ticks, NarrowLogRangesUseOneTwoFiveOrLinearTicks) {
  const AxisTicks a = LogTicks(3.0, 40.0, 8);
  ASSERT_EQ(a.major.size(), 3u);
  EXPECT_EQ(a.major[0].mantissa, "5");
  EXPECT_EQ(a.major[1].mantissa, "10");
  EXPECT_EQ(a.major[2].mantissa, "20");
  const AxisTicks c = LogTicks(1.0, 60.0, 8);  // 1 2 5 10 20 50
  ASSERT_EQ(c.major.size(), 6u);
  EXPECT_EQ(c.major[4].mantissa, "20");
  EXPECT_EQ(LogTicks(1.0, 60.0, 4).major.size(), 2u);  // too many: decades 10^0, 10^1
  const AxisTicks b = LogTicks(3.0, 8.0, 8);
  ASSERT_GE(b.major.size(), 2u);
  for (const Tick& tick : b.major) {
    EXPECT_GE(tick.value, 3.0);
    EXPECT_LE(tick.value, 8.0);
  }
}

}  // namespace
}  // namespace motid::internal
