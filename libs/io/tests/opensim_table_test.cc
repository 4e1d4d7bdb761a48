#include "motid/io/opensim_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "motid/core/error.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

TimeTable Parse(const std::string& text) {
  std::istringstream in(text);
  return ReadOpenSimTable(in, "mem.mot");
}

TimeTable MakeTable() {
  TimeTable t;
  t.name = "Coordinates";
  t.labels = {"hip_flexion_r", "knee_angle_r", "pelvis_tx"};
  t.in_degrees = true;
  t.time.setLinSpaced(5, 0.4, 0.5);
  t.values.resize(5, 3);
  for (int i = 0; i < 5; ++i) t.values.row(i) << 10.0 + i / 3.0, -45.0 - i * 0.1, 0.6 + i * 1e-3;
  t.values(2, 1) = std::numeric_limits<double>::quiet_NaN();
  t.metadata = {{"version", "1"}, {"DataRate", "60"}};
  return t;
}

TEST(OpenSimTable, ReadsMinimalMot) {
  const TimeTable t = Parse(
      "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\n\nUnits are S.I.\nendheader\n"
      "time\ta\tb\n 0.0\t1.5\t2\n 0.1\tnan\t-3e2\n");
  EXPECT_EQ(t.name, "Coordinates");
  EXPECT_TRUE(t.in_degrees);
  EXPECT_EQ(t.num_rows(), 2);
  EXPECT_EQ(t.num_columns(), 2);
  EXPECT_EQ(t.labels[1], "b");
  EXPECT_EQ(t.time_label, "time");
  EXPECT_DOUBLE_EQ(t.values(1, 1), -300.0);
  EXPECT_TRUE(std::isnan(t.values(1, 0)));
  EXPECT_EQ(t.Metadata("version"), "1");
}

TEST(OpenSimTable, ReadsBlankSeparatedRowsAndStoHeader) {
  const TimeTable t = Parse(
      "DataRate=2000.000000\nDataType=double\nversion=3\nendheader\ntime a b\n0 1 2\n1 3 4\n");
  EXPECT_TRUE(t.name.empty());
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.Metadata("DataRate"), "2000.000000");
  EXPECT_EQ(t.num_rows(), 2);
  EXPECT_DOUBLE_EQ(t.values(1, 1), 4.0);
}

TEST(OpenSimTable, RoundTripsExactly) {
  testing::ScratchDir dir;
  const TimeTable t = MakeTable();
  WriteOpenSimTable(dir / "q.mot", t);
  const TimeTable r = ReadOpenSimTable(dir / "q.mot");
  EXPECT_EQ(r.name, t.name);
  EXPECT_EQ(r.labels, t.labels);
  EXPECT_EQ(r.in_degrees, t.in_degrees);
  EXPECT_EQ(r.metadata, t.metadata);
  EXPECT_EQ(r.time, t.time);
  for (int i = 0; i < t.num_rows(); ++i)
    for (int j = 0; j < t.num_columns(); ++j)
      if (std::isnan(t.values(i, j)))
        EXPECT_TRUE(std::isnan(r.values(i, j)));
      else
        EXPECT_EQ(r.values(i, j), t.values(i, j));
  TimeTable unnamed = t;
  unnamed.name.clear();
  WriteOpenSimTable(dir / "walk.sto", unnamed, {.significant_digits = 6});
  const TimeTable s = ReadOpenSimTable(dir / "walk.sto");
  EXPECT_EQ(s.name, "walk");
  EXPECT_NEAR(s.values(1, 0), t.values(1, 0), 1e-4);
}

TEST(OpenSimTable, ConvertsAngleColumnsOnly) {
  TimeTable t = MakeTable();
  const TimeTable original = t;
  ConvertAngles(&t, AngleUnit::kRadian, {"hip_flexion_r", "knee_angle_r", "knee_angle_r"});
  EXPECT_FALSE(t.in_degrees);
  EXPECT_DOUBLE_EQ(t.values(0, 0), DegToRad(original.values(0, 0)));
  EXPECT_DOUBLE_EQ(t.values(0, 1), DegToRad(original.values(0, 1)));
  EXPECT_EQ(t.values(0, 2), original.values(0, 2));          // translation untouched
  ConvertAngles(&t, AngleUnit::kRadian, {"hip_flexion_r"});  // already radians: no change
  EXPECT_DOUBLE_EQ(t.values(0, 0), DegToRad(original.values(0, 0)));
  ConvertAngles(&t, AngleUnit::kDegree, {"hip_flexion_r", "knee_angle_r"});
  EXPECT_NEAR(t.values(4, 0), original.values(4, 0), 1e-12);
  EXPECT_THROW(ConvertAngles(&t, AngleUnit::kRadian, {"nope"}), Error);
}

TEST(OpenSimTable, ReadsOpenSimIkResultInDegrees) {
  MOTID_SHARED_FILE_OR_SKIP(
      path, "data/mocap/opensim-gait2354-subject01/reference/subject01_walk1_ik.mot");
  const TimeTable t = ReadOpenSimTable(path);
  EXPECT_EQ(t.name, "Coordinates");
  EXPECT_TRUE(t.in_degrees);
  EXPECT_EQ(t.num_rows(), 73);
  EXPECT_EQ(t.num_columns(), 23);
  EXPECT_EQ(t.labels[0], "pelvis_tilt");
  EXPECT_DOUBLE_EQ(t.time[0], 0.4);
  EXPECT_NEAR(t.time[72], 1.6, 1e-8);
  EXPECT_DOUBLE_EQ(t.values(0, t.Find("knee_angle_r")), -54.91982332);
  EXPECT_DOUBLE_EQ(t.values(0, t.Find("pelvis_tx")), 0.60102028);
}

TEST(OpenSimTable, ReadsOpenSimStaticPoseInRadians) {
  MOTID_SHARED_FILE_OR_SKIP(
      path, "data/mocap/opensim-gait2354-subject01/reference/subject01_static_output.mot");
  const TimeTable t = ReadOpenSimTable(path);
  EXPECT_EQ(t.name, "static pose");
  EXPECT_FALSE(t.in_degrees);
  EXPECT_EQ(t.num_rows(), 1);
  EXPECT_EQ(t.num_columns(), 301);
  EXPECT_EQ(t.labels[0], "R.ASIS_tx");
  EXPECT_DOUBLE_EQ(t.values(0, 0), 0.60623401);
}

TEST(OpenSimTable, ReadsOpenSimAnalogSto) {
  MOTID_SHARED_FILE_OR_SKIP(path, "data/mocap/opensim-c3d-walking5/std_walking5_analog.sto");
  const TimeTable t = ReadOpenSimTable(path);
  EXPECT_EQ(t.num_rows(), 10);
  EXPECT_EQ(t.num_columns(), 12);
  EXPECT_EQ(t.Metadata("DataRate"), "2000.000000");
  EXPECT_EQ(t.Metadata("version"), "3");
  EXPECT_DOUBLE_EQ(t.values(0, 0), 1.24560809135437);
  EXPECT_DOUBLE_EQ(t.time[9], 4.4115);
}

TEST(OpenSimTable, RejectsBadFilesNamingLineAndField) {
  struct Case {
    std::string what, text;
    std::vector<std::string> expected;
  };
  const std::string head = "n\nversion=1\nnRows=2\nnColumns=3\ninDegrees=no\nendheader\n";
  const std::vector<Case> cases = {
      {"empty", "", {"mem.mot", "endheader"}},
      {"no endheader", "n\nnRows=1\ntime\ta\n0\t1\n", {"mem.mot:4:", "endheader"}},
      {"no labels", head, {"mem.mot", "labels"}},
      {"bad inDegrees", "inDegrees=maybe\nendheader\ntime\n", {"mem.mot:1:", "inDegrees", "maybe"}},
      {"bad nRows", "nRows=many\nendheader\ntime\n", {"mem.mot:1:", "nRows", "many"}},
      {"negative nColumns", "nColumns=-1\nendheader\ntime\n", {"mem.mot:1:", "nColumns"}},
      {"nColumns mismatch",
       head.substr(0, head.size() - 10) + "endheader\ntime\ta\n0\t1\n0\t1\n",
       {"mem.mot:4:", "nColumns", "3 columns", "2 labels"}},
      {"nRows mismatch", head + "time\ta\tb\n0\t1\t2\n", {"mem.mot:3:", "nRows", "1"}},
      {"absurd nRows",
       "nRows=1000000000000\nendheader\ntime\ta\n0\t1\n",
       {"mem.mot:1:", "nRows", "1000000000000"}},
      {"too many rows", head + "time\ta\tb\n0\t1\t2\n1\t1\t2\n2\t1\t2\n", {"mem.mot:10:", "nRows"}},
      {"non-numeric", head + "time\ta\tb\n0\t1\tx\n1\t1\t2\n", {"mem.mot:8:", "b", "'x'"}},
      {"infinite", head + "time\ta\tb\n0\tinf\t2\n1\t1\t2\n", {"mem.mot:8:", "a"}},
      {"NaN time", head + "time\ta\tb\nnan\t1\t2\n1\t1\t2\n", {"mem.mot:8:", "time"}},
      {"short row", head + "time\ta\tb\n0\t1\n1\t1\t2\n", {"mem.mot:8:", "row", "2 cells"}},
      {"duplicate label", "endheader\ntime\ta\ta\n", {"mem.mot:2:", "a", "twice"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse(c.text); }, c.expected));
  }
}

TEST(OpenSimTable, WriterRejectsUnwritableTables) {
  std::ostringstream out;
  TimeTable t = MakeTable();
  t.labels[0] = "a\tb";
  EXPECT_THROW(WriteOpenSimTable(out, t, "x"), Error);
  t = MakeTable();
  t.values(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(WriteOpenSimTable(out, t, "x"), Error);
  t = MakeTable();
  t.name = "endheader";
  EXPECT_THROW(WriteOpenSimTable(out, t, "x"), Error);
  t = MakeTable();
  t.time.resize(2);
  EXPECT_THROW(WriteOpenSimTable(out, t, "x"), Error);
}

TEST(OpenSimTable, EveryTruncationAndByteFlipEndsCleanly) {
  std::ostringstream out;
  WriteOpenSimTable(out, MakeTable(), "x");
  const std::string text = out.str();
  for (std::size_t n = 0; n < text.size(); ++n)
    ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(text.substr(0, n)); })) << n;
  std::string flipped = text;
  for (std::size_t i = 0; i < text.size(); ++i) {
    flipped[i] = static_cast<char>(flipped[i] ^ 0x21);
    ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(flipped); })) << i;
    flipped[i] = text[i];
  }
}

TEST(OpenSimTable, AngleUnitIsYesNoOrUnknownWithTheReason) {
  const std::string rows = "endheader\ntime\tknee\n0\t90\n";
  {
    const TimeTable t = Parse("Coordinates\nnRows=1\n\nAngles are in degrees.\n" + rows);
    EXPECT_EQ(t.in_degrees.state, InDegrees::State::kYes);
    EXPECT_NE(t.in_degrees.reason.find("mem.mot:4: header text 'Angles are in degrees.'"),
              std::string::npos)
        << t.in_degrees.reason;
  }
  {
    const TimeTable t = Parse("Coordinates\nAngles are in radians\n" + rows);
    EXPECT_EQ(t.in_degrees.state, InDegrees::State::kNo);
  }
  {
    const TimeTable t = Parse("Coordinates\ninDegrees=no\n" + rows);
    EXPECT_EQ(t.in_degrees.state, InDegrees::State::kNo);
    EXPECT_NE(t.in_degrees.reason.find("mem.mot:2: inDegrees=no"), std::string::npos);
  }
  {
    TimeTable t = Parse("Coordinates\nnRows=1\n" + rows);
    EXPECT_EQ(t.in_degrees.state, InDegrees::State::kUnknown);
    EXPECT_FALSE(t.in_degrees);
    EXPECT_NE(t.in_degrees.reason.find("no inDegrees line"), std::string::npos);
    // Converting needs the unit; so does writing a claim about it.
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { ConvertAngles(&t, AngleUnit::kRadian, {"knee"}); },
                                         {"ConvertAngles", "not known", "mem.mot"}));
    std::ostringstream out;
    WriteOpenSimTable(out, t, "t");
    EXPECT_EQ(out.str().find("inDegrees"), std::string::npos) << out.str();
    std::istringstream in(out.str());
    EXPECT_EQ(ReadOpenSimTable(in, "back").in_degrees.state, InDegrees::State::kUnknown);
  }
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { Parse("Coordinates\ninDegrees=yes\nAngles are in radians.\n" + rows); },
      {"mem.mot:3:", "inDegrees", "radians", "mem.mot:2: inDegrees=yes"}));
}

TEST(OpenSimTable, OpenSimIkResultWithoutInDegreesLineIsInDegrees) {
  MOTID_SHARED_FILE_OR_SKIP(path, "data/mocap/opensim-core-id-tests/subject01_walk1_ik.mot");
  TimeTable t = ReadOpenSimTable(path);
  ASSERT_EQ(t.in_degrees.state, InDegrees::State::kYes) << t.in_degrees.reason;
  const double knee = t.values(0, t.Find("knee_angle_r"));
  ConvertAngles(&t, AngleUnit::kRadian, {"knee_angle_r"});
  EXPECT_DOUBLE_EQ(t.values(0, t.Find("knee_angle_r")), knee * M_PI / 180.0);
  std::ostringstream out;
  WriteOpenSimTable(out, t, "ik");
  EXPECT_NE(out.str().find("inDegrees=no"), std::string::npos);
}

TEST(OpenSimTable, TimeRunningBackwardsIsRejected) {
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { Parse("x\nendheader\ntime\ta\n0\t1\n0.2\t1\n0.1\t1\n"); },
      {"mem.mot:6:", "time", "runs backwards", "0.1 after 0.2 on line 5"}));
  // Equal times are kept (repeated samples).
  EXPECT_EQ(Parse("x\nendheader\ntime\ta\n0\t1\n0\t2\n").num_rows(), 2);
}

}  // namespace
}  // namespace motid
