#include "motid/ident/natural_spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motid/core/error.h"
#include "motid/ident/coordinate_filter.h"

namespace motid {
namespace {

VectorX JitteredTimes(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  VectorX t(n);
  t[0] = -0.3;
  for (int i = 1; i < n; ++i) t[i] = t[i - 1] + 0.05 * u(rng);
  return t;
}

double Value(const NaturalSpline& s, double x, int d, int col = 0) {
  VectorX out(s.num_signals());
  s.Evaluate(x, d, out);
  return out[col];
}

class SplineDegrees : public ::testing::TestWithParam<int> {};

TEST_P(SplineDegrees, InterpolatesIsSmoothAndNaturalAtTheEnds) {
  const int degree = GetParam(), m = (degree + 1) / 2;
  const VectorX t = JitteredTimes(17, 3u);
  std::mt19937 rng(5u);
  std::normal_distribution<double> n(0.0, 1.0);
  MatrixX y(t.size(), 2);
  for (Eigen::Index i = 0; i < y.size(); ++i) y.data()[i] = n(rng);
  const NaturalSpline s(degree, t, y);
  ASSERT_EQ(s.num_signals(), 2);
  for (Eigen::Index i = 0; i < t.size(); ++i)
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(Value(s, t[i], 0, c), y(i, c), 1e-11) << i;
  // Derivatives 1 .. degree - 1 continuous at interior knots.
  const double eps = 1e-8;
  for (Eigen::Index i = 1; i + 1 < t.size(); ++i)
    for (int d = 1; d < degree; ++d) {
      const double left = Value(s, t[i] - eps, d), right = Value(s, t[i] + eps, d);
      EXPECT_NEAR(left, right, 1e-4 * (1.0 + std::abs(left))) << "knot " << i << " order " << d;
    }
  // Natural ends: derivatives m .. degree - 1 vanish.
  for (int d = m; d < degree; ++d) {
    EXPECT_NEAR(Value(s, t[0], d), 0.0, 1e-6 * std::pow(20.0, d)) << d;
    EXPECT_NEAR(Value(s, t[t.size() - 1], d), 0.0, 1e-6 * std::pow(20.0, d)) << d;
  }
  // Outside the range the ends are held.
  EXPECT_NEAR(Value(s, t[0] - 1.0, 0), y(0, 0), 1e-11);
}

TEST_P(SplineDegrees, ReproducesPolynomialsBelowHalfTheOrder) {
  const int degree = GetParam(), m = (degree + 1) / 2;
  const VectorX t = JitteredTimes(12, 9u);
  MatrixX y(t.size(), 1);
  // p(t) = 1 + 2t - 3t^2 truncated to degree m - 1.
  const double c[3] = {1.0, 2.0, -3.0};
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    y(i, 0) = 0.0;
    for (int k = 0; k < std::min(m, 3); ++k) y(i, 0) += c[k] * std::pow(t[i], k);
  }
  const NaturalSpline s(degree, t, y);
  for (double x = t[0]; x <= t[t.size() - 1]; x += 0.013) {
    double p = 0, dp = 0;
    for (int k = 0; k < std::min(m, 3); ++k) {
      p += c[k] * std::pow(x, k);
      if (k > 0) dp += k * c[k] * std::pow(x, k - 1);
    }
    EXPECT_NEAR(Value(s, x, 0), p, 1e-10);
    EXPECT_NEAR(Value(s, x, 1), dp, 1e-8);
  }
}

INSTANTIATE_TEST_SUITE_P(Degrees, SplineDegrees, ::testing::Values(1, 3, 5, 7));

// The classical natural cubic spline: second derivatives M from the tridiagonal system
// h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}), M_0 = M_n = 0.
TEST(NaturalSpline, CubicMatchesTheTextbookConstruction) {
  const VectorX t = JitteredTimes(11, 21u);
  const int n = static_cast<int>(t.size());
  VectorX y(n);
  for (int i = 0; i < n; ++i) y[i] = std::sin(3.0 * t[i]) + 0.2 * t[i] * t[i];
  MatrixX A = MatrixX::Zero(n, n);
  VectorX r = VectorX::Zero(n);
  A(0, 0) = A(n - 1, n - 1) = 1.0;
  for (int i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    A(i, i - 1) = h0;
    A(i, i) = 2.0 * (h0 + h1);
    A(i, i + 1) = h1;
    r[i] = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
  }
  const VectorX M = A.lu().solve(r);
  const NaturalSpline s(3, t, y);
  for (int i = 0; i + 1 < n; ++i) {
    const double h = t[i + 1] - t[i];
    for (double f : {0.0, 0.3, 0.77}) {
      const double x = t[i] + f * h, a = (t[i + 1] - x) / h, b = (x - t[i]) / h;
      const double want = a * y[i] + b * y[i + 1] +
                          ((a * a * a - a) * M[i] + (b * b * b - b) * M[i + 1]) * h * h / 6.0;
      EXPECT_NEAR(Value(s, x, 0), want, 1e-12);
      EXPECT_NEAR(Value(s, x, 2), a * M[i] + b * M[i + 1], 1e-9);
    }
  }
}

TEST(NaturalSpline, QuinticDifferentiatesASmoothSignal) {
  const int n = 121;
  const VectorX t = VectorX::LinSpaced(n, 0.0, 2.0);
  MatrixX y(n, 1);
  for (int i = 0; i < n; ++i) y(i, 0) = std::sin(2.0 * M_PI * t[i]);
  const NaturalSpline s(5, t, y);
  for (double x = 0.5; x <= 1.5; x += 0.0371) {
    const double w = 2.0 * M_PI;
    EXPECT_NEAR(Value(s, x, 1), w * std::cos(w * x), 1e-6);
    EXPECT_NEAR(Value(s, x, 2), -w * w * std::sin(w * x), 1e-4);
  }
}

TEST(NaturalSpline, RejectsBadInput) {
  const VectorX t = VectorX::LinSpaced(6, 0.0, 1.0);
  const MatrixX y = MatrixX::Ones(6, 1);
  EXPECT_THROW(NaturalSpline(4, t, y), Error);
  EXPECT_THROW(NaturalSpline(7, t, y), Error);  // 6 samples, 8 needed
  VectorX back = t;
  back[3] = back[2];
  EXPECT_THROW(NaturalSpline(3, back, y), Error);
  MatrixX bad = y;
  bad(2, 0) = NAN;
  EXPECT_THROW(NaturalSpline(3, t, bad), Error);
  EXPECT_THROW(NaturalSpline(3, t, MatrixX::Ones(5, 1)), Error);
}

// |H|^2 of the forward-backward third-order Butterworth at frequency f.
double ZeroPhaseGain(double f, double fc, double T) {
  const double r = std::tan(M_PI * f * T) / std::tan(M_PI * fc * T);
  return 1.0 / (1.0 + std::pow(r, 6));
}

TEST(CoordinateFilter, GainOfTheZeroPhaseButterworth) {
  const double T = 0.01, fc = 6.0;
  const int n = 4000;
  for (double f : {0.0, 2.0, 6.0, 10.0}) {
    MatrixX x(n, 1);
    for (int i = 0; i < n; ++i) x(i, 0) = f == 0.0 ? 3.0 : std::sin(2.0 * M_PI * f * i * T);
    const MatrixX y = LowpassThirdOrderZeroPhase(x, T, fc);
    const double g = ZeroPhaseGain(f, fc, T);
    for (int i = n / 4; i < 3 * n / 4; i += 37) EXPECT_NEAR(y(i, 0), g * x(i, 0), 2e-6) << f;
  }
  EXPECT_NEAR(ZeroPhaseGain(fc, fc, T), 0.5, 1e-15);
  EXPECT_THROW(LowpassThirdOrderZeroPhase(MatrixX::Ones(10, 1), T, 50.0), Error);
  EXPECT_THROW(LowpassThirdOrderZeroPhase(MatrixX::Ones(3, 1), T, 5.0), Error);
  EXPECT_THROW(LowpassThirdOrderZeroPhase(MatrixX::Ones(10, 1), 0.0, 5.0), Error);
}

TEST(CoordinateFilter, OddPaddingKeepsValuesAndSlopes) {
  VectorX t = VectorX::LinSpaced(5, 1.0, 1.4);
  MatrixX x(5, 1);
  x << 1, 2, 4, 7, 11;
  PadOddReflection(3, &t, &x);
  ASSERT_EQ(t.size(), 11);
  EXPECT_NEAR(t[0], 0.7, 1e-15);
  EXPECT_NEAR(t[10], 1.7, 1e-15);
  EXPECT_EQ(x(2, 0), 0.0);   // 2 * 1 - 2
  EXPECT_EQ(x(0, 0), -5.0);  // 2 * 1 - 7
  EXPECT_EQ(x(8, 0), 15.0);  // 2 * 11 - 7
  EXPECT_THROW(PadOddReflection(11, &t, &x), Error);
}

TEST(CoordinateFilter, ProcessedCoordinatesFollowASlowMotion) {
  const int n = 121;
  const VectorX t = VectorX::LinSpaced(n, 0.0, 2.0);
  MatrixX q(n, 2);
  for (int i = 0; i < n; ++i) {
    q(i, 0) = 0.4 * std::sin(1.3 * t[i]) + 0.1;
    q(i, 1) = -2.0 + 0.5 * t[i];
  }
  const NaturalSpline s = ProcessCoordinates(t, q);
  EXPECT_LT(s.first_time(), -0.9);  // padded by 60 samples
  VectorX v(2), a(2), x(2);
  for (double time = 0.2; time <= 1.8; time += 0.05) {
    s.Evaluate(time, 0, x);
    s.Evaluate(time, 1, v);
    s.Evaluate(time, 2, a);
    EXPECT_NEAR(x[0], 0.4 * std::sin(1.3 * time) + 0.1, 2e-4);
    EXPECT_NEAR(v[0], 0.52 * std::cos(1.3 * time), 2e-3);
    EXPECT_NEAR(a[0], -0.676 * std::sin(1.3 * time), 2e-2);
    EXPECT_NEAR(x[1], -2.0 + 0.5 * time, 1e-9);
    EXPECT_NEAR(v[1], 0.5, 1e-7);
  }
  VectorX uneven = t;
  uneven[5] += 0.001;
  VectorX backwards = t;
  backwards[5] = backwards[4];
  EXPECT_THROW(ProcessCoordinates(backwards, q), Error);
  VectorX bunched = t;
  bunched[5] = bunched[4] + 0.2 * (t[1] - t[0]);
  EXPECT_THROW(ProcessCoordinates(bunched, q), Error);
  CoordinateFilterOptions off;
  off.cutoff_hz = -1;
  const NaturalSpline raw = ProcessCoordinates(uneven, q, off);
  raw.Evaluate(uneven[5], 0, x);
  EXPECT_NEAR(x[0], q(5, 0), 1e-12);
}

// Times rounded to 1 ms (60 Hz written as 0, 0.017, 0.033, ...) are resampled at the smallest step
// before filtering: the result follows the motion as closely as with exact times.
TEST(CoordinateFilter, TimesRoundedToMillisecondsAreResampled) {
  const int n = 121;
  VectorX exact(n), rounded(n);
  MatrixX q_exact(n, 1), q_rounded(n, 1);
  for (int i = 0; i < n; ++i) {
    exact[i] = i / 60.0;
    rounded[i] = std::round(exact[i] * 1000.0) / 1000.0;
    q_exact(i, 0) = 0.4 * std::sin(1.3 * exact[i]);
    q_rounded(i, 0) = q_exact(i, 0);  // the value belongs to the exact time
  }
  const NaturalSpline a = ProcessCoordinates(exact, q_exact);
  const NaturalSpline b = ProcessCoordinates(rounded, q_rounded);
  VectorX xa(1), xb(1), va(1), vb(1);
  for (double time = 0.2; time <= 1.8; time += 0.05) {
    a.Evaluate(time, 0, xa);
    b.Evaluate(time, 0, xb);
    a.Evaluate(time, 1, va);
    b.Evaluate(time, 1, vb);
    // Rounding moves a sample by at most 0.5 ms: 0.52 rad/s * 0.5 ms = 2.6e-4 rad.
    EXPECT_NEAR(xb[0], 0.4 * std::sin(1.3 * time), 4e-4);
    EXPECT_NEAR(vb[0], va[0], 2e-2);
  }
}

}  // namespace
}  // namespace motid
