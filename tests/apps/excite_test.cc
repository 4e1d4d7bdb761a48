// App tests of `motid excite`.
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

constexpr const char* kExciteSerial3 = R"(model: serial3
parameters:
  friction: [viscous]
trajectory:
  kind: fourier
  duration: 4
  harmonics: 3
  start_position: [0.1, 0.2, 0.3]
limits:
  q_lower: -1.5
  q_upper: 1.5
  qd_max: 2
  tau_max: 80
criterion:
  kind: condition_number
  rate_hz: 10
solver:
  starts: 2
  max_iterations: 25
  initial_penalty: 1.0e+4
output:
  rate_hz: 50
  check_rate_hz: 100
)";

TEST_F(AppTest, ExciteSerial3BeatsRandomBaselineWithinLimits) {
  const fs::path config = WriteConfig("excite.yaml", kExciteSerial3);
  const fs::path out = dir_ / "excite";
  const RunResult r = Run({"excite", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("iteration"), std::string::npos);  // progress per iteration
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  for (const char* key : {"criterion", "condition_number", "worst_limit_margin", "wall_time_s",
                          "baseline_condition_number"})
    EXPECT_TRUE(report[key].IsDefined()) << key;
  EXPECT_GE(report["worst_limit_margin"].as<double>(), 0.0);
  EXPECT_LT(report["condition_number"].as<double>(),
            report["baseline_condition_number"].as<double>());
  EXPECT_LT(report["gradient"]["max_relative_difference"].as<double>(), 1e-4);
  // The sampled trajectory: time, then q, qd, qdd per joint, 4 s at 50 Hz, at rest at both ends,
  // within the velocity limit.
  std::istringstream csv(ReadFile(out / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("time,q:", 0), 0u) << line;
  EXPECT_NE(line.find(",qd:"), std::string::npos);
  EXPECT_NE(line.find(",qdd:"), std::string::npos);
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    ASSERT_EQ(row.size(), 10u);
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 201u);
  EXPECT_DOUBLE_EQ(rows[200][0], 4.0);
  EXPECT_NEAR(rows[0][2], 0.2, 1e-12);
  double max_qd = 0.0;
  for (const std::vector<double>& row : rows)
    for (int c = 4; c < 7; ++c) max_qd = std::max(max_qd, std::abs(row[c]));
  EXPECT_LE(max_qd, 2.0 + 1e-9);
  for (int c = 4; c < 10; ++c) {
    EXPECT_LT(std::abs(rows[0][c]), 1e-9);
    EXPECT_LT(std::abs(rows[200][c]), 1e-9);
  }
  for (const char* f :
       {"coefficients.yaml", "model_torques.csv", "positions.png", "velocities.png", "torques.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

TEST_F(AppTest, ExciteBadInputNamesTheKey) {
  std::string c = kExciteSerial3;
  c.replace(c.find("kind: condition_number"), 22, "kind: condition");
  ExpectBadInput(Run({"excite", WriteConfig("a.yaml", c).string()}), {"criterion.kind"});
  c = kExciteSerial3;
  c.replace(c.find("harmonics: 3"), 12, "harmonic: 3");
  ExpectBadInput(Run({"excite", WriteConfig("b.yaml", c).string()}), {"trajectory.harmonic"});
  c = kExciteSerial3;
  c.replace(c.find("start_position: [0.1, 0.2, 0.3]"), 31, "start_position: [0.1, 0.2, 3]");
  ExpectBadInput(Run({"excite", WriteConfig("d.yaml", c).string()}),
                 {"trajectory.start_position", "outside"});
}

}  // namespace
}  // namespace motid::testing
