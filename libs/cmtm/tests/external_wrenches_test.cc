// Inverse dynamics with external wrenches: the torques they take off are their virtual power
// (tau is dual to psi), checked for every velocity direction; the free root's residual against
// Newton-Euler of the whole body; no heap allocation.
#include "motid/cmtm/external_wrenches.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/model/builders.h"
#include "motid/testing/malloc_counter.h"
#include "motid/testing/random_state.h"
#include "motid/testing/test_models.h"

namespace motid {
namespace {

std::vector<Model> ModelsWithCoupledJoints() {
  std::vector<Model> models = testing::MixedTestModels();
  for (int seed = 1; seed <= 4; ++seed)
    models.push_back(MakeRandomTree(
        8, 100 + seed, {.free_base = seed % 2 == 1, .allow_fixed = true, .allow_coupled = true}));
  return models;
}

std::vector<ExternalWrench> RandomWrenches(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> link(0, model.num_links() - 1);
  std::vector<ExternalWrench> w(4);
  for (ExternalWrench& e : w) {
    e.link = link(rng);
    e.force = 50.0 * Vector3(u(rng), u(rng), u(rng));
    e.point = Vector3(u(rng), u(rng), u(rng));
    e.moment = 5.0 * Vector3(u(rng), u(rng), u(rng));
  }
  w[1].link = w[0].link;  // two loads on one link
  return w;
}

// Power of the wrenches for the link twists in `d` (after forward kinematics): the force times
// the velocity of the link's material point at `point`, the couple times the angular velocity.
double Power(const Data& d, const std::vector<ExternalWrench>& wrenches) {
  double p = 0.0;
  for (const ExternalWrench& w : wrenches) {
    const Transform& A = d.pose[w.link];
    const Vector3 r = A.R.transpose() * (w.point - A.p);
    const Vector3 v = A.R * (d.v[w.link].head<3>() + d.v[w.link].tail<3>().cross(r));
    const Vector3 omega = A.R * d.v[w.link].tail<3>();
    p += w.force.dot(v) + w.moment.dot(omega);
  }
  return p;
}

TEST(ExternalWrenches, TorquesTakenOffAreTheVirtualPower) {
  for (const Model& model : ModelsWithCoupledJoints()) {
    const testing::State s = testing::RandomState(model, 11);
    const std::vector<ExternalWrench> wrenches = RandomWrenches(model, 3);
    Data d(model);
    const VectorX free = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
    const VectorX loaded = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, wrenches, &d);
    const VectorX taken = free - loaded;
    ASSERT_GT(taken.norm(), 1.0);
    // For each coordinate velocity direction e_j: psi(e_j) . taken == power of the wrenches.
    const VectorX zero = VectorX::Zero(model.nv());
    for (int j = 0; j < model.nv(); ++j) {
      ComputeForwardKinematics(model, s.q, VectorX::Unit(model.nv(), j), zero, &d);
      const double power = Power(d, wrenches);
      EXPECT_NEAR(d.psi.dot(taken), power, 1e-10 * (1.0 + std::abs(power)))
          << "coordinate " << j << " of a model with " << model.num_links() << " links";
    }
  }
}

TEST(ExternalWrenches, NoWrenchIsPlainInverseDynamics) {
  const Model model = MakeHumanoid();
  const testing::State s = testing::RandomState(model, 2);
  Data d(model);
  const VectorX a = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
  const VectorX b = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, {}, &d);
  EXPECT_LT((a - b).norm(), 1e-12 * a.norm());
}

// A body at rest on two feet: with the ground reactions that balance gravity, the free root
// needs nothing from outside.
TEST(ExternalWrenches, StandingStillNeedsNoResidual) {
  const Model model = MakeHumanoid();
  ASSERT_EQ(model.joint_type(0), JointType::kFree);
  const testing::State s = testing::RandomState(model, 4);
  const VectorX zero = VectorX::Zero(model.nv());
  Data d(model);
  ComputeForwardKinematics(model, s.q, zero, zero, &d);
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  for (int i = 0; i < model.num_links(); ++i) {
    const SpatialInertia& I = model.link(i).inertia;
    mass += I.mass();
    com += I.mass() * (d.pose[i].p + d.pose[i].R * I.com());
  }
  com /= mass;
  // Weight carried 30/70 by two links at points whose weighted mean lies below the COM.
  const Vector3 weight = -mass * model.gravity();
  const Vector3 offset(0.1, -0.2, 0.0);
  std::vector<ExternalWrench> w(2);
  w[0] = {model.num_links() - 1, 0.3 * weight, com + offset, Vector3::Zero()};
  w[1] = {model.num_links() / 2, 0.7 * weight, com - (0.3 / 0.7) * offset, Vector3::Zero()};
  const VectorX tau = ComputeInverseDynamics(model, s.q, zero, zero, w, &d);
  EXPECT_LT(tau.head<6>().norm(), 1e-9 * mass) << tau.head<6>().transpose();
}

TEST(ExternalWrenches, DoesNotAllocate) {
  const Model model = MakeRandomTree(10, 7, {.free_base = true, .allow_coupled = true});
  const testing::State s = testing::RandomState(model, 1);
  const std::vector<ExternalWrench> wrenches = RandomWrenches(model, 9);
  Data d(model);
  ComputeInverseDynamics(model, s.q, s.qd, s.qdd, wrenches, &d);
  testing::MallocCounter counter;
  ComputeInverseDynamics(model, s.q, s.qd, s.qdd, wrenches, &d);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {

// The q block of the torque Jacobian with external wrenches against central differences of
// inverse dynamics with them: world-fixed loads stay, link-fixed ones move with their links.
void CheckJacobianWithWrenches(JacobianVariables vars, bool with_mapped_joints) {
  std::vector<Model> models;
  if (with_mapped_joints) {
    models = testing::MixedTestModels();
  } else {
    for (int seed = 1; seed <= 6; ++seed)
      models.push_back(MakeRandomTree(8, 200 + seed,
                                      {.free_base = false,
                                       .allow_spherical = false,
                                       .allow_fixed = true,
                                       .allow_coupled = true}));
  }
  for (int seed = 1; seed <= 4 && with_mapped_joints; ++seed)
    models.push_back(MakeRandomTree(
        8, 300 + seed, {.free_base = seed % 2 == 0, .allow_fixed = true, .allow_coupled = true}));
  for (const Model& model : models) {
    const testing::State s = testing::RandomState(model, 21);
    std::vector<ExternalWrench> wrenches = RandomWrenches(model, 17);
    wrenches[2].in_link_frame = true;
    wrenches[3].in_link_frame = true;
    Data d(model);
    const int nv = model.nv();
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    MatrixX J(nv, 3 * nv);
    GetTorqueJacobian(model, &d, vars, J);
    MatrixX Jq = J.leftCols(nv);
    AddExternalWrenchTorqueJacobian(model, d, wrenches, vars, Jq);
    const double h = 1e-6;
    MatrixX fd(nv, nv);
    for (int c = 0; c < nv; ++c) {
      VectorX qp = s.q, qm = s.q;
      qp[c] += h;
      qm[c] -= h;
      const VectorX tp = ComputeInverseDynamics(model, qp, s.qd, s.qdd, wrenches, &d);
      const VectorX tm = ComputeInverseDynamics(model, qm, s.qd, s.qdd, wrenches, &d);
      fd.col(c) = (tp - tm) / (2 * h);
    }
    EXPECT_LT((Jq - fd).cwiseAbs().maxCoeff(), 1e-5 * (1.0 + fd.cwiseAbs().maxCoeff()))
        << "model with " << model.num_links() << " links:\n"
        << (Jq - fd).cwiseAbs().colwise().maxCoeff();
  }
}

TEST(ExternalWrenches, TorqueJacobianMatchesCentralDifferences) {
  CheckJacobianWithWrenches(JacobianVariables::kCoordinates, true);
}

TEST(ExternalWrenches, TangentEqualsCoordinatesForOneDofAndCoupledJoints) {
  CheckJacobianWithWrenches(JacobianVariables::kTangent, false);
}

}  // namespace
}  // namespace motid
