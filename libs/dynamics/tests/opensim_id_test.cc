// OpenSim's own inverse-dynamics regression tests (opensim-core Applications/ID/tests/testID.cpp)
// on its own data: the setups run as they are, every generalized force within OpenSim's
// tolerance of its standard over the times both have.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "motid/dynamics/inverse_dynamics_setup.h"
#include "motid/dynamics/run_dynamics.h"
#include "motid/dynamics/trial_dynamics.h"
#include "motid/io/opensim_table.h"

#include "motid/testing/shared_data.h"

namespace motid {
namespace {

std::optional<std::filesystem::path> IdTestFile(const std::string& name) {
  return testing::SharedPath("data/mocap/opensim-core-id-tests/" + name);
}

// Runs a setup and returns the worst absolute difference to the standard over shared times.
double WorstDifference(const std::filesystem::path& setup_path,
                       const std::filesystem::path& std_path, double tolerance) {
  const DynamicsReport report = RunDynamics(RequestFromSetup(ReadInverseDynamicsSetup(setup_path)));
  const TrialDynamicsResult& r = report.result;
  EXPECT_EQ(report.model_format, "osim");
  EXPECT_TRUE(r.missing_coordinates.empty());
  const std::vector<std::string> labels = r.ForceLabels();
  const TimeTable standard = ReadOpenSimTable(std_path);
  double worst = 0.0;
  std::string worst_label;
  int compared = 0;
  for (int k = 0; k < r.time.size(); ++k) {
    int row = -1;
    for (int s = 0; s < standard.num_rows(); ++s)
      if (std::abs(standard.time[s] - r.time[k]) < 1e-5) row = s;
    if (row < 0) continue;
    ++compared;
    for (std::size_t c = 0; c < labels.size(); ++c) {
      const int col = standard.Find(labels[c]);
      EXPECT_GE(col, 0) << labels[c] << " is not a column of " << std_path;
      if (col < 0) continue;
      const double diff =
          std::abs(r.generalized_forces(k, static_cast<int>(c)) - standard.values(row, col));
      EXPECT_LE(diff, tolerance) << labels[c] << " at t = " << r.time[k];
      if (diff > worst) {
        worst = diff;
        worst_label = labels[c] + " at t = " + std::to_string(r.time[k]);
      }
    }
  }
  EXPECT_GT(compared, 10);
  std::cout << setup_path.filename().string() << ": " << compared << " frames, worst difference "
            << worst << " (" << worst_label << "), tolerance " << tolerance << "\n";
  return worst;
}

TEST(OpenSimInverseDynamics, Gait) {
  const auto setup = IdTestFile("subject01_Setup_InverseDynamics.xml");
  const auto standard = IdTestFile("std_subject01_InverseDynamics.sto");
  if (!setup || !standard) GTEST_SKIP() << "opensim-core-id-tests not found in the shared data";
  WorstDifference(*setup, *standard, 2.0);
}

TEST(OpenSimInverseDynamics, Arm26) {
  const auto setup = IdTestFile("arm26_Setup_InverseDynamics.xml");
  const auto standard = IdTestFile("std_arm26_InverseDynamics.sto");
  if (!setup || !standard) GTEST_SKIP() << "opensim-core-id-tests not found in the shared data";
  WorstDifference(*setup, *standard, 0.01);
}

}  // namespace
}  // namespace motid
