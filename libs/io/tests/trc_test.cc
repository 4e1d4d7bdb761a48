#include "motid/io/trc.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "motid/core/error.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MarkerTrajectories MakeMarkers() {
  MarkerTrajectories m;
  m.labels = {"R.ASIS", "L ASIS", "Sacral"};
  m.rate = 100.0;
  const int f = 4;
  m.time.resize(f);
  m.frame_numbers.resize(f);
  m.positions.resize(f, 9);
  for (int i = 0; i < f; ++i) {
    m.time[i] = i / 100.0;
    m.frame_numbers[i] = 11 + i;
    for (int c = 0; c < 9; ++c) m.positions(i, c) = 0.1 * c - 0.3 + 0.001234567 * i;
  }
  m.positions.row(1).segment<3>(3).setConstant(kNaN);
  m.positions.row(3).segment<3>(6).setConstant(kNaN);
  return m;
}

// A minimal valid file with the header fields given; rows follow.
std::string Header(const std::string& values, const std::string& labels = "A\t\t\tB\t\t") {
  return "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame"
         "\tOrigNumFrames\n" +
         values + "\nFrame#\tTime\t" + labels + "\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n";
}

const std::string kGoodRows =
    "1\t0.00\t1\t2\t3\t4\t5\t6\n"
    "2\t0.01\t\t\t\tNaN\tnan\tNaN\n";

MarkerTrajectories Parse(const std::string& text, TrcHeader* header = nullptr) {
  std::istringstream in(text);
  return ReadTrc(in, "mem.trc", header);
}

TEST(Trc, ReadsMinimalFile) {
  TrcHeader h;
  const MarkerTrajectories m = Parse(Header("100\t120\t2\t2\tmm\t100\t1\t2") + kGoodRows, &h);
  EXPECT_EQ(m.num_frames(), 2);
  EXPECT_EQ(m.num_markers(), 2);
  EXPECT_EQ(m.labels[1], "B");
  EXPECT_EQ(m.source_units, LengthUnit::kMillimetre);
  EXPECT_DOUBLE_EQ(m.rate, 100.0);
  EXPECT_DOUBLE_EQ(h.camera_rate, 120.0);
  EXPECT_EQ(h.file_name, "t.trc");
  EXPECT_DOUBLE_EQ(m.Position(0, 1).z(), 0.006);
  EXPECT_TRUE(m.IsMissing(1, 0));  // empty cells
  EXPECT_TRUE(m.IsMissing(1, 1));  // NaN cells
  EXPECT_FALSE(m.IsMissing(0, 0));
  EXPECT_EQ(m.CountMissing(), 2);
  EXPECT_EQ(m.frame_numbers[1], 2);
  EXPECT_DOUBLE_EQ(m.time[1], 0.01);
  const MissingMask mask = m.Missing();
  EXPECT_EQ(mask.count(), 2);
}

TEST(Trc, OptionalHeaderFieldsDefault) {
  const std::string text =
      "PathFileType\t4\t(X/Y/Z)\n"
      "NumMarkers\tUnits\tNumFrames\tDataRate\n"
      "1\tm\t1\t50\n"
      "Frame#\tTime\tP\n\t\tX1\tY1\tZ1\n"
      "7\t0.5\t1\t2\t3\t\t\n";  // trailing empty cells are ignored
  TrcHeader h;
  const MarkerTrajectories m = Parse(text, &h);
  EXPECT_EQ(m.source_units, LengthUnit::kMetre);
  EXPECT_DOUBLE_EQ(m.Position(0, 0).y(), 2.0);
  EXPECT_DOUBLE_EQ(h.camera_rate, 50.0);
  EXPECT_EQ(h.orig_num_frames, 1);
}

TEST(Trc, RoundTripsInEachUnit) {
  testing::ScratchDir dir;
  const MarkerTrajectories m = MakeMarkers();
  for (LengthUnit u : {LengthUnit::kMillimetre, LengthUnit::kMetre, LengthUnit::kCentimetre}) {
    for (bool empty : {false, true}) {
      const auto path = dir / "out.trc";
      WriteTrc(path, m, {.units = u, .missing_as_empty = empty});
      TrcHeader h;
      const MarkerTrajectories r = ReadTrc(path, &h);
      EXPECT_EQ(r.source_units, u);
      EXPECT_EQ(h.units, ToString(u));
      EXPECT_EQ(h.file_name, "out.trc");
      EXPECT_EQ(r.labels, m.labels);
      EXPECT_EQ(r.frame_numbers, m.frame_numbers);
      EXPECT_EQ(h.orig_data_start_frame, 11);
      ASSERT_EQ(r.positions.rows(), m.positions.rows());
      EXPECT_TRUE((r.Missing() == m.Missing()).all());
      for (int i = 0; i < m.num_frames(); ++i)
        for (int c = 0; c < 9; ++c)
          if (!std::isnan(m.positions(i, c))) {
            EXPECT_NEAR(r.positions(i, c), m.positions(i, c), 1e-12);
          }
      EXPECT_TRUE(r.time.isApprox(m.time));
    }
  }
}

TEST(Trc, WriterRejectsBadInput) {
  MarkerTrajectories m = MakeMarkers();
  std::ostringstream out;
  m.labels[0] = "has\ttab";
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { WriteTrc(out, m, "x"); }, {"has\ttab"}));
  m = MakeMarkers();
  m.positions(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { WriteTrc(out, m, "x"); }, {"infinite"}));
  m = MakeMarkers();
  m.labels.pop_back();
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { WriteTrc(out, m, "x"); }, {"columns"}));
}

TEST(Trc, ReadsOpenSimStaticTrial) {
  MOTID_SHARED_FILE_OR_SKIP(path, "data/mocap/opensim-gait2354-subject01/subject01_static.trc");
  TrcHeader h;
  const MarkerTrajectories m = ReadTrc(path, &h);
  EXPECT_EQ(m.num_frames(), 300);
  EXPECT_EQ(m.num_markers(), 49);
  EXPECT_DOUBLE_EQ(m.rate, 60.0);
  EXPECT_EQ(m.source_units, LengthUnit::kMillimetre);
  EXPECT_EQ(h.orig_num_frames, 300);
  EXPECT_EQ(m.labels.front(), "R.ASIS");
  EXPECT_EQ(m.labels.back(), "Top.Head");
  EXPECT_EQ(m.CountMissing(), 0);
  EXPECT_NEAR(m.Position(0, 0).x(), 0.60866431, 1e-12);
  EXPECT_NEAR(m.Position(0, 0).y(), 1.07271313, 1e-12);
  EXPECT_NEAR(m.time[1], 0.017, 1e-12);
  EXPECT_NEAR(m.time[299], 4.983, 1e-9);
}

TEST(Trc, ReadsOpenSimWalkingTrial) {
  MOTID_SHARED_FILE_OR_SKIP(path, "data/mocap/opensim-gait2354-subject01/subject01_walk1.trc");
  const MarkerTrajectories m = ReadTrc(path);
  EXPECT_EQ(m.num_frames(), 151);
  EXPECT_EQ(m.num_markers(), 41);
  EXPECT_EQ(m.CountMissing(), 0);
  EXPECT_NEAR(m.time[150], 2.5, 1e-9);
  EXPECT_EQ(m.Find("R.Knee.Lat"), -1);  // anatomical markers only in the static trial
  EXPECT_GE(m.Find("L.Toe.Tip"), 0);
  EXPECT_NEAR(m.Position(0, 0).x(), 0.61724762, 1e-12);
}

TEST(Trc, ReadsMokkaExportWithNaN) {
  MOTID_SHARED_FILE_OR_SKIP(path, "data/mocap/opensim-c3d-walking5/std_walking5_markers.trc");
  const MarkerTrajectories m = ReadTrc(path);
  EXPECT_EQ(m.num_frames(), 112);
  EXPECT_EQ(m.num_markers(), 40);
  EXPECT_EQ(m.labels[0], "LTH3");
  EXPECT_TRUE(m.IsMissing(0, 0));
  EXPECT_GT(m.CountMissing(), 0);
  EXPECT_NEAR(m.time[111], 4.408, 1e-12);
}

std::string WithoutFrameColumn(std::string text) {
  return text.replace(text.find("Frame#"), 6, "Frames");
}

struct BadCase {
  std::string what;
  std::string text;
  std::vector<std::string> expected;
};

TEST(Trc, RejectsBadFilesNamingLineAndField) {
  const std::string good_values = "100\t100\t2\t2\tmm\t100\t1\t2";
  const std::vector<BadCase> cases = {
      {"empty file", "", {"mem.trc:1:", "PathFileType"}},
      {"not a TRC", "hello\n", {"mem.trc:1:", "PathFileType"}},
      {"no header values", "PathFileType\t4\nDataRate\tNumFrames\n", {"mem.trc:3:", "values"}},
      {"count of values", Header("100\t100\t2") + kGoodRows, {"mem.trc:3:", "header"}},
      {"bad rate",
       Header("fast\t100\t2\t2\tmm\t100\t1\t2") + kGoodRows,
       {"mem.trc:3:", "DataRate", "fast"}},
      {"negative rate",
       Header("-5\t100\t2\t2\tmm\t100\t1\t2") + kGoodRows,
       {"mem.trc:3:", "DataRate"}},
      {"bad count",
       Header("100\t100\t2.5\t2\tmm\t100\t1\t2") + kGoodRows,
       {"mem.trc:3:", "NumFrames"}},
      {"unknown units",
       Header("100\t100\t2\t2\tinch\t100\t1\t2") + kGoodRows,
       {"mem.trc:3:", "Units", "inch"}},
      {"missing field",
       "PathFileType\t4\nDataRate\tNumFrames\tNumMarkers\n1\t1\t1\nFrame#\tTime\tA\n\n",
       {"mem.trc:2:", "Units", "missing"}},
      {"duplicate field",
       "PathFileType\t4\nDataRate\tDataRate\n1\t2\n",
       {"mem.trc:2:", "DataRate", "twice"}},
      {"absurd NumFrames",
       Header("100\t100\t1000000000000\t2\tmm\t100\t1\t2") + kGoodRows,
       {"mem.trc:3:", "NumFrames", "1000000000000", "2 data rows"}},
      {"too many rows",
       Header("100\t100\t1\t2\tmm\t100\t1\t1") + kGoodRows,
       {"mem.trc:8:", "NumFrames"}},
      {"NumMarkers mismatch",
       Header("100\t100\t2\t3\tmm\t100\t1\t2") + kGoodRows,
       {"mem.trc:4:", "NumMarkers", "3 markers", "2 labels"}},
      {"labels line",
       WithoutFrameColumn(Header(good_values)) + kGoodRows,
       {"mem.trc:4:", "Frame#"}},
      {"non-numeric cell",
       Header(good_values) + "1\t0\t1\t2\t3\t4\tfive\t6\n2\t1\t1\t2\t3\t4\t5\t6\n",
       {"mem.trc:7:", "B.Y", "five"}},
      {"infinite cell",
       Header(good_values) + "1\t0\tinf\t2\t3\t4\t5\t6\n",
       {"mem.trc:7:", "A.X", "inf"}},
      {"bad frame", Header(good_values) + "x\t0\t1\t2\t3\t4\t5\t6\n", {"mem.trc:7:", "Frame#"}},
      {"NaN time", Header(good_values) + "1\tNaN\t1\t2\t3\t4\t5\t6\n", {"mem.trc:7:", "Time"}},
      {"short row", Header(good_values) + "1\t0\t1\t2\t3\t4\n", {"mem.trc:7:", "row", "6 cells"}},
      {"long row",
       Header(good_values) + "1\t0\t1\t2\t3\t4\t5\t6\t7\n",
       {"mem.trc:7:", "row", "9 cells"}},
      {"truncated rows",
       Header(good_values) + "1\t0\t1\t2\t3\t4\t5\t6\n",
       {"mem.trc:3:", "NumFrames", "1 data rows"}},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.what);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse(c.text); }, c.expected));
  }
}

TEST(Trc, MissingFileNamesThePath) {
  EXPECT_TRUE(testing::ThrowsErrorWith([] { ReadTrc("/no/such/file.trc"); },
                                       {"/no/such/file.trc", "cannot open"}));
}

TEST(Trc, AbsurdFrameCountFailsFast) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(Parse(Header("100\t100\t999999999999999999\t2\tmm\t100\t1\t2") + kGoodRows), Error);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(Trc, EveryTruncationAndByteFlipEndsCleanly) {
  std::ostringstream out;
  WriteTrc(out, MakeMarkers(), "x.trc");
  const std::string text = out.str();
  for (std::size_t n = 0; n < text.size(); ++n)
    ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(text.substr(0, n)); })) << n;
  std::string flipped = text;
  for (std::size_t i = 0; i < text.size(); i += 3) {
    flipped[i] = static_cast<char>(flipped[i] ^ 0x5a);
    ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(flipped); })) << i;
    flipped[i] = text[i];
  }
}

TEST(Trc, DuplicateMarkersAndTimeRunningBackwardsAreRejected) {
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { Parse(Header("100\t120\t2\t2\tmm\t100\t1\t2", "A\t\t\tA\t\t") + kGoodRows); },
      {"mem.trc:4:", "A", "twice", "markers 1 and 2"}));
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] {
        Parse(Header("100\t120\t2\t2\tmm\t100\t1\t2") +
              "1\t0.01\t1\t2\t3\t4\t5\t6\n2\t0.00\t1\t2\t3\t4\t5\t6\n");
      },
      {"mem.trc:8:", "Time", "runs backwards", "0 after 0.01"}));
}

TEST(Trc, WritesTheShortestTextThatReadsBackToTheSameMetres) {
  const std::string rows =
      "1\t0.00\t639.60638\t-1.1\t1064.9201\t4\t5\t6\n"
      "2\t0.01\t0.3\t0.7\t1e-3\tNaN\tnan\tNaN\n";
  const MarkerTrajectories m = Parse(Header("100\t120\t2\t2\tmm\t100\t1\t2") + rows);
  for (LengthUnit unit : {LengthUnit::kMillimetre, LengthUnit::kCentimetre, LengthUnit::kMetre}) {
    SCOPED_TRACE(ToString(unit));
    std::ostringstream out;
    WriteTrc(out, m, "back.trc", {.units = unit, .significant_digits = 0});
    const std::string text = out.str();
    std::istringstream in(text);
    const MarkerTrajectories r = ReadTrc(in, "back.trc");
    // Exact in the file's own units; within 1 ulp after a change of units.
    for (int i = 0; i < m.num_frames(); ++i)
      for (int c = 0; c < 6; ++c) {
        const double a = m.positions(i, c), b = r.positions(i, c);
        if (std::isnan(a)) {
          EXPECT_TRUE(std::isnan(b));
        } else if (unit == LengthUnit::kMillimetre) {
          EXPECT_EQ(a, b) << i << " " << c;
        } else {
          EXPECT_TRUE(b == a || b == std::nextafter(a, 1e9) || b == std::nextafter(a, -1e9))
              << i << " " << c;
        }
      }
    // No conversion noise: the decimal the file had, moved by the unit's power of ten.
    const char* expected = unit == LengthUnit::kMillimetre   ? "\t639.60638\t-1.1\t1064.9201\t"
                           : unit == LengthUnit::kCentimetre ? "\t63.960638\t-0.11\t106.49201\t"
                                                             : "\t0.63960638\t-0.0011\t1.0649201\t";
    EXPECT_NE(text.find(expected), std::string::npos) << text;
  }
}
}  // namespace
}  // namespace motid
