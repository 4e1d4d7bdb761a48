#include "motid/core/json_writer.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

namespace motid {
namespace {

TEST(JsonWriter, NestsObjectsAndArraysOneMemberPerLine) {
  std::ostringstream s;
  JsonWriter json(&s);
  json.BeginObject();
  json.Member("name", "a \"quoted\"\nline");
  json.Member("count", 3);
  json.Key("list");
  json.BeginArray();
  json.Bool(true);
  json.Null();
  json.EndArray();
  json.EndObject();
  EXPECT_EQ(s.str(),
            "{\n  \"name\": \"a \\\"quoted\\\"\\nline\",\n  \"count\": 3,\n  \"list\": [\n"
            "    true,\n    null\n  ]\n}\n");  // a document ends with a newline
}

TEST(JsonWriter, NumbersAreShortestRoundTripAndNonFiniteIsNull) {
  std::ostringstream s;
  JsonWriter json(&s);
  Eigen::VectorXd v(4);
  v << 0.1, 1.0 / 3.0, std::numeric_limits<double>::quiet_NaN(), -1e-300;
  json.NumberArray(v);
  EXPECT_EQ(s.str(), "[0.1, 0.3333333333333333, null, -1e-300]");
  // The text reads back to the same double.
  EXPECT_EQ(std::stod("0.3333333333333333"), 1.0 / 3.0);
}

TEST(JsonWriter, MatrixStaysOnOneLine) {
  std::ostringstream s;
  JsonWriter json(&s);
  Eigen::MatrixXd m(2, 2);
  m << 1, 2, 3, std::numeric_limits<double>::infinity();
  json.Matrix(m);
  EXPECT_EQ(s.str(), "[[1, 2], [3, null]]");
}

}  // namespace
}  // namespace motid
