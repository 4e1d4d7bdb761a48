// Estimation on simulated ground truth: torques from a known model plus noise; the base
// parameters must come back within their confidence bounds, WLS must find the per-joint noise,
// and bad systems are errors.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/QR>

#include "motid/ident/base_parameters.h"
#include "motid/ident/estimation.h"
#include "motid/ident/regressor.h"
#include "motid/model/builders.h"
#include "motid/testing/expect_error.h"

namespace motid {
namespace {

// A smooth multi-sine excitation with analytic velocity and acceleration.
void Excitation(int nv, double t, VectorX* q, VectorX* qd, VectorX* qdd) {
  q->setZero(nv);
  qd->setZero(nv);
  qdd->setZero(nv);
  for (int j = 0; j < nv; ++j)
    for (int l = 1; l <= 4; ++l) {
      const double w = 0.6 * l + 0.13 * j, a = 0.8 / l, ph = 0.7 * j + 1.3 * l;
      (*q)[j] += a * std::sin(w * t + ph);
      (*qd)[j] += a * w * std::cos(w * t + ph);
      (*qdd)[j] -= a * w * w * std::sin(w * t + ph);
    }
}

struct Simulated {
  MatrixX W;      // stacked standard regressor
  VectorX tau;    // noisy torques
  VectorX phi;    // true standard parameters
  VectorX sigma;  // true noise per joint
};

Simulated Simulate(const Model& model, const RegressorOptions& options, int samples,
                   std::uint64_t seed) {
  const int nv = model.nv();
  const int p = NumRegressorColumns(model, options);
  VectorX extra(p - kParametersPerLink * model.num_links());
  for (int k = 0; k < extra.size(); ++k) extra[k] = 0.2 + 0.05 * k;
  Simulated s{MatrixX(samples * nv, p), VectorX(samples * nv),
              StandardParameters(model, options, extra), VectorX(nv)};
  for (int j = 0; j < nv; ++j) s.sigma[j] = 0.02 * (j + 1);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  RegressorData rd(model, options);
  VectorX q, qd, qdd;
  for (int k = 0; k < samples; ++k) {
    Excitation(nv, 0.01 * k, &q, &qd, &qdd);
    s.W.middleRows(k * nv, nv) = ComputeRegressor(model, q, qd, qdd, &rd);
  }
  s.tau = s.W * s.phi;
  for (int r = 0; r < s.tau.size(); ++r) s.tau[r] += s.sigma[r % nv] * normal(rng);
  return s;
}

TEST(Estimation, BaseParametersComeBackWithinTheirConfidenceBounds) {
  const Model model = MakeSerialRevoluteChain(5, 4);
  const RegressorOptions options{.viscous_friction = true, .coulomb_friction = true};
  const BaseParameters base = ComputeBaseParameters(model, options, 80, 2);
  const Simulated sim = Simulate(model, options, 2000, 17);
  const VectorX beta_true = base.ToBase(sim.phi);
  const MatrixX Wb = base.BaseRegressor(sim.W);
  for (bool weighted : {false, true}) {
    const LeastSquaresResult r = SolveLeastSquares(Wb, sim.tau, model.nv(), {.weighted = weighted});
    ASSERT_EQ(r.beta.size(), base.rank());
    int outside_2sigma = 0;
    for (int k = 0; k < base.rank(); ++k) {
      EXPECT_LT(std::abs(r.beta[k] - beta_true[k]), 4.0 * r.std_dev[k])
          << base.expressions[k] << (weighted ? " (WLS)" : " (OLS)");
      outside_2sigma += std::abs(r.beta[k] - beta_true[k]) > 2.0 * r.std_dev[k];
    }
    // About 5 % of a Gaussian lies beyond 2 sigma; a wrong covariance shows here.
    EXPECT_LE(outside_2sigma, std::max(3, base.rank() / 5));
    EXPECT_GT(r.condition_number, 1.0);
    EXPECT_LT(r.relative_error, 0.05);
    for (int j = 0; j < model.nv(); ++j) {
      EXPECT_NEAR(r.channel_sigma[j], sim.sigma[j], 0.1 * sim.sigma[j]) << j;
      EXPECT_NEAR(r.rms_residual[j], sim.sigma[j], 0.1 * sim.sigma[j]) << j;
    }
  }
}

TEST(Estimation, WeightingShrinksTheSpreadWhenNoiseDiffersByJoint) {
  // Average the squared errors over several noise draws: WLS must not be worse than OLS.
  const Model model = MakeSerialRevoluteChain(3, 6);
  const BaseParameters base = ComputeBaseParameters(model, {}, 60, 2);
  double ols = 0.0, wls = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Simulated sim = Simulate(model, {}, 600, seed);
    // Make joint 1 far noisier than the others.
    std::mt19937_64 rng(seed + 100);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (Eigen::Index r = 0; r < sim.tau.size(); r += model.nv()) sim.tau[r] += 1.0 * normal(rng);
    const VectorX truth = base.ToBase(sim.phi);
    const MatrixX Wb = base.BaseRegressor(sim.W);
    ols += (SolveLeastSquares(Wb, sim.tau, model.nv()).beta - truth).squaredNorm();
    wls +=
        (SolveLeastSquares(Wb, sim.tau, model.nv(), {.weighted = true}).beta - truth).squaredNorm();
  }
  EXPECT_LT(wls, ols);
}

TEST(Estimation, ConditionNumberOfAKnownMatrix) {
  MatrixX W = MatrixX::Zero(4, 2);
  W(0, 0) = 3.0;
  W(1, 1) = 0.5;
  EXPECT_NEAR(ConditionNumber(W), 6.0, 1e-12);
  // Invariant under an orthogonal mixing of the rows.
  const MatrixX Q = Eigen::HouseholderQR<MatrixX>(MatrixX::Random(4, 4)).householderQ();
  EXPECT_NEAR(ConditionNumber(Q * W), 6.0, 1e-10);
}

TEST(Estimation, BadSystemsAreErrors) {
  const MatrixX W = MatrixX::Random(12, 3);
  testing::ExpectError([&] { SolveLeastSquares(W, VectorX::Zero(12), 5); }, "channels");
  testing::ExpectError([&] { SolveLeastSquares(W.topRows(3), VectorX::Zero(3), 3); },
                       "too few samples");
  MatrixX rank_deficient = W;
  rank_deficient.col(2) = 2.0 * W.col(0) - W.col(1);
  testing::ExpectError([&] { SolveLeastSquares(rank_deficient, VectorX::Ones(12), 3); },
                       "numerical rank 2");
  VectorX nan = VectorX::Ones(12);
  nan[4] = std::nan("");
  testing::ExpectError([&] { SolveLeastSquares(W, nan, 3); }, "non-finite");
}

}  // namespace
}  // namespace motid
