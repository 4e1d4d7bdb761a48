// Base parameters: W_base beta == W phi on states not used to find them, the known count and
// grouping of a planar 2R arm, and the rank against Eigen's own column-pivoting QR.
#include <gtest/gtest.h>

#include <Eigen/QR>

#include "motid/ident/base_parameters.h"
#include "motid/model/builders.h"
#include "motid/testing/random_state.h"
#include "motid/testing/test_models.h"

namespace motid {
namespace {

Model PlanarTwoLink(const Vector3& gravity) {
  ModelBuilder b("planar2r");
  const Matrix3 Ic = Vector3(0.01, 0.02, 0.03).asDiagonal();
  b.AddLink("link1", -1, RevoluteJoint{Vector3::UnitZ()}, Transform(),
            SpatialInertia(2.0, Vector3(0.15, 0.01, 0.0), Ic), "joint1");
  b.AddLink("link2", 0, RevoluteJoint{Vector3::UnitZ()},
            Transform(Matrix3::Identity(), Vector3(0.3, 0.0, 0.0)),
            SpatialInertia(1.0, Vector3(0.1, 0.02, 0.0), Ic), "joint2");
  b.SetGravity(gravity);
  return b.Finalize();
}

int EigenRank(const MatrixX& W) {
  Eigen::ColPivHouseholderQR<MatrixX> qr(W);
  qr.setThreshold(1e-9);
  return static_cast<int>(qr.rank());
}

TEST(BaseParameters, PlanarTwoLinkArmHasTheKnownBaseParameters) {
  // Gravity in the plane of motion: ZZ1 + l1^2 m2, MX1 + l1 m2, MY1, ZZ2, MX2, MY2.
  const BaseParameters vertical =
      ComputeBaseParameters(PlanarTwoLink(Vector3(0, -9.81, 0)), {}, 50, 3);
  EXPECT_EQ(vertical.rank(), 6);
  // Gravity along the joint axes has no torque: MX1 and MY1 drop out.
  const BaseParameters horizontal =
      ComputeBaseParameters(PlanarTwoLink(Vector3(0, 0, -9.81)), {}, 50, 3);
  EXPECT_EQ(horizontal.rank(), 4);
  bool found_zz1 = false, found_mx1 = false;
  for (const std::string& e : vertical.expressions) {
    found_zz1 = found_zz1 || e == "link1.Izz + 0.09*link2.m";
    found_mx1 = found_mx1 || e == "link1.mcx + 0.3*link2.m";
  }
  EXPECT_TRUE(found_zz1 && found_mx1) << ::testing::PrintToString(vertical.expressions);
}

TEST(BaseParameters, BaseRegressorReproducesTheTorquesOnNewStates) {
  std::vector<std::pair<Model, RegressorOptions>> cases = {
      {MakeSerialRevoluteChain(6, 3), {.viscous_friction = true, .coulomb_friction = true}},
      {MakeHumanoid(), {}},
      {MakeRandomTree(8, 5, {.free_base = true}), {.rotor_inertia = true}},
      {MakeRandomTree(8, 6, {.allow_fixed = true}), {.friction_offset = true}}};
  for (const auto& [model, options] : cases) {
    const int samples = 2 * NumRegressorColumns(model, options) / model.nv() + 20;
    const BaseParameters base = ComputeBaseParameters(model, options, samples, 7);
    const MatrixX W = StackRandomRegressor(model, options, 30, 99);
    const int p = NumRegressorColumns(model, options);
    EXPECT_EQ(base.rank(), EigenRank(StackRandomRegressor(model, options, samples, 8)))
        << model.name();
    for (int trial = 0; trial < 3; ++trial) {
      const VectorX phi = VectorX::Random(p);
      const VectorX tau = W * phi;
      const VectorX tau_base = base.BaseRegressor(W) * base.ToBase(phi);
      EXPECT_LT((tau_base - tau).lpNorm<Eigen::Infinity>(), 1e-8 * std::max(1.0, tau.norm()))
          << model.name();
      // A standard vector rebuilt from beta and other dependent values has the same torques.
      const VectorX phi2 = base.ToStandard(base.ToBase(phi), VectorX::Random(p));
      EXPECT_LT((W * phi2 - tau).lpNorm<Eigen::Infinity>(), 1e-8 * std::max(1.0, tau.norm()));
    }
  }
}

TEST(BaseParameters, ZeroColumnsAndExpressionsAreConsistent) {
  const Model model = MakeSerialRevoluteChain(4, 2);
  const BaseParameters base = ComputeBaseParameters(model, {}, 60, 2);
  const int p = base.num_standard();
  EXPECT_EQ(static_cast<int>(base.independent.size() + base.dependent.size() + base.zero.size()),
            p);
  ASSERT_EQ(static_cast<int>(base.expressions.size()), base.rank());
  // The fixed first link's mass never moves: a zero column.
  EXPECT_NE(std::find(base.zero.begin(), base.zero.end(), 0), base.zero.end());
  for (int k = 0; k < base.rank(); ++k)
    EXPECT_EQ(base.expressions[k].rfind(base.standard_names[base.independent[k]], 0), 0u);
}

}  // namespace
}  // namespace motid
