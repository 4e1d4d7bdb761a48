// Checks the C3D reader against OpenSim's own exports of a real Vicon Nexus file
// (shared/data/mocap/opensim-c3d-walking5, see its README): a TRC of every 10th frame plus the
// last (mm, Mokka export rounded to 5 significant digits, NaN where the C3D residual is -1) and
// an STO of every 1000th analog sample. The TRC keeps the C3D lab axes (Z up), so positions are
// compared without any axis change, after converting both to metres.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "motid/io/c3d.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trc.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/scratch_dir.h"
#include "motid/testing/shared_data.h"
#include "text_util.h"

namespace motid {
namespace {

const char kDir[] = "data/mocap/opensim-c3d-walking5/";

TEST(C3dReference, StructureMatchesTheDatasetDescription) {
  MOTID_SHARED_FILE_OR_SKIP(path, std::string(kDir) + "walking5.c3d");
  const C3dData c = ReadC3d(path);
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
  EXPECT_EQ(c.processor, C3dProcessor::kIntel);
  EXPECT_TRUE(c.float_storage);
  EXPECT_FLOAT_EQ(c.point_scale, -0.01);
  EXPECT_EQ(c.markers.num_frames(), 1103);
  EXPECT_EQ(c.markers.num_markers(), 40);
  EXPECT_EQ(c.markers.frame_numbers[0], 1);
  EXPECT_DOUBLE_EQ(c.markers.rate, 250.0);
  EXPECT_EQ(c.markers.source_units, LengthUnit::kMillimetre);
  EXPECT_EQ(c.x_screen, "+X");
  EXPECT_EQ(c.y_screen, "+Z");
  EXPECT_EQ(c.markers.labels.front(), "LTH3");
  EXPECT_EQ(c.markers.labels.back(), "RKJC");
  // The last 14 labels are virtual points, invalid in 653 of the 1103 frames.
  for (int j = 26; j < 40; ++j) EXPECT_EQ(c.markers.CountMissing(j), 653) << c.markers.labels[j];
  for (int f = 0; f < c.markers.num_frames(); ++f)
    for (int j = 0; j < 40; ++j)
      EXPECT_EQ(std::isnan(c.residuals(f, j)), c.markers.IsMissing(f, j));
  EXPECT_EQ(c.analog.num_channels(), 12);
  EXPECT_EQ(c.analog.samples_per_frame, 8);
  EXPECT_DOUBLE_EQ(c.analog.rate, 2000.0);
  EXPECT_EQ(c.analog.values.rows(), 1103 * 8);
  EXPECT_EQ(c.analog.labels[0], "Fx1");
  EXPECT_EQ(c.analog.labels[11], "Mz2");
  EXPECT_EQ(c.analog.units[0], "N");
  EXPECT_EQ(c.analog.units[3], "Nmm");
  EXPECT_TRUE((c.analog.scale.array() == 1.0).all());
  EXPECT_TRUE((c.analog.offset.array() == 0.0).all());
  ASSERT_EQ(c.force_platforms.size(), 2u);
  for (int p = 0; p < 2; ++p) {
    EXPECT_EQ(c.force_platforms[p].type, 2);
    ASSERT_EQ(c.force_platforms[p].channels.size(), 6u);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(c.force_platforms[p].channels[k], 6 * p + k);
  }
  ASSERT_NE(c.FindParameter("MANUFACTURER", "SOFTWARE"), nullptr);
  EXPECT_EQ(c.FindParameter("MANUFACTURER", "SOFTWARE")->strings.at(0), "Vicon Nexus");
}

TEST(C3dReference, MarkersAgreeWithOpenSimTrc) {
  MOTID_SHARED_FILE_OR_SKIP(c3d_path, std::string(kDir) + "walking5.c3d");
  MOTID_SHARED_FILE_OR_SKIP(trc_path, std::string(kDir) + "std_walking5_markers.trc");
  const C3dData c = ReadC3d(c3d_path);
  TrcHeader header;
  const MarkerTrajectories t = ReadTrc(trc_path, &header);
  EXPECT_EQ(t.labels, c.markers.labels);
  EXPECT_DOUBLE_EQ(header.data_rate, c.markers.rate);
  EXPECT_EQ(t.source_units, c.markers.source_units);
  // Every 10th frame from t = 0, plus the last frame.
  const int frames = c.markers.num_frames();
  EXPECT_EQ(t.num_frames(), (frames + 9) / 10 + 1);
  EXPECT_EQ(std::lround(t.time[t.num_frames() - 1] * c.markers.rate), frames - 1);
  double max_diff = 0.0, max_rounding_ratio = 0.0;
  int compared = 0;
  for (int i = 0; i < t.num_frames(); ++i) {
    const long f = std::lround(t.time[i] * c.markers.rate);
    ASSERT_GE(f, 0);
    ASSERT_LT(f, frames);
    EXPECT_NEAR(c.markers.time[f], t.time[i], 1e-9);
    for (int j = 0; j < t.num_markers(); ++j) {
      ASSERT_EQ(t.IsMissing(i, j), c.markers.IsMissing(static_cast<int>(f), j))
          << "row " << i << " marker " << t.labels[j];
      if (t.IsMissing(i, j)) continue;
      for (int k = 0; k < 3; ++k) {
        const double trc_mm = t.Position(i, j)[k] * 1e3;
        const double d_mm = std::fabs(trc_mm - c.markers.Position(static_cast<int>(f), j)[k] * 1e3);
        // Half a unit in the 5th significant digit of the TRC value, plus float rounding.
        const double allowed =
            0.5 * std::pow(10.0, std::floor(std::log10(std::max(std::fabs(trc_mm), 1e-3))) - 4) +
            1e-6 * std::max(1.0, std::fabs(trc_mm));
        max_diff = std::max(max_diff, d_mm * 1e-3);
        max_rounding_ratio = std::max(max_rounding_ratio, d_mm / allowed);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_LE(max_rounding_ratio, 1.0) << "differences must stay within the TRC's 5-digit rounding";
  EXPECT_LE(max_diff, 5.001e-5);
  RecordProperty("max_marker_difference_mm", std::to_string(max_diff * 1e3));
  std::cout << "walking5 C3D vs TRC: " << compared << " coordinates, max |difference| "
            << std::setprecision(9) << max_diff * 1e3 << " mm, at most " << max_rounding_ratio
            << " of the 5-digit rounding step\n";
}

TEST(C3dReference, AnalogAgreesWithOpenSimSto) {
  MOTID_SHARED_FILE_OR_SKIP(c3d_path, std::string(kDir) + "walking5.c3d");
  MOTID_SHARED_FILE_OR_SKIP(sto_path, std::string(kDir) + "std_walking5_analog.sto");
  const C3dData c = ReadC3d(c3d_path);
  const TimeTable s = ReadOpenSimTable(sto_path);
  EXPECT_EQ(s.labels, c.analog.labels);
  EXPECT_DOUBLE_EQ(std::stod(s.Metadata("DataRate")), c.analog.rate);
  double max_diff = 0.0, max_relative = 0.0;
  for (int i = 0; i < s.num_rows(); ++i) {
    const double k = (s.time[i] - c.analog.start_time) * c.analog.rate;
    const long sample = std::lround(k);
    ASSERT_NEAR(k, static_cast<double>(sample), 1e-6);
    ASSERT_LT(sample, c.analog.values.rows());
    for (int j = 0; j < s.num_columns(); ++j) {
      const double d = std::fabs(s.values(i, j) - c.analog.values(sample, j));
      max_diff = std::max(max_diff, d);
      max_relative = std::max(max_relative, d / std::max(1.0, std::fabs(s.values(i, j))));
    }
  }
  EXPECT_EQ(std::lround((s.time[s.num_rows() - 1]) * c.analog.rate), c.analog.values.rows() - 1);
  EXPECT_LE(max_relative, 1e-12);
  RecordProperty("max_analog_difference", std::to_string(max_diff));
  std::cout << "walking5 C3D vs STO: " << s.num_rows() << " x " << s.num_columns()
            << " values, max |difference| " << max_diff << " (relative " << max_relative << ")\n";
}

TEST(C3dReference, SurvivesTruncationOfTheRealFile) {
  MOTID_SHARED_FILE_OR_SKIP(path, std::string(kDir) + "walking5.c3d");
  const std::vector<std::uint8_t> bytes = internal::ReadFileBytes(path);
  for (std::size_t n :
       {0ul, 511ul, 512ul, 1024ul, 7000ul, 13 * 512ul, bytes.size() / 2, bytes.size() - 1}) {
    const std::span<const std::uint8_t> cut(bytes.data(), n);
    EXPECT_TRUE(testing::ThrowsErrorWith([&] { ReadC3d(cut, "cut.c3d"); }, {"cut.c3d: byte "}))
        << n;
  }
}

}  // namespace
}  // namespace motid
