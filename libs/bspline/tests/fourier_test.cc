// Finite Fourier series trajectories: the Swevers formula, derivatives in time and in the
// parameters, exact rest at both ends, coefficient round trips and argument checks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "motid/bspline/fourier_trajectory.h"
#include "motid/core/error.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/finite_difference.h"

namespace motid {
namespace {

constexpr double kPi = std::numbers::pi;

VectorX RandomVector(int n, std::mt19937_64& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorX v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

double RandomTime(const JointTrajectory& tr, std::mt19937_64& rng, double margin = 0.0) {
  std::uniform_real_distribution<double> u(tr.t_start() + margin, tr.t_end() - margin);
  return u(rng);
}

// The three kinds tested throughout: free; at rest over one and two whole periods; at rest over a
// span of 0.7 periods.
std::vector<FourierOptions> Variants(int dof, std::mt19937_64& rng) {
  FourierOptions free;
  free.dof = dof;
  free.num_harmonics = 5;
  free.base_frequency = 0.15 * kPi;
  free.t_start = 0.5;
  free.t_end = 20.5;
  FourierOptions periodic = free;
  periodic.rest_at_ends = true;
  periodic.start_position = RandomVector(dof, rng);
  periodic.base_frequency = 2.0 * kPi / 2.0;
  periodic.t_start = 0.0;
  periodic.t_end = 2.0;
  FourierOptions two_periods = periodic;
  two_periods.t_start = -1.0;
  two_periods.t_end = 3.0;
  FourierOptions partial = periodic;
  partial.t_end = 0.7 * 2.0;
  return {free, periodic, two_periods, partial};
}

VectorX Stacked(const JointTrajectory& tr, const VectorX& params, double t) {
  VectorX q, qd, qdd;
  tr.Evaluate(params, t, &q, &qd, &qdd);
  VectorX x(3 * tr.dof());
  x << q, qd, qdd;
  return x;
}

TEST(FourierTrajectory, FreeFormMatchesSweversFormula) {
  std::mt19937_64 rng(21);
  const FourierOptions o = Variants(3, rng)[0];
  const FourierTrajectory tr(o);
  const int L = o.num_harmonics;
  ASSERT_EQ(tr.parameters_per_joint(), 2 * L + 1);
  const VectorX params = RandomVector(tr.num_parameters(), rng);
  for (int s = 0; s < 20; ++s) {
    const double t = RandomTime(tr, rng), tau = t - o.t_start, w = o.base_frequency;
    VectorX q, qd, qdd;
    tr.Evaluate(params, t, &q, &qd, &qdd);
    for (int j = 0; j < 3; ++j) {
      const VectorX p = params.segment(j * (2 * L + 1), 2 * L + 1);
      double rq = p[0], rqd = 0.0, rqdd = 0.0;
      for (int l = 1; l <= L; ++l) {
        const double a = p[l], b = p[L + l];
        rq += a / (w * l) * std::sin(w * l * tau) - b / (w * l) * std::cos(w * l * tau);
        rqd += a * std::cos(w * l * tau) + b * std::sin(w * l * tau);
        rqdd += -a * w * l * std::sin(w * l * tau) + b * w * l * std::cos(w * l * tau);
      }
      EXPECT_NEAR(q[j], rq, 1e-12);
      EXPECT_NEAR(qd[j], rqd, 1e-12);
      EXPECT_NEAR(qdd[j], rqdd, 1e-12);
    }
  }
  EXPECT_EQ(tr.num_anchors(), 0);
  EXPECT_EQ(tr.Coefficients(params).row(1).transpose(), params.segment(2 * L + 1, 2 * L + 1));
}

TEST(FourierTrajectory, TimeDerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(22);
  const double e = 1e-6;
  for (const FourierOptions& o : Variants(2, rng)) {
    const FourierTrajectory tr(o);
    const VectorX params = RandomVector(tr.num_parameters(), rng);
    for (int s = 0; s < 20; ++s) {
      const double t = RandomTime(tr, rng, 2 * e);
      VectorX q, qd, qdd, qp, qdp, qm, qdm;
      tr.Evaluate(params, t, &q, &qd, &qdd);
      tr.Evaluate(params, t + e, &qp, &qdp, nullptr);
      tr.Evaluate(params, t - e, &qm, &qdm, nullptr);
      EXPECT_LT(motid::testing::MaxError((qp - qm) / (2 * e), qd), 1e-7);
      EXPECT_LT(motid::testing::MaxError((qdp - qdm) / (2 * e), qdd), 1e-7);
    }
  }
}

TEST(FourierTrajectory, ParameterJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(23);
  for (const FourierOptions& o : Variants(2, rng)) {
    const FourierTrajectory tr(o);
    const VectorX params = RandomVector(tr.num_parameters(), rng);
    for (int s = 0; s < 6; ++s) {
      const double t = s == 0 ? tr.t_start() : s == 1 ? tr.t_end() : RandomTime(tr, rng);
      const MatrixX numeric = motid::testing::CentralDifference(
          [&](const VectorX& a) { return Stacked(tr, a, t); }, params, 1e-4);
      EXPECT_LT(motid::testing::MaxError(tr.Jacobian(t), numeric), 1e-9);
    }
  }
}

TEST(FourierTrajectory, RestAtBothEndsHoldsExactly) {
  std::mt19937_64 rng(24);
  const std::vector<FourierOptions> variants = Variants(4, rng);
  for (int v = 1; v < 4; ++v) {
    const FourierOptions& o = variants[v];
    const FourierTrajectory tr(o);
    const int L = o.num_harmonics;
    EXPECT_EQ(tr.periodic_span(), v != 3);
    EXPECT_EQ(tr.parameters_per_joint(), v != 3 ? 2 * L - 2 : 2 * L - 4);
    EXPECT_EQ(tr.num_anchors(), 1);
    const MatrixX& N = tr.null_space_basis();
    ASSERT_EQ(N.rows(), 2 * L);
    EXPECT_LT((N.transpose() * N - MatrixX::Identity(N.cols(), N.cols())).norm(), 1e-13);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorX params = RandomVector(tr.num_parameters(), rng, 3.0);
      VectorX q, qd, qdd;
      tr.Evaluate(params, tr.t_start(), &q, &qd, &qdd);
      EXPECT_LT((q - o.start_position).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT(qdd.cwiseAbs().maxCoeff(), 1e-12);
      tr.Evaluate(params, tr.t_end(), &q, &qd, &qdd);
      EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-12) << "variant " << v;
      EXPECT_LT(qdd.cwiseAbs().maxCoeff(), 1e-12) << "variant " << v;
      // Whole periods come back to the start posture.
      if (v != 3) {
        EXPECT_LT((q - o.start_position).cwiseAbs().maxCoeff(), 1e-12);
      }
    }
  }
}

// Spans just off a whole number of periods get all four end conditions, which still hold to
// rounding although they nearly repeat the start ones.
TEST(FourierTrajectory, RestHoldsForSpansNearWholePeriods) {
  std::mt19937_64 rng(27);
  for (const double offset : {1e-11, 1e-8, 1e-5, 1e-2}) {
    FourierOptions o = Variants(3, rng)[1];
    o.t_end *= 1.0 + offset;
    const FourierTrajectory tr(o);
    EXPECT_FALSE(tr.periodic_span());
    EXPECT_EQ(tr.parameters_per_joint(), 2 * o.num_harmonics - 4);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorX params = RandomVector(tr.num_parameters(), rng, 3.0);
      VectorX q, qd, qdd;
      tr.Evaluate(params, tr.t_start(), &q, &qd, &qdd);
      EXPECT_LT((q - o.start_position).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT(qd.cwiseAbs().maxCoeff() + qdd.cwiseAbs().maxCoeff(), 1e-12);
      tr.Evaluate(params, tr.t_end(), &q, &qd, &qdd);
      EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-12) << "offset " << offset;
      EXPECT_LT(qdd.cwiseAbs().maxCoeff(), 1e-12) << "offset " << offset;
    }
  }
  FourierOptions exact = Variants(1, rng)[1];
  exact.t_end *= 1.0 + 1e-15;
  EXPECT_TRUE(FourierTrajectory(exact).periodic_span());
}

TEST(FourierTrajectory, CoefficientsRoundTrip) {
  std::mt19937_64 rng(25);
  for (const FourierOptions& o : Variants(3, rng)) {
    const FourierTrajectory tr(o);
    const VectorX params = RandomVector(tr.num_parameters(), rng);
    const MatrixX c = tr.Coefficients(params);
    ASSERT_EQ(c.cols(), 2 * o.num_harmonics + 1);
    EXPECT_LT((tr.ParametersFromCoefficients(c) - params).cwiseAbs().maxCoeff(), 1e-13);
    // The Swevers coefficients describe the same motion as a free series.
    FourierOptions free = o;
    free.rest_at_ends = false;
    const FourierTrajectory swevers(free);
    const VectorX free_params = swevers.ParametersFromCoefficients(c);
    for (int s = 0; s < 10; ++s) {
      const double t = RandomTime(tr, rng);
      EXPECT_LT((Stacked(tr, params, t) - Stacked(swevers, free_params, t)).cwiseAbs().maxCoeff(),
                1e-12);
    }
  }
}

using testing::ExpectError;

TEST(FourierTrajectory, RejectsBadArguments) {
  std::mt19937_64 rng(26);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<FourierOptions> variants = Variants(2, rng);
  auto make = [&](int v, auto edit) {
    FourierOptions o = variants[v];
    edit(o);
    return [o] { FourierTrajectory tr(o); };
  };
  ExpectError(make(0, [](FourierOptions& o) { o.num_harmonics = 0; }), "num_harmonics");
  ExpectError(make(0, [](FourierOptions& o) { o.base_frequency = 0.0; }), "base_frequency");
  ExpectError(make(0, [nan](FourierOptions& o) { o.base_frequency = nan; }), "base_frequency");
  ExpectError(make(0, [](FourierOptions& o) { o.t_end = o.t_start; }), "t_start < t_end");
  ExpectError(make(0, [nan](FourierOptions& o) { o.t_end = nan; }), "t_start < t_end");
  ExpectError(make(0, [](FourierOptions& o) { o.dof = 0; }), "dof");
  ExpectError(make(1, [](FourierOptions& o) { o.num_harmonics = 1; }),
              "num_harmonics >= 2 for a span of whole periods");
  ExpectError(make(3, [](FourierOptions& o) { o.num_harmonics = 2; }),
              "num_harmonics >= 3 for a span that is not whole periods");
  ExpectError(make(1, [](FourierOptions& o) { o.start_position.resize(3); }),
              "start_position has size 3");
  ExpectError(make(1, [nan](FourierOptions& o) { o.start_position[0] = nan; }),
              "start_position is not finite");
  EXPECT_NO_THROW(make(1, [](FourierOptions& o) { o.num_harmonics = 2; })());
  EXPECT_NO_THROW(make(3, [](FourierOptions& o) { o.num_harmonics = 3; })());

  const FourierTrajectory tr(variants[0]);
  VectorX q;
  ExpectError([&] { tr.Evaluate(VectorX::Zero(tr.num_parameters()), nan, &q, nullptr, nullptr); },
              "outside the span");
  ExpectError([&] { tr.Coefficients(VectorX::Zero(2)); }, "params has size 2");
  ExpectError([&] { tr.ParametersFromCoefficients(MatrixX::Zero(2, 3)); }, "expected 2 x 11");
}

}  // namespace
}  // namespace motid
