// Files whose header and parameter section disagree on the data layout: each case is made by
// EncodeC3d and then patched, and the reader must either read the layout that the data can
// have (and say which source it used) or reject the file.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "c3d_binary.h"
#include "motid/io/c3d.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

using Bytes = std::vector<std::uint8_t>;

// `points` markers over `frames` frames (first frame 1), 100 Hz, float storage, no analog.
C3dData MakeData(int points, int frames) {
  C3dData d;
  MarkerTrajectories& m = d.markers;
  m.rate = 100.0;
  for (int j = 0; j < points; ++j) m.labels.push_back(std::string("M").append(std::to_string(j)));
  m.time.resize(frames);
  m.frame_numbers.resize(frames);
  m.positions.resize(frames, 3 * points);
  for (int i = 0; i < frames; ++i) {
    m.frame_numbers[i] = 1 + i;
    m.time[i] = i / 100.0;
    for (int j = 0; j < points; ++j)
      m.positions.row(i).segment<3>(3 * j) = Vector3(0.1 * (j + 1), 0.001 * i, 1.0 + j);
  }
  return d;
}

void Set16(Bytes* b, std::size_t at, int v) {
  internal::C3dCodec(C3dProcessor::kIntel).PutI16(static_cast<std::int16_t>(v), b->data() + at);
}

// Byte offset of the value of parameter `group`:`name`.
std::size_t ValueOffset(const Bytes& b, const std::string& group, const std::string& name) {
  const C3dData d = ReadC3d(b, "probe");
  const C3dParameter* p = d.FindParameter(group, name);
  if (!p) throw std::runtime_error("no parameter " + group + ":" + name);
  return p->offset + 2 + p->name.size() + 2 + 2 + p->dimensions.size();
}

C3dData Decode(const Bytes& b) { return ReadC3d(b, "mem.c3d"); }

bool Holds(const std::vector<std::string>& lines, const std::vector<std::string>& parts) {
  for (const std::string& l : lines) {
    bool all = true;
    for (const std::string& p : parts) all = all && l.find(p) != std::string::npos;
    if (all) return true;
  }
  return false;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// The markers read back exactly as written (float storage, positions exact in float).
void ExpectSameMarkers(const C3dData& r, const C3dData& d) {
  ASSERT_EQ(r.markers.num_markers(), d.markers.num_markers());
  ASSERT_EQ(r.markers.num_frames(), d.markers.num_frames());
  EXPECT_LT((r.markers.positions - d.markers.positions).cwiseAbs().maxCoeff(), 1e-6);
}

// 3 points x 40 frames x 16 bytes = 1920 bytes of data in 4 blocks: a count of 2 or 4 points
// cannot end in the last block.
TEST(C3dLayout, ConsistentFilesHaveNoWarnings) {
  const C3dData d = MakeData(3, 40);
  const C3dData r = Decode(EncodeC3d(d));
  EXPECT_TRUE(r.warnings.empty()) << Joined(r.warnings);
  ExpectSameMarkers(r, d);
}

TEST(C3dLayout, PointUsedBelowTheHeaderCountReadsTheHeaderLayout) {
  const C3dData d = MakeData(3, 40);
  Bytes b = EncodeC3d(d);
  Set16(&b, ValueOffset(b, "POINT", "USED"), 2);
  const C3dData r = Decode(b);
  // With 2 points the markers would come out shifted into each other; the header's 3 fill the
  // data blocks.
  ExpectSameMarkers(r, d);
  EXPECT_EQ(r.markers.labels[2], "M2");
  EXPECT_TRUE(Holds(r.warnings, {"mem.c3d", "POINT:USED is 2", "header says 3 points",
                                 "3 points from the header"}))
      << Joined(r.warnings);
}

TEST(C3dLayout, HeaderPointCountTooLargeReadsPointUsed) {
  const C3dData d = MakeData(3, 40);
  Bytes b = EncodeC3d(d);
  Set16(&b, 2, 4);
  const C3dData r = Decode(b);
  ExpectSameMarkers(r, d);
  EXPECT_TRUE(Holds(r.warnings,
                    {"POINT:USED is 3", "header says 4 points", "3 points from the POINT:USED"}))
      << Joined(r.warnings);
}

TEST(C3dLayout, PointCountsThatBothFitAreRejected) {
  // 5 frames of 3 or 2 points both end in the first data block: no way to tell.
  Bytes b = EncodeC3d(MakeData(3, 5));
  Set16(&b, ValueOffset(b, "POINT", "USED"), 2);
  EXPECT_TRUE(
      testing::ThrowsErrorWith([&] { Decode(b); }, {"mem.c3d: byte", "layout", "POINT:USED is 2",
                                                    "header says 3", "more than one combination"}));
}

TEST(C3dLayout, PointCountsThatNeitherFitAreRejected) {
  const C3dData d = MakeData(3, 40);
  Bytes b = EncodeC3d(d);
  Set16(&b, 2, 9);
  Set16(&b, ValueOffset(b, "POINT", "USED"), 8);
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { Decode(b); }, {"layout", "POINT:USED is 8", "header says 9", "no combination"}));
}

TEST(C3dLayout, DataStartInsideTheParametersIsNeverUsed) {
  const C3dData d = MakeData(3, 40);
  const Bytes good = EncodeC3d(d);
  const std::size_t at = ValueOffset(good, "POINT", "DATA_START");
  {
    // The parameter section begins at block 2: parameter bytes would come out as markers.
    Bytes b = good;
    Set16(&b, at, 2);
    const C3dData r = Decode(b);
    ExpectSameMarkers(r, d);
    EXPECT_TRUE(Holds(r.warnings, {"POINT:DATA_START is block 2", "from the header"}))
        << Joined(r.warnings);
  }
  {
    // Both sources inside the parameters.
    Bytes b = good;
    Set16(&b, at, 2);
    Set16(&b, 16, 2);
    EXPECT_TRUE(testing::ThrowsErrorWith(
        [&] { Decode(b); }, {"byte", "POINT:DATA_START", "inside the parameter section"}));
  }
  {
    // The header's data start is past the end of the file: the parameter wins.
    Bytes b = good;
    Set16(&b, 16, 99);
    const C3dData r = Decode(b);
    ExpectSameMarkers(r, d);
    EXPECT_TRUE(Holds(r.warnings, {"header says block 99", "from the POINT:DATA_START"}))
        << Joined(r.warnings);
  }
}

TEST(C3dLayout, FrameRangesThatDisagreeReadTheOneTheDataFill) {
  const C3dData d = MakeData(3, 40);
  const Bytes good = EncodeC3d(d);
  {
    Bytes b = good;
    Set16(&b, 8, 20);  // header: frames 1..20
    const C3dData r = Decode(b);
    ExpectSameMarkers(r, d);
    EXPECT_TRUE(Holds(r.warnings, {"TRIAL gives frames 1..40", "the header 1..20",
                                   "1..40 frames from the TRIAL fields"}))
        << Joined(r.warnings);
  }
  {
    Bytes b = good;
    Set16(&b, ValueOffset(b, "TRIAL", "ACTUAL_END_FIELD"), 20);
    const C3dData r = Decode(b);
    ExpectSameMarkers(r, d);
    EXPECT_TRUE(Holds(r.warnings, {"TRIAL gives frames 1..20", "1..40 frames from the header"}))
        << Joined(r.warnings);
  }
  {
    // A TRIAL range that ends before it starts is malformed whatever the header says.
    Bytes b = good;
    Set16(&b, ValueOffset(b, "TRIAL", "ACTUAL_START_FIELD"), 30);
    Set16(&b, ValueOffset(b, "TRIAL", "ACTUAL_END_FIELD"), 20);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { Decode(b); },
                                         {"TRIAL:ACTUAL_END_FIELD", "before the first frame"}));
  }
}

TEST(C3dLayout, PointFramesThatDisagreeOnlyWarn) {
  const C3dData d = MakeData(3, 40);
  Bytes b = EncodeC3d(d);
  Set16(&b, ValueOffset(b, "POINT", "FRAMES"), 7);
  const C3dData r = Decode(b);
  ExpectSameMarkers(r, d);
  EXPECT_TRUE(Holds(r.warnings, {"POINT:FRAMES is 7", "40 frames"})) << Joined(r.warnings);
}

TEST(C3dLayout, LabelCountsThatDisagreeWarnAndNameByNumber) {
  const C3dData d = MakeData(3, 40);
  Bytes b = EncodeC3d(d);
  // LABELS is a [width, count] array: its count is the byte before the values.
  b[ValueOffset(b, "POINT", "LABELS") - 1] = 2;
  const C3dData r = Decode(b);
  ExpectSameMarkers(r, d);
  EXPECT_EQ(r.markers.labels[1], "M1");
  EXPECT_EQ(r.markers.labels[2], "POINT3");
  EXPECT_TRUE(Holds(r.warnings, {"POINT:LABELS has 2 labels for 3 points", "points 3..3"}))
      << Joined(r.warnings);
}

}  // namespace
}  // namespace motid
