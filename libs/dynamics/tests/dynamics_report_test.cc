// The storage files and the summary of `motid dynamics`, read back.
#include "motid/dynamics/dynamics_report.h"
#include "motid/dynamics/dynamics_summary.h"

#include <sstream>

#include <gtest/gtest.h>

#include "motid/io/opensim_table.h"
#include "motid/testing/scratch_dir.h"

namespace motid {
namespace {

TrialDynamicsResult SmallResult() {
  TrialDynamicsResult r;
  r.time = VectorX::LinSpaced(3, 0.0, 0.02);
  r.coordinate_names = {"hip_flexion_r", "pelvis_tx"};
  r.rotational = {true, false};
  r.generalized_forces = (MatrixX(3, 2) << 1.5, -2, 3.25, 0.5, -1, 7).finished();
  r.powers = (MatrixX(3, 2) << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6).finished();
  r.residual_force = Eigen::MatrixX3d::Constant(3, 3, 0.75);
  r.residual_moment = Eigen::MatrixX3d::Constant(3, 3, -0.125);
  return r;
}

TEST(DynamicsReport, TablesReadBackWithOpenSimsColumnNames) {
  const testing::ScratchDir dir;
  const TrialDynamicsResult r = SmallResult();
  WriteDynamicsTables(dir.path(), r);
  const TimeTable id = ReadOpenSimTable(dir / "inverse_dynamics.sto");
  EXPECT_EQ(id.labels, r.ForceLabels());
  EXPECT_EQ(id.values, r.generalized_forces);
  const TimeTable powers = ReadOpenSimTable(dir / "joint_powers.sto");
  EXPECT_EQ(powers.labels, (std::vector<std::string>{"hip_flexion_r_power", "pelvis_tx_power"}));
  EXPECT_EQ(powers.values, r.powers);
  const TimeTable residuals = ReadOpenSimTable(dir / "residuals.sto");
  ASSERT_EQ(residuals.num_columns(), 6);
  EXPECT_EQ(residuals.labels[0], "residual_fx");
  EXPECT_EQ(residuals.labels[5], "residual_mz");
  EXPECT_EQ(residuals.values(1, 2), 0.75);
  EXPECT_EQ(residuals.values(2, 4), -0.125);
  EXPECT_FALSE(residuals.in_degrees);
}

TEST(DynamicsReport, SummaryNamesTheInputsAndCountsTheFrames) {
  DynamicsRequest request;
  request.model = "subject.osim";
  request.coordinates = "walk.mot";
  DynamicsReport report;
  report.result = SmallResult();
  report.model_format = "osim";
  report.plate_bodies = {"calcn_r", ""};
  std::ostringstream text;
  JsonWriter json(&text);
  json.BeginObject();
  WriteDynamicsSummary(request, report, 0.5, &json);
  json.EndObject();
  const std::string s = text.str();
  EXPECT_NE(s.find("\"external_loads\": \"none\""), std::string::npos) << s;
  EXPECT_NE(s.find("\"frames\": 3"), std::string::npos) << s;
  EXPECT_NE(s.find("\"frames_per_second\": 6"), std::string::npos) << s;
  EXPECT_NE(s.find("null"), std::string::npos) << s;  // the plate without a body
}

}  // namespace
}  // namespace motid
