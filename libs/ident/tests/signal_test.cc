// Signal processing against closed forms: the Butterworth magnitude |H|^2 of zero-phase filtering
// on sinusoids, no phase shift, derivatives of sinusoids on irregular grids, resampling,
// decimation and trimming.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "motid/ident/signal.h"
#include "motid/testing/expect_error.h"

namespace motid {
namespace {

// |H(f)|^2 of the digital Butterworth low-pass (bilinear transform, pre-warped cutoff).
double ButterworthPowerGain(int order, double f, double fc, double fs) {
  const double r = std::tan(M_PI * f / fs) / std::tan(M_PI * fc / fs);
  return 1.0 / (1.0 + std::pow(r, 2 * order));
}

TEST(Signal, ZeroPhaseButterworthScalesSinusoidsByTheClosedFormGain) {
  const double fs = 1000.0, fc = 50.0;
  for (int order : {1, 2, 4, 5}) {
    const auto sections = DesignButterworthLowPass(order, fc, fs);
    for (double f : {5.0, 30.0, 50.0, 80.0}) {
      const int n = 4000;
      MatrixX x(n, 1);
      for (int i = 0; i < n; ++i) x(i, 0) = std::sin(2 * M_PI * f * i / fs + 0.3);
      const MatrixX y = FilterZeroPhase(sections, x);
      const double g = ButterworthPowerGain(order, f, fc, fs);
      double err = 0.0;
      for (int i = 1000; i < 3000; ++i) err = std::max(err, std::abs(y(i, 0) - g * x(i, 0)));
      EXPECT_LT(err, 2e-3) << "order " << order << " f " << f;
    }
  }
}

TEST(Signal, ForwardFilterPassesConstantsAndHasTheClosedFormAmplitude) {
  const auto sections = DesignButterworthLowPass(4, 20.0, 500.0);
  const MatrixX c = MatrixX::Constant(200, 2, 3.5);
  EXPECT_LT((FilterForward(sections, c) - c).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((FilterZeroPhase(sections, c) - c).cwiseAbs().maxCoeff(), 1e-12);
  // Causal filtering: amplitude sqrt(|H|^2) after the transient.
  const int n = 5000;
  MatrixX x(n, 1);
  for (int i = 0; i < n; ++i) x(i, 0) = std::sin(2 * M_PI * 15.0 * i / 500.0);
  const MatrixX y = FilterForward(sections, x);
  const double amplitude = y.bottomRows(2000).cwiseAbs().maxCoeff();
  EXPECT_NEAR(amplitude, std::sqrt(ButterworthPowerGain(4, 15.0, 20.0, 500.0)), 2e-3);
  testing::ExpectError([] { DesignButterworthLowPass(4, 300.0, 500.0); }, "half the sampling");
  testing::ExpectError([] { DesignButterworthLowPass(0, 10.0, 500.0); }, "order 0");
}

TEST(Signal, CentralDifferencesOfSinusoidsOnIrregularGrids) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  for (double h : {1e-2, 5e-3}) {
    const int n = static_cast<int>(2.0 / h);
    VectorX t(n);
    t[0] = 0.0;
    for (int i = 1; i < n; ++i) t[i] = t[i - 1] + h * jitter(rng);
    MatrixX x(n, 2);
    for (int i = 0; i < n; ++i) {
      x(i, 0) = std::sin(3.0 * t[i]);
      x(i, 1) = std::cos(2.0 * t[i]) + t[i] * t[i];  // a parabola is differentiated exactly
    }
    const MatrixX d = Differentiate(t, x);
    double err = 0.0, err_poly = 0.0;
    for (int i = 0; i < n; ++i) {
      err = std::max(err, std::abs(d(i, 0) - 3.0 * std::cos(3.0 * t[i])));
      err_poly = std::max(err_poly, std::abs(d(i, 1) - (-2.0 * std::sin(2.0 * t[i]) + 2 * t[i])));
    }
    // Second order: the error is a few (3 h)^2 with h up to 1.5 times the mean step.
    EXPECT_LT(err, 30.0 * h * h) << h;
    EXPECT_LT(err_poly, 30.0 * h * h) << h;
  }
  const VectorX t3 = (VectorX(3) << 0.0, 1.0, 1.0).finished();
  testing::ExpectError([&] { Differentiate(t3, MatrixX::Zero(3, 1)); }, "does not increase");
}

TEST(Signal, ResampleDecimateTrim) {
  VectorX t(5);
  t << 0.0, 0.1, 0.25, 0.3, 0.5;
  MatrixX x(5, 1);
  x.col(0) = 2.0 * t + VectorX::Constant(5, 1.0);  // linear: interpolation is exact
  VectorX tu;
  const MatrixX y = ResampleUniform(t, x, 20.0, &tu);
  ASSERT_EQ(tu.size(), 11);
  EXPECT_NEAR(tu[10], 0.5, 1e-12);
  for (int i = 0; i < tu.size(); ++i) EXPECT_NEAR(y(i, 0), 2.0 * tu[i] + 1.0, 1e-12);
  const MatrixX d = Decimate(y, 3);
  ASSERT_EQ(d.rows(), 4);
  EXPECT_EQ(d(1, 0), y(3, 0));
  const MatrixX tr = Trim(y, 2, 3);
  ASSERT_EQ(tr.rows(), 6);
  EXPECT_EQ(tr(0, 0), y(2, 0));
  testing::ExpectError([&] { Trim(y, 6, 5); }, "leaves nothing");
  testing::ExpectError([&] { Decimate(y, 0); }, "below 1");
}

}  // namespace
}  // namespace motid
