// The regressor against inverse dynamics: Y phi == tau for the model's own parameters, every
// column == the torques of a model whose only parameter is that one, the joint terms against
// their formulas, and no heap allocation per sample.
#include <cmath>

#include <gtest/gtest.h>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/ident/regressor.h"
#include "motid/model/builders.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/malloc_counter.h"
#include "motid/testing/random_state.h"
#include "motid/testing/test_models.h"

namespace motid {
namespace {

TEST(Regressor, TimesParametersEqualsInverseDynamics) {
  for (const Model& model : testing::MixedTestModels()) {
    RegressorData rd(model, {});
    Data d(model);
    const VectorX phi = StandardParameters(model, {});
    for (int seed = 1; seed <= 5; ++seed) {
      const testing::State s = testing::RandomState(model, seed);
      const VectorX tau = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
      const VectorX y_phi = ComputeRegressor(model, s.q, s.qd, s.qdd, &rd) * phi;
      EXPECT_LT((y_phi - tau).lpNorm<Eigen::Infinity>(), 1e-10 * std::max(1.0, tau.norm()))
          << model.name() << " seed " << seed;
    }
  }
}

// Coupled joints (tau = K(q)^T f): Y phi == tau on random trees that contain them.
TEST(Regressor, CoupledJointsTimesParametersEqualsInverseDynamics) {
  int with_coupled = 0;
  for (int seed = 1; seed <= 8; ++seed) {
    const Model model =
        MakeRandomTree(6, 300 + seed, {.free_base = seed % 2 == 0, .allow_coupled = true});
    for (int i = 0; i < model.num_links(); ++i)
      with_coupled += model.joint_type(i) == JointType::kCoupled;
    RegressorData rd(model, {});
    Data d(model);
    const VectorX phi = StandardParameters(model, {});
    const testing::State s = testing::RandomState(model, seed);
    const VectorX tau = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
    const VectorX y_phi = ComputeRegressor(model, s.q, s.qd, s.qdd, &rd) * phi;
    EXPECT_LT((y_phi - tau).lpNorm<Eigen::Infinity>(), 1e-10 * std::max(1.0, tau.norm()))
        << model.name();
  }
  EXPECT_GT(with_coupled, 4);
}

// Inverse dynamics is linear in the inertias, so column c of Y is the torque of the same tree
// with phi = e_c (not a physical inertia, but ModelBuilder accepts massless bodies).
TEST(Regressor, EachColumnIsInverseDynamicsOfAUnitParameterVector) {
  std::vector<Model> models = {MakeHumanoid()};
  for (int seed = 3; seed <= 6; ++seed)
    models.push_back(MakeRandomTree(7, seed, {.free_base = seed % 2 == 0, .allow_fixed = true}));
  for (const Model& model : models) {
    RegressorData rd(model, {});
    const testing::State s = testing::RandomState(model, 11);
    const MatrixX& Y = ComputeRegressor(model, s.q, s.qd, s.qdd, &rd);
    const int p = kParametersPerLink * model.num_links();
    ASSERT_EQ(Y.cols(), p);
    for (int c = 0; c < p; ++c) {
      const Model unit = ModelWithParameters(model, VectorX::Unit(p, c));
      Data d(unit);
      const VectorX tau = ComputeInverseDynamics(unit, s.q, s.qd, s.qdd, &d);
      EXPECT_LT((Y.col(c) - tau).lpNorm<Eigen::Infinity>(), 1e-10 * std::max(1.0, tau.norm()))
          << model.name() << " column " << c;
    }
  }
}

TEST(Regressor, JointTermsFollowTheirFormulas) {
  const Model model = MakeRandomTree(6, 4, {.free_base = true, .allow_fixed = true});
  RegressorOptions options{.viscous_friction = true,
                           .coulomb_friction = true,
                           .friction_offset = true,
                           .rotor_inertia = true,
                           .coulomb_velocity = 0.05};
  const std::vector<JointTerm> terms = JointTerms(model, options);
  int one_dof = 0;
  for (int i = 0; i < model.num_links(); ++i)
    one_dof +=
        model.joint_type(i) == JointType::kRevolute || model.joint_type(i) == JointType::kPrismatic;
  ASSERT_EQ(static_cast<int>(terms.size()), 4 * one_dof);
  ASSERT_GT(one_dof, 0);

  VectorX extra(terms.size());
  for (int k = 0; k < extra.size(); ++k) extra[k] = 0.1 * (k + 1);
  const VectorX phi = StandardParameters(model, options, extra);
  RegressorData rd(model, options);
  Data d(model);
  const testing::State s = testing::RandomState(model, 2);
  VectorX expected = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &d);
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const int c = terms[k].coordinate;
    switch (terms[k].kind) {
      case JointTermKind::kViscous:
        expected[c] += extra[k] * s.qd[c];
        break;
      case JointTermKind::kCoulomb:
        expected[c] += extra[k] * std::tanh(s.qd[c] / 0.05);
        break;
      case JointTermKind::kOffset:
        expected[c] += extra[k];
        break;
      case JointTermKind::kRotorInertia:
        expected[c] += extra[k] * s.qdd[c];
        break;
    }
  }
  const VectorX y_phi = ComputeRegressor(model, s.q, s.qd, s.qdd, &rd) * phi;
  EXPECT_LT((y_phi - expected).lpNorm<Eigen::Infinity>(), 1e-10 * expected.norm());

  const std::vector<std::string> names = RegressorColumnNames(model, options);
  ASSERT_EQ(static_cast<int>(names.size()), NumRegressorColumns(model, options));
  EXPECT_EQ(names[0], model.link(0).name + ".m");
  EXPECT_EQ(names[9], model.link(0).name + ".Izz");
  EXPECT_NE(names[kParametersPerLink * model.num_links()].find(".fv"), std::string::npos);
}

TEST(Regressor, ParametersRoundTripThroughInertia) {
  const SpatialInertia I(
      2.5, Vector3(0.1, -0.2, 0.3),
      (Matrix3() << 0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25).finished());
  const Eigen::Matrix<double, 10, 1> phi = InertiaToParameters(I);
  EXPECT_DOUBLE_EQ(phi[0], 2.5);
  EXPECT_NEAR(phi[3], 2.5 * 0.3, 1e-15);
  const SpatialInertia back = ParametersToInertia(phi);
  EXPECT_LT((back.Matrix() - I.Matrix()).norm(), 1e-14);
}

TEST(Regressor, BadOptionsAreErrors) {
  const Model model = MakeSerialRevoluteChain(3);
  testing::ExpectError([&] { RegressorData rd(model, {.coulomb_velocity = 0.0}); },
                       "coulomb_velocity");
  testing::ExpectError([&] { StandardParameters(model, {.viscous_friction = true}, VectorX(2)); },
                       "expected 3");
}

#if MOTID_MALLOC_COUNTER_AVAILABLE
TEST(Regressor, PerSampleEvaluationDoesNotAllocate) {
  const Model model = MakeHumanoid();
  RegressorData rd(model, {.viscous_friction = true, .coulomb_friction = true});
  const testing::State s = testing::RandomState(model, 1);
  ComputeRegressor(model, s.q, s.qd, s.qdd, &rd);
  testing::MallocCounter counter;
  ComputeRegressor(model, s.q, s.qd, s.qdd, &rd);
  EXPECT_EQ(counter.count(), 0);
}
#endif

}  // namespace
}  // namespace motid
