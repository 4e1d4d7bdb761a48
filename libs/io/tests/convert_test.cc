// ConvertFile() and the marker tables of `motid convert`: round trips through every format pair
// it converts, and the errors it names.
#include "motid/io/convert.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "motid/core/error.h"
#include "motid/io/csv.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trc.h"
#include "motid/testing/expect_error.h"

namespace motid {
namespace {

namespace fs = std::filesystem;
using testing::ExpectError;

MarkerTrajectories TwoMarkers() {
  MarkerTrajectories m;
  m.labels = {"LASI", "RASI"};
  m.rate = 100.0;
  m.time = VectorX::LinSpaced(5, 0.0, 0.04);
  m.positions.resize(5, 6);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 6; ++c) m.positions(r, c) = 0.1 * r - 0.013 * c + 0.5;
  return m;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("motid_convert_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(MarkerTable, RoundTripsThroughTheUnitInItsMetadata) {
  const MarkerTrajectories m = TwoMarkers();
  const TimeTable t = MarkerTable(m, LengthUnit::kMillimetre);
  ASSERT_EQ(t.labels.size(), 6u);
  EXPECT_EQ(t.labels[0], "LASI_x");
  EXPECT_EQ(t.labels[5], "RASI_z");
  EXPECT_EQ(t.Metadata("units"), "mm");
  EXPECT_DOUBLE_EQ(t.values(2, 1), m.positions(2, 1) * 1000.0);
  const MarkerTrajectories back = MarkersFromTable(t, "table.csv");
  EXPECT_EQ(back.labels, m.labels);
  EXPECT_DOUBLE_EQ(back.rate, 100.0);
  EXPECT_TRUE(back.positions.isApprox(m.positions, 1e-14));
}

TEST(MarkerTable, RejectsColumnsThatAreNotTriples) {
  TimeTable t = MarkerTable(TwoMarkers(), LengthUnit::kMetre);
  t.labels[1] = "LASI_q";
  ExpectError([&] { MarkersFromTable(t, "bad.csv"); }, "bad.csv: columns 'LASI_x', 'LASI_q'");
  t.metadata = {{"units", "furlong"}};
  t.labels[1] = "LASI_y";
  ExpectError([&] { MarkersFromTable(t, "bad.csv"); }, "bad.csv: units: 'furlong' is not one of");
}

TEST(AngularLabels, LeavesOutOpenSimTranslations) {
  TimeTable t;
  t.labels = {"pelvis_tx", "pelvis_tilt", "knee_angle_r", "pelvis_tz", "hip_tx_extra"};
  const std::vector<std::string> expected = {"pelvis_tilt", "knee_angle_r", "hip_tx_extra"};
  EXPECT_EQ(AngularLabels(t), expected);
}

TEST(ConvertFile, MarkersGoTrcToCsvAndBack) {
  const fs::path dir = TempDir("markers");
  const MarkerTrajectories m = TwoMarkers();
  TrcWriteOptions o;
  o.units = LengthUnit::kMillimetre;
  WriteTrc(dir / "in.trc", m, o);
  ConvertOptions options;
  options.units = LengthUnit::kCentimetre;
  EXPECT_EQ(ConvertFile(dir / "in.trc", dir / "mid.csv", options).description,
            "2 markers x 5 frames");
  EXPECT_EQ(ReadCsv(dir / "mid.csv").Metadata("units"), "cm");
  EXPECT_EQ(ConvertFile(dir / "mid.csv", dir / "out.TRC", {}).description, "2 markers x 5 frames");
  const MarkerTrajectories back = ReadTrc(dir / "out.TRC");
  EXPECT_EQ(back.labels, m.labels);
  EXPECT_TRUE(back.positions.isApprox(m.positions, 1e-9));
}

TEST(ConvertFile, TablesConvertTheirAnglesButNotTranslations) {
  const fs::path dir = TempDir("tables");
  TimeTable t;
  t.name = "ik";
  t.time = VectorX::LinSpaced(3, 0.0, 0.02);
  t.labels = {"pelvis_tx", "knee_angle_r"};
  t.values.resize(3, 2);
  t.values << 0.1, 90.0, 0.2, 45.0, 0.3, -30.0;
  t.in_degrees = true;
  WriteOpenSimTable(dir / "in.mot", t);
  ConvertOptions options;
  options.angles = AngleUnit::kRadian;
  EXPECT_EQ(ConvertFile(dir / "in.mot", dir / "out.csv", options).description,
            "2 columns x 3 rows");
  const TimeTable out = ReadCsv(dir / "out.csv");
  EXPECT_NEAR(out.values(0, 1), kPi / 2.0, 1e-12);
  EXPECT_NEAR(out.values(2, 1), -kPi / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(out.values(1, 0), 0.2);
}

TEST(ConvertFile, NamesTheFileOfEveryBadRequest) {
  const fs::path dir = TempDir("errors");
  ExpectError([&] { ConvertFile(dir / "a.xyz", dir / "b.csv", {}); },
              "unknown input format '.xyz' (c3d, trc, mot, sto, csv)");
  ExpectError([&] { ConvertFile(dir / "a.trc", dir / "b.png", {}); },
              "unknown output format '.png'");
  ExpectError([&] { ConvertFile(dir / "missing.trc", dir / "b.csv", {}); },
              "missing.trc: no such file");
  ConvertOptions forces;
  forces.forces = ForcePlatePoint::kCop;
  ExpectError([&] { ConvertFile(dir / "a.trc", dir / "b.sto", forces); },
              "--forces reads the plates of a .c3d file");
  forces.cop_threshold = -1.0;
  std::string why;
  EXPECT_FALSE(forces.IsValid(&why));
  EXPECT_NE(why.find("--cop-threshold"), std::string::npos);
  ExpectError([&] { ConvertFile(dir / "a.c3d", dir / "b.sto", forces); }, "--cop-threshold");
}

}  // namespace
}  // namespace motid
