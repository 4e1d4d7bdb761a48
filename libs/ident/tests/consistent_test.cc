// Physically consistent estimation: the log-Cholesky map and its inverse, noise-free recovery of
// the base parameters from a wrong start, consistency when the data ask for a negative mass, and
// the prior holding the unidentifiable parameters.
#include <cmath>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "motid/ident/base_parameters.h"
#include "motid/ident/consistent.h"
#include "motid/ident/regressor.h"
#include "motid/model/builders.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/finite_difference.h"

namespace motid {
namespace {

TEST(LogCholesky, MapsOntoConsistentParametersAndBack) {
  for (int trial = 0; trial < 20; ++trial) {
    const Vector10 theta = Vector10::Random();
    const Vector10 phi = LogCholeskyToParameters(theta);
    EXPECT_TRUE(IsPhysicallyConsistent(phi));
    // J = U U^T by the definition.
    Matrix4 U;
    U << std::exp(theta[1]), theta[4], theta[6], theta[7],  //
        0, std::exp(theta[2]), theta[5], theta[8],          //
        0, 0, std::exp(theta[3]), theta[9],                 //
        0, 0, 0, 1;
    U *= std::exp(theta[0]);
    EXPECT_LT((PseudoInertia(phi) - U * U.transpose()).norm(), 1e-12 * (U * U.transpose()).norm());
    EXPECT_LT((ParametersToLogCholesky(phi) - theta).norm(), 1e-9);
  }
  Vector10 negative_mass = Vector10::Zero();
  negative_mass[0] = -1.0;
  EXPECT_FALSE(IsPhysicallyConsistent(negative_mass));
  testing::ExpectError([&] { ParametersToLogCholesky(negative_mass); }, "positive definite");
}

// The solver differentiates the map with Jets; they must agree with central differences.
TEST(LogCholesky, JetDerivativeMatchesCentralDifferences) {
  using Jet = ceres::Jet<double, 10>;
  for (int trial = 0; trial < 5; ++trial) {
    const Vector10 theta = 0.7 * Vector10::Random();
    Jet t[10], phi[10];
    for (int k = 0; k < 10; ++k) t[k] = Jet(theta[k], k);
    LogCholeskyToParameters(t, phi);
    MatrixX jet(10, 10);
    for (int k = 0; k < 10; ++k) jet.row(k) = phi[k].v.transpose();
    const MatrixX numeric = testing::CentralDifference(
        [](const VectorX& x) -> VectorX { return LogCholeskyToParameters(Vector10(x)); }, theta);
    EXPECT_LT(testing::MaxError(jet, numeric), 1e-7) << trial;
  }
}

// A consistent rigid body has a consistent pseudo-inertia (and the triangle inequalities).
TEST(LogCholesky, RigidBodiesAreConsistentAndImpossibleMomentsAreNot) {
  const SpatialInertia box(2.0, Vector3(0.1, 0.0, -0.2), Vector3(0.02, 0.03, 0.04).asDiagonal());
  EXPECT_TRUE(IsPhysicallyConsistent(InertiaToParameters(box)));
  // Principal moments (1, 1, 3) violate I1 + I2 >= I3: no mass distribution has them.
  const SpatialInertia bad(1.0, Vector3::Zero(), Vector3(1.0, 1.0, 3.0).asDiagonal());
  EXPECT_FALSE(IsPhysicallyConsistent(InertiaToParameters(bad)));
}

struct Problem {
  MatrixX W;
  VectorX phi;
  Model model;
};

Problem MakeProblem(const RegressorOptions& options) {
  const Model model = MakeSerialRevoluteChain(4, 5);
  VectorX extra = VectorX::Constant(NumRegressorColumns(model, options) - 40, 0.3);
  return {StackRandomRegressor(model, options, 60, 3), StandardParameters(model, options, extra),
          model};
}

TEST(Consistent, RecoversTheBaseParametersFromAWrongStart) {
  const RegressorOptions options{.viscous_friction = true};
  const Problem pr = MakeProblem(options);
  const VectorX tau = pr.W * pr.phi;
  const BaseParameters base = ComputeBaseParameters(pr.W, RegressorColumnNames(pr.model, options),
                                                    PreferredPivotOrder(pr.model, options));
  VectorX start = pr.phi;
  start.head(40) *= 1.5;
  start.tail(4).setZero();
  const ConsistentResult r = SolveConsistent(pr.W, tau, 4, start);
  const VectorX beta = base.ToBase(pr.phi);
  EXPECT_LT((base.ToBase(r.phi) - beta).norm(), 1e-5 * beta.norm()) << r.message;
  for (int l = 0; l < 4; ++l) EXPECT_TRUE(IsPhysicallyConsistent(r.phi.segment<10>(10 * l)));
  EXPECT_LT(r.final_cost, 1e-10 * r.initial_cost + 1e-14);
}

TEST(Consistent, StaysConsistentWhenTheDataAskForANegativeMass) {
  const Problem pr = MakeProblem({});
  VectorX phi_bad = pr.phi;
  phi_bad[30] = -2.0;  // link 3 mass
  const VectorX tau = pr.W * phi_bad;
  // A faint prior keeps the directions the data do not see away from the boundary.
  ConsistentOptions faint;
  faint.prior_weight = 1e-9;
  const ConsistentResult r = SolveConsistent(pr.W, tau, 4, pr.phi, faint);
  EXPECT_GT(r.phi[30], 0.0);
  for (int l = 0; l < 4; ++l)
    EXPECT_TRUE(IsPhysicallyConsistent(r.phi.segment<10>(10 * l)))
        << l << ": " << r.phi.segment<10>(10 * l).transpose() << " " << r.message;
  EXPECT_GT(r.final_cost, 1e-6);  // the data cannot be met exactly
}

TEST(Consistent, PriorHoldsTheUnidentifiableParameters) {
  const Problem pr = MakeProblem({});
  const VectorX tau = pr.W * pr.phi;
  VectorX prior = pr.phi;
  for (int l = 0; l < 4; ++l) prior[10 * l] *= 1.2;  // masses of the prior 20 % high
  ConsistentOptions weak;
  weak.prior_weight = 1e-6;
  const ConsistentResult with = SolveConsistent(pr.W, tau, 4, prior, weak);
  const BaseParameters base = ComputeBaseParameters(pr.W, RegressorColumnNames(pr.model, {}),
                                                    PreferredPivotOrder(pr.model, {}));
  // The data still decide the base parameters ...
  EXPECT_LT((base.ToBase(with.phi) - base.ToBase(pr.phi)).norm(),
            1e-3 * base.ToBase(pr.phi).norm());
  // ... and a parameter the data cannot see (link 0's mass on a fixed axis) keeps the prior.
  EXPECT_NEAR(with.phi[0], prior[0], 1e-3 * prior[0]);
}

TEST(Consistent, BadSizesAreErrors) {
  const Problem pr = MakeProblem({});
  testing::ExpectError(
      [&] { SolveConsistent(pr.W, VectorX::Zero(pr.W.rows()), 4, VectorX::Zero(3)); },
      "sizes do not match");
}

}  // namespace
}  // namespace motid
