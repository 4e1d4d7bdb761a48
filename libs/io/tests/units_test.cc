#include "motid/io/units.h"

#include <gtest/gtest.h>

namespace motid {
namespace {

TEST(Units, ParsesLengthNames) {
  EXPECT_EQ(ParseLengthUnit("mm"), LengthUnit::kMillimetre);
  EXPECT_EQ(ParseLengthUnit(" MM "), LengthUnit::kMillimetre);
  EXPECT_EQ(ParseLengthUnit("m"), LengthUnit::kMetre);
  EXPECT_EQ(ParseLengthUnit("meters"), LengthUnit::kMetre);
  EXPECT_EQ(ParseLengthUnit("cm"), LengthUnit::kCentimetre);
  EXPECT_EQ(ParseLengthUnit("millimetres"), LengthUnit::kMillimetre);
  EXPECT_FALSE(ParseLengthUnit("in").has_value());
  EXPECT_FALSE(ParseLengthUnit("").has_value());
  for (LengthUnit u : {LengthUnit::kMetre, LengthUnit::kCentimetre, LengthUnit::kMillimetre})
    EXPECT_EQ(ParseLengthUnit(ToString(u)), u);
}

TEST(Units, LengthScales) {
  EXPECT_DOUBLE_EQ(MetresPer(LengthUnit::kMillimetre), 0.001);
  EXPECT_DOUBLE_EQ(LengthScale(LengthUnit::kMillimetre, LengthUnit::kMetre), 0.001);
  EXPECT_DOUBLE_EQ(LengthScale(LengthUnit::kMetre, LengthUnit::kMillimetre), 1000.0);
  EXPECT_DOUBLE_EQ(LengthScale(LengthUnit::kCentimetre, LengthUnit::kMillimetre), 10.0);
  EXPECT_DOUBLE_EQ(LengthScale(LengthUnit::kMillimetre, LengthUnit::kCentimetre), 0.1);
  EXPECT_EQ(LengthScale(LengthUnit::kCentimetre, LengthUnit::kCentimetre), 1.0);
}

TEST(Units, AngleScales) {
  EXPECT_DOUBLE_EQ(DegToRad(180.0), kPi);
  EXPECT_DOUBLE_EQ(RadToDeg(kPi / 2), 90.0);
  EXPECT_DOUBLE_EQ(AngleScale(AngleUnit::kDegree, AngleUnit::kRadian) * 90.0, kPi / 2);
  EXPECT_DOUBLE_EQ(AngleScale(AngleUnit::kRadian, AngleUnit::kDegree), kRadToDeg);
  EXPECT_EQ(AngleScale(AngleUnit::kRadian, AngleUnit::kRadian), 1.0);
  EXPECT_EQ(ToString(AngleUnit::kDegree), "deg");
}

}  // namespace
}  // namespace motid
