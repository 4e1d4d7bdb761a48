// The labelled Jacobian of `motid jacobian` against central differences of inverse dynamics, and
// the state report of `motid eval` against a pendulum in closed form.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobian_table.h"
#include "motid/cmtm/state_report.h"
#include "motid/model/builders.h"
#include "motid/model/coordinate_names.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

VectorX Tau(const Model& model, const VectorX& q, const VectorX& qd, const VectorX& qdd) {
  Data d(model);
  ComputeInverseDynamics(model, q, qd, qdd, &d);
  return d.tau;
}

TEST(JacobianTable, TorqueColumnsAreCentralDifferencesOfInverseDynamics) {
  const Model model = MakeSerialRevoluteChain(4, 3);
  const testing::State s = testing::RandomState(model, 11);
  const int nv = model.nv();
  const JacobianTable t = JacobianTableAt(model, s.q, s.qd, s.qdd, JacobianOf::kTorque, -1,
                                          JacobianVariables::kCoordinates);
  ASSERT_EQ(t.matrix.rows(), nv);
  ASSERT_EQ(t.matrix.cols(), 3 * nv);
  const double h = 1e-6;
  for (int b = 0; b < 3; ++b)
    for (int j = 0; j < nv; ++j) {
      VectorX x[2][3];
      for (int sign = 0; sign < 2; ++sign) {
        x[sign][0] = s.q, x[sign][1] = s.qd, x[sign][2] = s.qdd;
        x[sign][b][j] += sign == 0 ? h : -h;
      }
      const VectorX fd =
          (Tau(model, x[0][0], x[0][1], x[0][2]) - Tau(model, x[1][0], x[1][1], x[1][2])) / (2 * h);
      EXPECT_LT((t.matrix.col(b * nv + j) - fd).norm(), 1e-6 * (1.0 + fd.norm()))
          << "block " << b << " coordinate " << j;
    }
  const std::string first = CoordinateNames(model).front();
  EXPECT_EQ(t.rows.front(), "tau:" + first);
  EXPECT_EQ(t.columns[nv], "qd:" + first);
  EXPECT_EQ(t.columns[2 * nv], "qdd:" + first);
}

TEST(JacobianTable, RowsOfOneJointAreThoseOfTheFullJacobianAndTextsHaveEveryEntry) {
  const Model model = MakeSerialRevoluteChain(3, 5);
  const testing::State s = testing::RandomState(model, 4);
  const JacobianTable full = JacobianTableAt(model, s.q, s.qd, s.qdd, JacobianOf::kTorque, -1,
                                             JacobianVariables::kTangent);
  const int link = model.num_links() - 1;
  ASSERT_EQ(model.link(link).nv, 1);
  const JacobianTable row = JacobianTableAt(model, s.q, s.qd, s.qdd, JacobianOf::kTorqueRow, link,
                                            JacobianVariables::kTangent);
  ASSERT_EQ(row.matrix.rows(), 1);
  EXPECT_LT((row.matrix.row(0) - full.matrix.row(model.link(link).idx_v)).norm(), 1e-12);
  EXPECT_EQ(row.columns[0], "theta:" + CoordinateNames(model).front());
  const JacobianTable motion = JacobianTableAt(model, s.q, s.qd, s.qdd, JacobianOf::kLinkMotion,
                                               link, JacobianVariables::kCoordinates);
  ASSERT_EQ(motion.rows.size(), 18u);
  EXPECT_EQ(motion.rows[0], "dalpha.vx");
  EXPECT_EQ(motion.rows[17], "dvdot.wz");
  const std::string csv = JacobianCsv(row);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), ','), 2 * (3 * model.nv()));
  const std::string json = JacobianJson(row, "serial3", model.nv(), JacobianVariables::kTangent);
  EXPECT_NE(json.find("\"variables\": \"tangent\""), std::string::npos);
  EXPECT_NE(json.find("\"model\": \"serial3\""), std::string::npos);
}

// A point mass m on a massless rod of length l, hinged about x at the origin; gravity -z.
TEST(StateReport, PendulumTorqueAndMotionAreThoseOfTheClosedForm) {
  const double m = 2.5, l = 0.7, g = 9.81;
  ModelBuilder b("pendulum");
  b.AddLink("rod", -1, RevoluteJoint{Vector3::UnitX()}, Transform(),
            SpatialInertia(m, Vector3(0, 0, -l), Matrix3::Zero()));
  const Model model = b.Finalize().WithGravity(Vector3(0, 0, -g));
  const double q = 0.4, qd = -1.3, qdd = 2.1;
  const StateReport r = EvaluateState(model, VectorX::Constant(1, q), VectorX::Constant(1, qd),
                                      VectorX::Constant(1, qdd));
  ASSERT_EQ(r.tau.size(), 1);
  EXPECT_NEAR(r.tau[0], m * l * l * qdd + m * g * l * std::sin(q), 1e-10);
  ASSERT_EQ(r.links.size(), 1u);
  EXPECT_NEAR(r.links[0].rotation_vector.x(), q, 1e-12);
  EXPECT_NEAR(r.links[0].world.angular_velocity.x(), qd, 1e-12);
  EXPECT_NEAR(r.links[0].world.angular_acceleration.x(), qdd, 1e-12);
  std::ostringstream table;
  WriteStateTable(model, r, table);
  EXPECT_NE(table.str().find("link rod  (parent world"), std::string::npos);
  std::ostringstream json_text;
  JsonWriter json(&json_text);
  json.BeginObject();
  WriteStateReportMembers(model, "pendulum.urdf", r, &json);
  json.EndObject();
  EXPECT_NE(json_text.str().find("\"spec\":"), std::string::npos);
  EXPECT_NE(json_text.str().find("\"joints\":"), std::string::npos);
}

}  // namespace
}  // namespace motid
