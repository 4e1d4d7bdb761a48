#include "motid/io/c3d.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "c3d_binary.h"
#include "motid/core/error.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 3 markers over 5 frames with gaps, 2 analog channels at 2 samples per frame, 1 platform.
C3dData MakeData() {
  C3dData d;
  MarkerTrajectories& m = d.markers;
  m.labels = {"RASI", "LASI", "SACR"};
  m.rate = 100.0;
  const int f = 5;
  m.time.resize(f);
  m.frame_numbers.resize(f);
  m.positions.resize(f, 9);
  d.residuals.resize(f, 3);
  d.camera_masks.resize(f, 3);
  for (int i = 0; i < f; ++i) {
    m.frame_numbers[i] = 3 + i;
    m.time[i] = (2 + i) / 100.0;
    for (int j = 0; j < 3; ++j) {
      m.positions.row(i).segment<3>(3 * j) = Vector3(0.5 + 0.1 * j + 0.01 * i, -0.25 * j, 1.0);
      d.residuals(i, j) = 0.0005 * (j + 1);
      d.camera_masks(i, j) = static_cast<std::uint8_t>(0x11 * (j + 1));
    }
  }
  m.positions.row(1).segment<3>(3).setConstant(kNaN);
  m.positions.row(4).segment<3>(6).setConstant(kNaN);
  d.analog.labels = {"Fz1", "EMG"};
  d.analog.units = {"N", "V"};
  d.analog.values.resize(10, 2);
  for (int k = 0; k < 10; ++k) d.analog.values.row(k) << 700.0 + 3.5 * k, -0.001 * k;
  ForcePlatform fp;
  fp.type = 2;
  fp.corners << 0.6, 0.0, 0.0, 0.6, 0.4, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  fp.origin = Vector3(0.001, -0.002, -0.04);
  fp.channels = {0, 1, -1, -1, -1, -1};
  d.force_platforms.push_back(fp);
  d.x_screen = "+X";
  d.y_screen = "+Z";
  return d;
}

const C3dWriteOptions kOptions[] = {
    {C3dProcessor::kIntel, true, LengthUnit::kMillimetre, 2},
    {C3dProcessor::kIntel, false, LengthUnit::kMillimetre, 2},
    {C3dProcessor::kDec, true, LengthUnit::kMillimetre, 2},
    {C3dProcessor::kDec, false, LengthUnit::kCentimetre, 2},
    {C3dProcessor::kMips, true, LengthUnit::kMetre, 2},
    {C3dProcessor::kMips, false, LengthUnit::kMillimetre, 2},
};

C3dData Decode(const std::vector<std::uint8_t>& bytes) { return ReadC3d(bytes, "mem.c3d"); }

TEST(C3d, VaxFloatingMatchesKnownEncodings) {
  // VAX F-floating 1.0 is 0x4080 0x0000: exponent 129, fraction 0 (0.1b x 2^1).
  EXPECT_EQ(internal::DecodeVaxFloat(0x4080, 0x0000), 1.0);
  EXPECT_EQ(internal::DecodeVaxFloat(0xC080, 0x0000), -1.0);
  EXPECT_EQ(internal::DecodeVaxFloat(0x4000, 0x0000), 0.5);
  EXPECT_EQ(internal::DecodeVaxFloat(0x4140, 0x0000), 3.0);
  EXPECT_EQ(internal::DecodeVaxFloat(0x0000, 0x1234), 0.0);    // exponent 0 is zero
  EXPECT_EQ(internal::DecodeVaxFloat(0x447A, 0x0000), 250.0);  // the IEEE bits of 1000.0f
  std::uint16_t w0 = 0, w1 = 0;
  internal::DoubleToVax(250.0, &w0, &w1);
  EXPECT_EQ(w0, 0x447A);
  EXPECT_EQ(w1, 0x0000);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-120, 120);
  for (int i = 0; i < 2000; ++i) {
    const double x = static_cast<float>(std::ldexp(mantissa(rng), exponent(rng)));
    internal::DoubleToVax(x, &w0, &w1);
    EXPECT_EQ(internal::DecodeVaxFloat(w0, w1), x) << x;
  }
  internal::DoubleToVax(1e300, &w0, &w1);  // saturates to the largest VAX number
  EXPECT_GT(internal::DecodeVaxFloat(w0, w1), 1.7e38);
  internal::DoubleToVax(1e-300, &w0, &w1);
  EXPECT_EQ(internal::DecodeVaxFloat(w0, w1), 0.0);
}

TEST(C3d, HeaderRealsUseEachProcessorsByteLayout) {
  // The point rate (100 Hz) sits in header bytes 20-23.
  const C3dData d = MakeData();
  auto rate_bytes = [&](C3dProcessor p) {
    const std::vector<std::uint8_t> b =
        EncodeC3d(d, {.processor = p, .analog_samples_per_frame = 2});
    return std::vector<int>{b[20], b[21], b[22], b[23]};
  };
  EXPECT_EQ(rate_bytes(C3dProcessor::kIntel), (std::vector<int>{0x00, 0x00, 0xC8, 0x42}));
  EXPECT_EQ(rate_bytes(C3dProcessor::kMips), (std::vector<int>{0x42, 0xC8, 0x00, 0x00}));
  // VAX: the IEEE bits of 400.0f (0x43C80000) as two little-endian words.
  EXPECT_EQ(rate_bytes(C3dProcessor::kDec), (std::vector<int>{0xC8, 0x43, 0x00, 0x00}));
}

TEST(C3d, RoundTripsEveryProcessorAndStorage) {
  const C3dData d = MakeData();
  for (const C3dWriteOptions& o : kOptions) {
    SCOPED_TRACE("processor " + std::to_string(static_cast<int>(o.processor)) +
                 (o.float_storage ? " float" : " integer"));
    const std::vector<std::uint8_t> bytes = EncodeC3d(d, o);
    EXPECT_EQ(bytes.size() % 512, 0u);
    const C3dData r = Decode(bytes);
    EXPECT_EQ(r.processor, o.processor);
    EXPECT_EQ(r.float_storage, o.float_storage);
    EXPECT_EQ(r.markers.source_units, o.units);
    EXPECT_EQ(r.markers.labels, d.markers.labels);
    EXPECT_DOUBLE_EQ(r.markers.rate, 100.0);
    EXPECT_EQ(r.markers.frame_numbers, d.markers.frame_numbers);
    EXPECT_TRUE(r.markers.time.isApprox(d.markers.time));
    EXPECT_TRUE((r.markers.Missing() == d.markers.Missing()).all());
    // Float storage keeps float precision; integers keep the computed POINT:SCALE.
    const double tol = o.float_storage ? 1e-6 : std::fabs(r.point_scale) * MetresPer(o.units);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 3; ++j) {
        if (d.markers.IsMissing(i, j)) {
          EXPECT_TRUE(std::isnan(r.residuals(i, j)));
          EXPECT_EQ(r.camera_masks(i, j), 0);
          continue;
        }
        EXPECT_LT((r.markers.Position(i, j) - d.markers.Position(i, j)).cwiseAbs().maxCoeff(), tol);
        EXPECT_NEAR(r.residuals(i, j), d.residuals(i, j),
                    std::fabs(r.point_scale) * MetresPer(o.units));
        EXPECT_EQ(r.camera_masks(i, j), d.camera_masks(i, j));
      }
    EXPECT_EQ(r.analog.labels, d.analog.labels);
    EXPECT_EQ(r.analog.units, d.analog.units);
    EXPECT_EQ(r.analog.samples_per_frame, 2);
    EXPECT_DOUBLE_EQ(r.analog.rate, 200.0);
    EXPECT_DOUBLE_EQ(r.analog.start_time, 0.02);
    ASSERT_EQ(r.analog.values.rows(), 10);
    for (int c = 0; c < 2; ++c) {
      const double amplitude = d.analog.values.col(c).cwiseAbs().maxCoeff();
      const double atol = o.float_storage ? amplitude * 1e-7 : amplitude / 32000.0;
      EXPECT_LE((r.analog.values.col(c) - d.analog.values.col(c)).cwiseAbs().maxCoeff(), atol);
    }
    ASSERT_EQ(r.force_platforms.size(), 1u);
    EXPECT_EQ(r.force_platforms[0].type, 2);
    EXPECT_TRUE(r.force_platforms[0].corners.isApprox(d.force_platforms[0].corners, 1e-6));
    EXPECT_TRUE(r.force_platforms[0].origin.isApprox(d.force_platforms[0].origin, 1e-6));
    EXPECT_EQ(r.force_platforms[0].channels, d.force_platforms[0].channels);
    EXPECT_EQ(r.x_screen, "+X");
    EXPECT_EQ(r.y_screen, "+Z");
    ASSERT_NE(r.FindParameter("point", "labels"), nullptr);
    EXPECT_EQ(r.FindParameter("POINT", "USED")->numbers.at(0), 3);
    EXPECT_EQ(r.FindParameter("ANALOG", "FORMAT")->strings.at(0), "SIGNED");
    EXPECT_EQ(r.FindParameter("ANALOG", "NOPE"), nullptr);
  }
}

TEST(C3d, WritesAndReadsFiles) {
  testing::ScratchDir dir;
  WriteC3d(dir / "t.c3d", MakeData(), {.analog_samples_per_frame = 2});
  const C3dData r = ReadC3d(dir / "t.c3d");
  EXPECT_EQ(r.markers.num_frames(), 5);
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { ReadC3d(dir / "none.c3d"); }, {"none.c3d"}));
}

TEST(C3d, ManyPointsUseLabels2) {
  C3dData d;
  MarkerTrajectories& m = d.markers;
  m.rate = 50;
  for (int j = 0; j < 300; ++j) m.labels.push_back(std::string("M").append(std::to_string(j)));
  m.positions = MatrixX::Constant(2, 900, 0.25);
  m.time = VectorX::Zero(2);
  const C3dData r = Decode(EncodeC3d(d));
  ASSERT_EQ(r.markers.num_markers(), 300);
  EXPECT_EQ(r.markers.labels[299], "M299");
  EXPECT_NE(r.FindParameter("POINT", "LABELS2"), nullptr);
  EXPECT_DOUBLE_EQ(r.markers.positions(1, 899), 0.25);
}

// Offsets of values in a file made by EncodeC3d (Intel, float storage).
std::size_t DataOffset(const std::vector<std::uint8_t>& b) {
  return (static_cast<std::size_t>(b[16] | b[17] << 8) - 1) * 512;
}
void PutFloat(std::vector<std::uint8_t>* b, std::size_t at, float v) {
  internal::C3dCodec(C3dProcessor::kIntel).PutReal(v, b->data() + at);
}

TEST(C3d, GapsAreMissingNeverPositions) {
  C3dData d = MakeData();
  d.analog = C3dAnalog();
  d.force_platforms.clear();
  std::vector<std::uint8_t> b = EncodeC3d(d);
  const std::size_t frame0 = DataOffset(b);
  // Frame 0: point 0 all-zero with a valid residual, point 1 NaN, point 2 negative residual.
  for (int k = 0; k < 3; ++k) PutFloat(&b, frame0 + 4 * k, 0.0f);
  PutFloat(&b, frame0 + 16 + 4, std::numeric_limits<float>::quiet_NaN());
  PutFloat(&b, frame0 + 32 + 12, -1.0f);
  const C3dData r = Decode(b);
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(r.markers.IsMissing(0, j)) << j;
    EXPECT_TRUE(std::isnan(r.residuals(0, j)));
  }
  EXPECT_FALSE(r.markers.IsMissing(2, 0));
  EXPECT_EQ(r.markers.CountMissing(), 3 + 2);
}

struct Patch {
  std::string what;
  std::function<void(std::vector<std::uint8_t>*)> apply;
  std::vector<std::string> expected;
};

// Byte offset of the first byte of the value of parameter `group`:`name` in an Intel file.
std::size_t ValueOffset(const std::vector<std::uint8_t>& b, const std::string& group,
                        const std::string& name) {
  const C3dData d = ReadC3d(b, "probe");
  const C3dParameter* p = d.FindParameter(group, name);
  if (!p) throw std::runtime_error("no parameter " + group + ":" + name);
  return p->offset + 2 + p->name.size() + 2 + 2 + p->dimensions.size();
}

TEST(C3d, RejectsBadFilesNamingOffsetAndField) {
  const std::vector<std::uint8_t> good = EncodeC3d(MakeData(), {.analog_samples_per_frame = 2});
  const auto set16 = [](std::vector<std::uint8_t>* b, std::size_t at, int v) {
    (*b)[at] = static_cast<std::uint8_t>(v & 0xff);
    (*b)[at + 1] = static_cast<std::uint8_t>((v >> 8) & 0xff);
  };
  const std::size_t used = ValueOffset(good, "POINT", "USED");
  const std::size_t scale = ValueOffset(good, "POINT", "SCALE");
  const std::size_t units = ValueOffset(good, "POINT", "UNITS");
  const std::size_t start = ValueOffset(good, "TRIAL", "ACTUAL_START_FIELD");
  const std::size_t end = ValueOffset(good, "TRIAL", "ACTUAL_END_FIELD");
  const std::size_t channel = ValueOffset(good, "FORCE_PLATFORM", "CHANNEL");
  const std::size_t analog_used = ValueOffset(good, "ANALOG", "USED");
  const std::vector<Patch> cases = {
      {"short file", [](auto* b) { b->resize(100); }, {"mem.c3d: byte 0:", "512-byte header"}},
      {"bad key", [](auto* b) { (*b)[1] = 0x51; }, {"byte 1:", "key", "0x51"}},
      {"parameter block beyond the file",
       [](auto* b) { (*b)[0] = 200; },
       {"byte 0:", "parameter section at block 200"}},
      {"parameter block 1", [](auto* b) { (*b)[0] = 1; }, {"byte 0:", "parameter"}},
      {"processor", [](auto* b) { (*b)[512 + 3] = 90; }, {"byte 515:", "processor type", "90"}},
      {"backward offset",
       [&](auto* b) { set16(b, 512 + 4 + 2 + 5, -4); },
       {"byte 523:", "POINT", "backwards"}},
      {"bad data type", [&](auto* b) { (*b)[used - 2] = 3; }, {"POINT", "USED", "data type 3"}},
      {"absurd frames",
       [&](auto* b) {
         set16(b, 8, 65535);  // the header's count saturated: TRIAL holds the frames
         set16(b, end, 65535);
         set16(b, end + 2, 32767);
       },
       {"2147483645 frames", "bytes"}},
      {"frames before first",
       [&](auto* b) {
         set16(b, start, 9);
         set16(b, end, 2);
       },
       {"TRIAL:ACTUAL_END_FIELD", "before the first frame"}},
      {"header frames before first",
       [&](auto* b) {
         set16(b, 6, 9);
         set16(b, 8, 2);
       },
       {"byte 8:", "last frame"}},
      {"absurd points",
       [&](auto* b) {
         set16(b, 2, 30000);
         set16(b, used, 30000);
       },
       {"frames", "need more than"}},
      {"zero scale", [&](auto* b) { PutFloat(b, scale, 0.0f); }, {"POINT:SCALE", "non-zero"}},
      {"NaN scale", [&](auto* b) { PutFloat(b, scale, std::nanf("")); }, {"POINT:SCALE"}},
      {"unknown units",
       [&](auto* b) {
         (*b)[units] = 'q';
         (*b)[units + 1] = 'q';
       },
       {"POINT:UNITS", "qq"}},
      {"analog words",
       [&](auto* b) { set16(b, analog_used, 3); },
       {"byte 4:", "analog words per frame", "multiple"}},
      {"platform channel",
       [&](auto* b) { set16(b, channel, 9); },
       {"FORCE_PLATFORM:CHANNEL", "channel 9"}},
      {"truncated data", [](auto* b) { b->resize(b->size() - 512); }, {"frames", "need more than"}},
  };
  for (const Patch& c : cases) {
    SCOPED_TRACE(c.what);
    std::vector<std::uint8_t> b = good;
    c.apply(&b);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { Decode(b); }, c.expected));
  }
}

TEST(C3d, AbsurdCountsFailFastWithoutAllocating) {
  std::vector<std::uint8_t> b = EncodeC3d(MakeData(), {.analog_samples_per_frame = 2});
  const std::size_t end = ValueOffset(b, "TRIAL", "ACTUAL_END_FIELD");
  b[8] = b[9] = 0xff;  // the header's count saturated: TRIAL holds the frames
  b[end] = b[end + 1] = b[end + 2] = 0xff;
  b[end + 3] = 0x7f;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(Decode(b), Error);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
}

TEST(C3d, EveryTruncationAndRandomCorruptionEndsCleanly) {
  for (const C3dWriteOptions& o : kOptions) {
    const std::vector<std::uint8_t> good = EncodeC3d(MakeData(), o);
    for (std::size_t n = 0; n <= good.size(); n += 7) {
      const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<long>(n));
      ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Decode(cut); })) << n;
    }
    std::mt19937 rng(static_cast<unsigned>(o.processor) * 2 + o.float_storage);
    std::uniform_int_distribution<std::size_t> where(0, 1535);
    std::uniform_int_distribution<int> value(0, 255);
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<std::uint8_t> b = good;
      for (int k = 0; k < 4; ++k) b[where(rng)] = static_cast<std::uint8_t>(value(rng));
      ASSERT_TRUE(testing::ReturnsOrThrowsError([&] { Decode(b); })) << trial;
    }
  }
}

TEST(C3d, EncoderRejectsInconsistentData) {
  C3dData d = MakeData();
  EXPECT_TRUE(testing::ThrowsErrorWith([&] { EncodeC3d(d); }, {"analog values"}));
  d.analog.values(0, 0) = kNaN;
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { EncodeC3d(d, {.float_storage = false, .analog_samples_per_frame = 2}); }, {"NaN"}));
  EXPECT_TRUE(testing::ThrowsErrorWith(
      [&] { EncodeC3d(d, {.processor = C3dProcessor::kDec, .analog_samples_per_frame = 2}); },
      {"DEC"}));
  d = MakeData();
  d.residuals.resize(1, 1);
  EXPECT_THROW(EncodeC3d(d, {.analog_samples_per_frame = 2}), Error);
  d = MakeData();
  d.force_platforms[0].channels[0] = 7;
  EXPECT_THROW(EncodeC3d(d, {.analog_samples_per_frame = 2}), Error);
}

}  // namespace
}  // namespace motid
