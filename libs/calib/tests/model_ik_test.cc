// Inverse kinematics on a given OpenSim model against OpenSim's own IK result: subject01 walk1,
// 0.4-1.6 s, with the weights of subject01_Setup_IK.xml. Skips when ../shared is absent.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include "motid/calib/model_ik.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trc.h"
#include "motid/model/osim.h"
#include "motid/model/osim_ik_setup.h"
#include "motid/testing/shared_data.h"

namespace motid {
namespace {

namespace fs = std::filesystem;

std::optional<fs::path> SharedDir() {
  return testing::SharedPath("data/mocap/opensim-gait2354-subject01");
}

TEST(ModelIk, Subject01Walk1MatchesOpenSim) {
  const std::optional<fs::path> dir = SharedDir();
  if (!dir) GTEST_SKIP() << "shared subject01 data not found (set MOTID_SHARED)";
  const OsimModel model = ReadOsim(*dir / "reference/subject01_simbody.osim");
  const OsimIkSetup setup = ReadOsimIkSetup(*dir / "subject01_Setup_IK.xml");
  EXPECT_EQ(setup.marker_tasks.size(), 31u);
  const MarkerTrajectories trc = ReadTrc(*dir / setup.marker_file);
  const ModelIkProblem problem = MakeModelIkProblem(model, setup);
  const auto t_start = std::chrono::steady_clock::now();
  const ModelIkResult ik = SolveModelIk(problem, trc, setup.start_time, setup.end_time);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  const TimeTable ref = ReadOpenSimTable(*dir / "reference/subject01_walk1_ik.mot");
  ASSERT_EQ(ref.num_rows(), ik.q.rows());
  const std::vector<bool> angular = AngularCoordinates(model.model);
  const double deg = ref.in_degrees ? std::numbers::pi / 180.0 : 1.0;
  std::cout << "coordinate            RMS difference to OpenSim\n";
  for (const OsimCoordinate& c : model.coordinates) {
    const int col = ref.Find(c.name);
    ASSERT_GE(col, 0) << c.name;
    double sum = 0.0;
    for (int f = 0; f < ref.num_rows(); ++f) {
      EXPECT_NEAR(ref.time[f], ik.time[f], 1e-3);  // the TRC stores times to 1 ms
      const double r = ref.values(f, col) * (angular[c.index] ? deg : 1.0);
      sum += std::pow(ik.q(f, c.index) - r, 2);
    }
    const double rms = std::sqrt(sum / ref.num_rows());
    if (angular[c.index]) {
      std::cout << std::setw(20) << c.name << "  " << rms / deg << " deg\n";
      EXPECT_LT(rms / deg, 0.5) << c.name;
    } else {
      std::cout << std::setw(20) << c.name << "  " << rms * 1e3 << " mm\n";
      EXPECT_LT(rms, 1e-3) << c.name;
    }
  }
  // Per-frame marker RMS against the one recomputed from OpenSim's solution.
  std::ifstream csv(*dir / "reference/ik_marker_errors_recomputed.csv");
  std::string line;
  std::getline(csv, line);  // header: time_s, total_squared_error_m2, marker_error_RMS_m, ...
  int f = 0;
  double worst = 0.0;
  while (std::getline(csv, line) && f < ik.marker_rms.size()) {
    std::istringstream row(line);
    std::string t, total, rms;
    std::getline(row, t, ',');
    std::getline(row, total, ',');
    std::getline(row, rms, ',');
    EXPECT_NEAR(std::stod(t), ik.time[f], 1e-3);
    worst = std::max(worst, std::abs(ik.marker_rms[f] - std::stod(rms)));
    EXPECT_LT(std::abs(ik.marker_rms[f] - std::stod(rms)), 5e-4) << "frame " << f;
    ++f;
  }
  EXPECT_EQ(f, ik.marker_rms.size());
  // The per-marker distances make up the per-frame RMS and max.
  ASSERT_EQ(ik.marker_error.rows(), ik.q.rows());
  ASSERT_EQ(ik.marker_error.cols(), static_cast<int>(problem.marker_names.size()));
  for (int k = 0; k < ik.q.rows(); ++k) {
    double sum = 0.0, worst = 0.0;
    int n = 0;
    for (int m = 0; m < ik.marker_error.cols(); ++m)
      if (std::isfinite(ik.marker_error(k, m))) {
        sum += ik.marker_error(k, m) * ik.marker_error(k, m);
        worst = std::max(worst, ik.marker_error(k, m));
        ++n;
      }
    EXPECT_NEAR(std::sqrt(sum / n), ik.marker_rms[k], 1e-15) << k;
    EXPECT_EQ(worst, ik.marker_max[k]) << k;
    EXPECT_GT(ik.iterations[k], 0) << k;
  }
  std::cout << "per-frame marker RMS within " << worst * 1e3 << " mm of OpenSim's\n";
  // The .mot table as OpenSim writes it: same labels, degrees.
  const TimeTable mot = IkCoordinatesTable(model, ik);
  EXPECT_TRUE(mot.in_degrees);
  for (const OsimCoordinate& c : model.coordinates) {
    const int a = mot.Find(c.name), b = ref.Find(c.name);
    ASSERT_GE(a, 0);
    const double tol = angular[c.index] ? 0.5 : 1e-3;
    EXPECT_LT((mot.values.col(a) - ref.values.col(b)).cwiseAbs().maxCoeff(), tol) << c.name;
  }
  std::cout << ik.q.rows() << " frames in " << seconds << " s (" << ik.q.rows() / seconds
            << " frames/s); marker RMS " << ik.marker_rms.minCoeff() * 1e3 << " - "
            << ik.marker_rms.maxCoeff() * 1e3 << " mm\n";
}

}  // namespace
}  // namespace motid
