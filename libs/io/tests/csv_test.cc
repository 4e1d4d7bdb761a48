#include "motid/io/csv.h"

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

TimeTable Parse(const std::string& text, const CsvOptions& options = {}) {
  std::istringstream in(text);
  return ReadCsv(in, "mem.csv", options);
}

TimeTable MakeTable() {
  TimeTable t;
  t.labels = {"q0", "q 1, with comma", "say \"hi\""};
  t.time.setLinSpaced(4, 0.0, 0.3);
  t.values.resize(4, 3);
  for (int i = 0; i < 4; ++i) t.values.row(i) << 0.1 * i, -1.0 / (i + 1), 1e-9 * i;
  t.values(3, 2) = std::numeric_limits<double>::quiet_NaN();
  t.in_degrees = true;
  t.metadata = {{"source", "test"}};
  return t;
}

TEST(Csv, ReadsHeaderAndRows) {
  const TimeTable t = Parse("time,a, b ,c\n0,1,2,3\n\n0.5, 4 ,,NaN\r\n");
  EXPECT_EQ(t.time_label, "time");
  EXPECT_EQ(t.labels, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(t.num_rows(), 2);
  EXPECT_DOUBLE_EQ(t.values(1, 0), 4.0);
  EXPECT_TRUE(std::isnan(t.values(1, 1)));
  EXPECT_TRUE(std::isnan(t.values(1, 2)));
  EXPECT_FALSE(t.in_degrees);
}

TEST(Csv, CommentsGiveUnitsAndMetadata) {
  const TimeTable t = Parse("# joint trajectory\n# inDegrees=yes\n# subject = s01\nt,q\n0,90\n");
  EXPECT_TRUE(t.in_degrees);
  EXPECT_EQ(t.Metadata("subject"), "s01");
  EXPECT_EQ(t.time_label, "t");
}

TEST(Csv, RoundTripsWithQuotingAndOtherDelimiters) {
  testing::ScratchDir dir;
  const TimeTable t = MakeTable();
  for (char d : {',', ';', '\t', '|'}) {
    SCOPED_TRACE(std::string(1, d));
    const CsvOptions o{.delimiter = d, .write_comments = true};
    WriteCsv(dir / "t.csv", t, o);
    const TimeTable r = ReadCsv(dir / "t.csv", o);
    EXPECT_EQ(r.labels, t.labels);
    EXPECT_TRUE(r.in_degrees);
    EXPECT_EQ(r.metadata, t.metadata);
    EXPECT_EQ(r.time, t.time);
    EXPECT_EQ(r.values.topRows(3), t.values.topRows(3));
    EXPECT_TRUE(std::isnan(r.values(3, 2)));
  }
  WriteCsv(dir / "plain.csv", t);
  EXPECT_FALSE(ReadCsv(dir / "plain.csv").in_degrees);  // no comment lines by default
}

TEST(Csv, RealTableWithATextColumnIsRejectedByName) {
  MOTID_SHARED_FILE_OR_SKIP(
      path, "data/mocap/opensim-gait2354-subject01/reference/ik_marker_errors_recomputed.csv");
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { ReadCsv(path); },
                                       {path.string() + ":2:", "worst_marker", "R.Acromium"}));
}

TEST(Csv, RejectsBadFilesNamingLineAndColumn) {
  struct Case {
    std::string what, text;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"empty", "", {"mem.csv", "header"}},
      {"only comments", "# x=1\n", {"mem.csv", "header"}},
      {"empty label", "time,,b\n", {"mem.csv:1:", "column 2"}},
      {"duplicate label", "time,a,a\n", {"mem.csv:1:", "a:", "twice"}},
      {"text cell", "time,a\n0,abc\n", {"mem.csv:2:", "a", "abc"}},
      {"infinite", "time,a\n0,-inf\n", {"mem.csv:2:", "a"}},
      {"time missing", "time,a\n,1\n", {"mem.csv:2:", "time"}},
      {"long row", "time,a\n0,1,2\n", {"mem.csv:2:", "row", "3 cells"}},
      {"short row", "time,a,b\n0,1\n", {"mem.csv:2:", "row", "2 cells"}},
      {"open quote", "time,\"a\n", {"mem.csv:1:", "quote"}},
      {"after quote", "time,\"a\"x\n", {"mem.csv:1:", "after the closing quote"}},
      {"bad inDegrees", "# inDegrees=perhaps\ntime\n", {"mem.csv:1:", "inDegrees"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse(c.text); }, c.expected));
  }
  EXPECT_THROW(Parse("time\n", {.delimiter = '"'}), Error);
}

TEST(Csv, EveryTruncationAndByteFlipEndsCleanly) {
  std::ostringstream out;
  WriteCsv(out, MakeTable(), {.write_comments = true});
  const std::string text = out.str();
  for (std::size_t n = 0; n < text.size(); ++n)
    ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(text.substr(0, n)); })) << n;
  std::string flipped = text;
  for (std::size_t i = 0; i < text.size(); ++i) {
    flipped[i] = static_cast<char>(flipped[i] ^ 0x0c);
    ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Parse(flipped); })) << i;
    flipped[i] = text[i];
  }
}

TEST(Csv, UnknownAngleUnitIsNeitherAssumedNorWritten) {
  TimeTable t = Parse("time,a_x,a_y,a_z\n0,1,2,3\n");
  EXPECT_EQ(t.in_degrees.state, InDegrees::State::kUnknown);
  EXPECT_NE(t.in_degrees.reason.find("mem.csv: no '# inDegrees=' comment"), std::string::npos);
  std::ostringstream out;
  WriteCsv(out, t, {.write_comments = true});
  EXPECT_EQ(out.str().find("inDegrees"), std::string::npos) << out.str();
  t.in_degrees = false;
  std::ostringstream known;
  WriteCsv(known, t, {.write_comments = true});
  EXPECT_EQ(known.str().rfind("# inDegrees=no\n", 0), 0u) << known.str();
}

TEST(Csv, TimeRunningBackwardsAndMissingTimeColumnsAreNamed) {
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse("time,a\n0,1\n0.5,1\n0.25,1\n"); },
                                       {"mem.csv:4:", "time", "runs backwards", "line 3"}));
  // A marker table without a time column: the message counts all three columns.
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { Parse("a_x,a_y,a_z\n0.5,1,2\n0.25,1,2\n"); },
                                       {"mem.csv:3:", "a_x", "first of the 3 columns"}));
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { Parse("a_x,a_y,a_z\n0,1,2\n", {.require_time_column = true}); },
      {"mem.csv:1:", "first of the 3 columns must be time", "'a_x'"}));
  for (const char* label : {"time", "t", "Time", "time_s", "Time [s]", "time(s)"})
    EXPECT_TRUE(IsTimeLabel(label)) << label;
  for (const char* label : {"a_x", "timer", "timestamp", "", "q:joint1"})
    EXPECT_FALSE(IsTimeLabel(label)) << label;
  EXPECT_EQ(Parse("time_s,a\n0,1\n", {.require_time_column = true}).num_rows(), 1);
}

}  // namespace
}  // namespace motid
