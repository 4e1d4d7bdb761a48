#include "motid/io/number_format.h"

#include <gtest/gtest.h>

#include <limits>

#include "motid/core/error.h"

namespace motid {
namespace {

TEST(NumberFormat, SignificantDigitsWithoutTrailingZeros) {
  EXPECT_EQ(FormatDigits(63.96063799999999, 4), "63.96");
  EXPECT_EQ(FormatDigits(63.96063799999999, 7), "63.96064");
  EXPECT_EQ(FormatDigits(1234.56, 4), "1235");
  EXPECT_EQ(FormatDigits(9.99996, 4), "10");  // the rounding carries into a new digit
  EXPECT_EQ(FormatDigits(0.000123456, 4), "0.0001235");
  EXPECT_EQ(FormatDigits(0.0000123456, 4), "1.235e-05");
  EXPECT_EQ(FormatDigits(123456789.0, 4), "1.235e+08");
  EXPECT_EQ(FormatDigits(-2.5e-7, 5), "-2.5e-07");
  EXPECT_EQ(FormatDigits(1.0, 4), "1");
  EXPECT_EQ(FormatDigits(-0.0, 4), "0");
  EXPECT_EQ(FormatDigits(-0.00001, 1), "-1e-05");
  EXPECT_EQ(FormatDigits(std::numeric_limits<double>::quiet_NaN(), 4), "NaN");
  EXPECT_EQ(FormatDigits(-std::numeric_limits<double>::infinity(), 4), "-inf");
  EXPECT_EQ(FormatDigits(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_THROW(FormatDigits(1.0, 0), Error);
  EXPECT_THROW(FormatDigits(1.0, 18), Error);
  EXPECT_EQ(FormatQuantity(0.000153, 2, "m"), "0.00015 m");
  EXPECT_EQ(FormatQuantity(24000, 5, ""), "24000");
}

TEST(NumberFormat, TablesAlignWithUnits) {
  MatrixX v(2, 2);
  v << 12345.678, 0.5, 3.0, 1e-9;
  const std::string t = FormatTable("parameter", {"m1", "I1xx"},
                                    {{"value", "kg", 4}, {"condition number", "", 3}}, v);
  EXPECT_EQ(t,
            "parameter  value [kg]  condition number\n"
            "m1          1.235e+04               0.5\n"
            "I1xx                3             1e-09\n");
  EXPECT_THROW(FormatTable("x", {"a"}, {{"v", "", 4}}, MatrixX(2, 1)), Error);
}

}  // namespace
}  // namespace motid
