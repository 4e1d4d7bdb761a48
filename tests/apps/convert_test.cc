// App tests of `motid convert`: marker and trajectory files by extension.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "app_runner.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/trc.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

TEST_F(AppTest, ConvertTrcCsvRoundTripAndBadInput) {
  MarkerTrajectories m;
  m.labels = {"RASI", "LASI"};
  m.rate = 100.0;
  m.time = VectorX::LinSpaced(5, 0.0, 0.04);
  m.positions = MatrixX::Random(5, 6);
  m.positions.row(2).segment<3>(3).setConstant(std::nan(""));  // a gap
  const fs::path trc = dir_ / "in.trc", csv = dir_ / "m.csv", back = dir_ / "back.trc";
  WriteTrc(trc, m);
  ASSERT_EQ(Run({"convert", trc.string(), csv.string(), "--units", "cm"}).exit_code, 0);
  const RunResult r = Run({"convert", csv.string(), back.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MarkerTrajectories b = ReadTrc(back);
  ASSERT_EQ(b.labels, m.labels);
  EXPECT_TRUE(b.IsMissing(2, 1));
  EXPECT_FALSE(b.IsMissing(2, 0));
  for (int f = 0; f < 5; ++f) {
    for (int k = 0; k < 2; ++k) {
      if (!m.IsMissing(f, k)) {
        EXPECT_LT((b.Position(f, k) - m.Position(f, k)).norm(), 1e-9);
      }
    }
  }
  ExpectBadInput(Run({"convert", (dir_ / "none.c3d").string(), trc.string()}), {"none.c3d"});
  ExpectBadInput(Run({"convert", trc.string(), (dir_ / "x.json").string()}), {"x.json"});
  ExpectBadInput(Run({"convert", trc.string(), csv.string(), "--units", "inch"}), {"--units"});
}

TEST_F(AppTest, ConvertC3dOfTheSharedWalkingTrial) {
  MOTID_SHARED_DATA_OR_SKIP(c3d, "data/mocap/opensim-c3d-walking5/walking5.c3d");
  const fs::path trc = dir_ / "walking5.trc";
  const RunResult r = Run({"convert", c3d.string(), trc.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MarkerTrajectories m = ReadTrc(trc);
  EXPECT_EQ(m.num_frames(), 1103);
  EXPECT_EQ(m.num_markers(), 40);
  EXPECT_DOUBLE_EQ(m.rate, 250.0);
}

}  // namespace
}  // namespace motid::testing
