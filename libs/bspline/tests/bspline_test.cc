// Uniform B-spline trajectories: the basis against the Cox-de Boor recursion, partition of unity,
// derivatives in time and in the parameters, exact clamped ends, sparsity and argument checks.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/core/error.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/finite_difference.h"

namespace motid {
namespace {

using Clamp = BoundaryCondition;

// Reference basis by the Cox-de Boor recursion on the knots tau_k = t0 + (k - degree) h; for
// uniform knots the derivative is B'_{i,p} = (B_{i,p-1} - B_{i+1,p-1}) / h.
double CoxDeBoor(int i, int p, double t, double t0, double h, int degree) {
  const auto knot = [&](int k) { return t0 + (k - degree) * h; };
  if (p == 0) return (knot(i) <= t && t < knot(i + 1)) ? 1.0 : 0.0;
  const double left = (t - knot(i)) / (knot(i + p) - knot(i));
  const double right = (knot(i + p + 1) - t) / (knot(i + p + 1) - knot(i + 1));
  return left * CoxDeBoor(i, p - 1, t, t0, h, degree) +
         right * CoxDeBoor(i + 1, p - 1, t, t0, h, degree);
}

// d^order B_{i,p}(t) / dt^order for uniform knots.
double CoxDeBoorDerivative(int i, int p, int order, double t, double t0, double h, int degree) {
  if (order == 0) return CoxDeBoor(i, p, t, t0, h, degree);
  if (p == 0) return 0.0;
  return (CoxDeBoorDerivative(i, p - 1, order - 1, t, t0, h, degree) -
          CoxDeBoorDerivative(i + 1, p - 1, order - 1, t, t0, h, degree)) /
         h;
}

VectorX RandomVector(int n, std::mt19937_64& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorX v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

BSplineOptions MakeOptions(int dof, int degree, int num_bases, Clamp start, Clamp end,
                           std::mt19937_64& rng) {
  BSplineOptions o;
  o.dof = dof;
  o.degree = degree;
  o.num_bases = num_bases;
  o.spacing = 0.1;
  o.t_start = 0.3;
  o.start = start;
  o.end = end;
  if (start == Clamp::kClamped) o.start_position = RandomVector(dof, rng, 2.0);
  if (end == Clamp::kClamped) o.end_position = RandomVector(dof, rng, 2.0);
  return o;
}

double RandomTime(const JointTrajectory& tr, std::mt19937_64& rng, double margin = 0.0) {
  std::uniform_real_distribution<double> u(tr.t_start() + margin, tr.t_end() - margin);
  return u(rng);
}

VectorX Stacked(const JointTrajectory& tr, const VectorX& params, double t) {
  VectorX q, qd, qdd;
  tr.Evaluate(params, t, &q, &qd, &qdd);
  VectorX x(3 * tr.dof());
  x << q, qd, qdd;
  return x;
}

const Clamp kEnds[4][2] = {{Clamp::kFree, Clamp::kFree},
                           {Clamp::kClamped, Clamp::kClamped},
                           {Clamp::kClamped, Clamp::kFree},
                           {Clamp::kFree, Clamp::kClamped}};

TEST(BSplineBasis, MatchesCoxDeBoorRecursion) {
  std::mt19937_64 rng(1);
  for (int p = 1; p <= 7; ++p) {
    BSplineOptions o = MakeOptions(1, p, p + 6, Clamp::kFree, Clamp::kFree, rng);
    o.spacing = 0.3;
    o.t_start = -0.4;
    const BSplineTrajectory tr(o);
    double worst = 0.0;
    for (int s = 0; s < 60; ++s) {
      const double t = RandomTime(tr, rng);
      const MatrixX J = tr.Jacobian(t);  // free spline: parameter i is control point i
      for (int i = 0; i < o.num_bases; ++i) {
        for (int d = 0; d < 3; ++d) {
          const double ref = CoxDeBoorDerivative(i, p, d, t, o.t_start, o.spacing, p);
          const double scale = std::pow(o.spacing, d);  // compare in u-derivative units
          worst = std::max(worst, std::abs(J(d, i) - ref) * scale);
        }
      }
    }
    EXPECT_LT(worst, 1e-12) << "degree " << p;
  }
}

TEST(BSplineBasis, PartitionOfUnity) {
  std::mt19937_64 rng(2);
  for (int p = 1; p <= 15; ++p) {
    const BSplineTrajectory tr(MakeOptions(1, p, p + 5, Clamp::kFree, Clamp::kFree, rng));
    std::vector<double> times = {tr.t_start(), tr.t_end()};
    for (int k = 0; k <= 5; ++k) times.push_back(tr.knot(p + k));
    for (int s = 0; s < 40; ++s) times.push_back(RandomTime(tr, rng));
    SampleWeights w = tr.MakeSampleWeights();
    EXPECT_EQ(w.weights.rows(), p + 1);
    for (double t : times) {
      tr.ComputeSampleWeights(t, &w);
      const double tol = p <= 7 ? 1e-14 : 1e-10;
      EXPECT_NEAR(w.weights.col(0).sum(), 1.0, tol) << "degree " << p << " t " << t;
      EXPECT_NEAR(w.weights.col(1).sum() * tr.spacing(), 0.0, 10 * tol) << "degree " << p;
      EXPECT_NEAR(w.weights.col(2).sum() * tr.spacing() * tr.spacing(), 0.0, 100 * tol)
          << "degree " << p;
      EXPECT_GE(w.weights.col(0).minCoeff(), -tol) << "degree " << p;
    }
  }
}

TEST(BSplineTrajectory, TimeDerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(3);
  const double e = 1e-6;
  for (int p = 3; p <= 5; ++p) {
    for (const auto& ends : kEnds) {
      const BSplineTrajectory tr(MakeOptions(3, p, 14, ends[0], ends[1], rng));
      const VectorX params = RandomVector(tr.num_parameters(), rng);
      for (int s = 0; s < 20; ++s) {
        const double t = RandomTime(tr, rng, 2 * e);
        VectorX q, qd, qdd, qp, qdp, qm, qdm;
        tr.Evaluate(params, t, &q, &qd, &qdd);
        tr.Evaluate(params, t + e, &qp, &qdp, nullptr);
        tr.Evaluate(params, t - e, &qm, &qdm, nullptr);
        EXPECT_LT(motid::testing::MaxError((qp - qm) / (2 * e), qd), 1e-7) << "degree " << p;
        EXPECT_LT(motid::testing::MaxError((qdp - qdm) / (2 * e), qdd), 1e-7) << "degree " << p;
      }
    }
  }
}

TEST(BSplineTrajectory, ParameterJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(4);
  for (int p = 3; p <= 5; ++p) {
    for (const auto& ends : kEnds) {
      const BSplineTrajectory tr(MakeOptions(2, p, 12, ends[0], ends[1], rng));
      const VectorX params = RandomVector(tr.num_parameters(), rng);
      for (int s = 0; s < 8; ++s) {
        const double t = s == 0 ? tr.t_start() : s == 1 ? tr.t_end() : RandomTime(tr, rng);
        const MatrixX numeric = motid::testing::CentralDifference(
            [&](const VectorX& a) { return Stacked(tr, a, t); }, params, 1e-4);
        EXPECT_LT(motid::testing::MaxError(tr.Jacobian(t), numeric), 1e-9) << "degree " << p;
      }
    }
  }
}

TEST(BSplineTrajectory, ClampedEndsHoldExactly) {
  std::mt19937_64 rng(5);
  for (int p = 3; p <= 7; ++p) {
    for (const auto& ends : kEnds) {
      if (ends[0] == Clamp::kFree && ends[1] == Clamp::kFree) continue;
      const BSplineOptions o = MakeOptions(4, p, std::max(p + 3, 7) + 2, ends[0], ends[1], rng);
      const BSplineTrajectory tr(o);
      for (int trial = 0; trial < 5; ++trial) {
        const VectorX params = RandomVector(tr.num_parameters(), rng, 3.0);
        VectorX q, qd, qdd;
        if (ends[0] == Clamp::kClamped) {
          tr.Evaluate(params, tr.t_start(), &q, &qd, &qdd);
          EXPECT_LT((q - o.start_position).cwiseAbs().maxCoeff(), 1e-12) << "degree " << p;
          EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-12) << "degree " << p;
          EXPECT_LT(qdd.cwiseAbs().maxCoeff(), 1e-12) << "degree " << p;
        }
        if (ends[1] == Clamp::kClamped) {
          tr.Evaluate(params, tr.t_end(), &q, &qd, &qdd);
          EXPECT_LT((q - o.end_position).cwiseAbs().maxCoeff(), 1e-12) << "degree " << p;
          EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-12) << "degree " << p;
          EXPECT_LT(qdd.cwiseAbs().maxCoeff(), 1e-12) << "degree " << p;
        }
      }
    }
  }
}

// The smallest splines the checks allow still meet both ends exactly.
TEST(BSplineTrajectory, MinimalClampedSplines) {
  std::mt19937_64 rng(6);
  for (int p = 3; p <= 6; ++p) {
    const BSplineOptions o =
        MakeOptions(2, p, std::max(p + 3, 7), Clamp::kClamped, Clamp::kClamped, rng);
    const BSplineTrajectory tr(o);
    EXPECT_GE(tr.parameters_per_joint(), 1);
    const VectorX params = RandomVector(tr.num_parameters(), rng, 3.0);
    VectorX q0, qd0, qdd0, q1, qd1, qdd1;
    tr.Evaluate(params, tr.t_start(), &q0, &qd0, &qdd0);
    tr.Evaluate(params, tr.t_end(), &q1, &qd1, &qdd1);
    EXPECT_LT((q0 - o.start_position).norm() + qd0.norm() + qdd0.norm(), 1e-12) << p;
    EXPECT_LT((q1 - o.end_position).norm() + qd1.norm() + qdd1.norm(), 1e-12) << p;
    // One clamped end needs only a single span.
    for (const auto& ends : {kEnds[2], kEnds[3]}) {
      const BSplineOptions one = MakeOptions(2, p, p + 1, ends[0], ends[1], rng);
      const BSplineTrajectory single(one);
      EXPECT_EQ(single.parameters_per_joint(), p - 2);
      const VectorX a = RandomVector(single.num_parameters(), rng, 3.0);
      const bool at_start = ends[0] == Clamp::kClamped;
      VectorX q, qd, qdd;
      single.Evaluate(a, at_start ? single.t_start() : single.t_end(), &q, &qd, &qdd);
      const VectorX& target = at_start ? one.start_position : one.end_position;
      EXPECT_LT((q - target).norm() + qd.norm() + qdd.norm(), 1e-12) << p;
      EXPECT_LT(motid::testing::MaxError(
                    single.Jacobian(0.5 * (single.t_start() + single.t_end())),
                    motid::testing::CentralDifference(
                        [&](const VectorX& x) {
                          return Stacked(single, x, 0.5 * (single.t_start() + single.t_end()));
                        },
                        a, 1e-4)),
                1e-9);
    }
  }
}

TEST(BSplineTrajectory, CoefficientsReproduceTheSpline) {
  std::mt19937_64 rng(7);
  for (int p = 3; p <= 5; ++p) {
    for (const auto& ends : kEnds) {
      const BSplineOptions o = MakeOptions(3, p, 13, ends[0], ends[1], rng);
      const BSplineTrajectory tr(o);
      const VectorX params = RandomVector(tr.num_parameters(), rng);
      const MatrixX c = tr.Coefficients(params);
      ASSERT_EQ(c.rows(), 3);
      ASSERT_EQ(c.cols(), o.num_bases);
      EXPECT_EQ(tr.ParametersFromCoefficients(c), params);
      for (int s = 0; s < 10; ++s) {
        const double t = RandomTime(tr, rng);
        VectorX q;
        tr.Evaluate(params, t, &q, nullptr, nullptr);
        VectorX ref = VectorX::Zero(3);
        for (int i = 0; i < o.num_bases; ++i)
          ref += c.col(i) * CoxDeBoor(i, p, t, o.t_start, o.spacing, p);
        EXPECT_LT((q - ref).cwiseAbs().maxCoeff(), 1e-12) << "degree " << p;
      }
    }
  }
}

// Equal clamped ends and every free control point at that position: the spline stays at rest.
TEST(BSplineTrajectory, ConstantControlPointsGiveRest) {
  std::mt19937_64 rng(8);
  BSplineOptions o = MakeOptions(2, 5, 16, Clamp::kClamped, Clamp::kClamped, rng);
  o.end_position = o.start_position;
  const BSplineTrajectory tr(o);
  const MatrixX c = o.start_position.replicate(1, o.num_bases);
  const VectorX params = tr.ParametersFromCoefficients(c);
  EXPECT_LT((tr.Coefficients(params) - c).cwiseAbs().maxCoeff(), 1e-13);
  for (int s = 0; s < 20; ++s) {
    VectorX q, qd, qdd;
    tr.Evaluate(params, RandomTime(tr, rng), &q, &qd, &qdd);
    EXPECT_LT((q - o.start_position).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT(qdd.cwiseAbs().maxCoeff(), 1e-9);
  }
}

// Sec. V of the paper: 24 bases 0.1 s apart over a 2 s motion, clamped at both ends.
TEST(BSplineTrajectory, PaperExampleLayout) {
  EXPECT_EQ(BSplineNumBases(4, 0.0, 2.0, 0.1), 24);
  EXPECT_EQ(BSplineNumBases(3, 0.0, 2.0, 0.1), 23);
  EXPECT_EQ(BSplineNumBases(5, 0.0, 2.0, 0.1), 25);
  BSplineOptions o;  // the defaults are the paper's example
  o.dof = 15;
  o.start = o.end = Clamp::kClamped;
  o.start_position = VectorX::Zero(15);
  o.end_position = VectorX::Ones(15);
  const BSplineTrajectory tr(o);
  EXPECT_EQ(tr.degree(), 4);
  EXPECT_EQ(tr.num_bases(), 24);
  EXPECT_DOUBLE_EQ(tr.t_start(), 0.0);
  EXPECT_NEAR(tr.t_end(), 2.0, 1e-15);
  EXPECT_NEAR(tr.knot(0), -0.4, 1e-15);
  EXPECT_NEAR(tr.knot(4), 0.0, 1e-15);
  EXPECT_NEAR(tr.knot(24), 2.0, 1e-15);
  EXPECT_NEAR(tr.knot(28), 2.4, 1e-15);
  EXPECT_NEAR(tr.basis_center(0), -0.15, 1e-15);
  EXPECT_NEAR(tr.basis_center(23), 2.15, 1e-15);
  EXPECT_NEAR(tr.basis_center(12) - tr.basis_center(11), 0.1, 1e-15);
  EXPECT_EQ(tr.parameters_per_joint(), 18);
  EXPECT_EQ(tr.num_parameters(), 15 * 18);
  EXPECT_EQ(tr.support_width(), 5);
  EXPECT_EQ(tr.num_anchors(), 2);
  // The literal end times meet the conditions exactly, whatever the rounding of t_start + 20 h.
  std::mt19937_64 rng(11);
  const VectorX params = RandomVector(tr.num_parameters(), rng, 3.0);
  VectorX q, qd, qdd;
  tr.Evaluate(params, 0.0, &q, &qd, &qdd);
  EXPECT_LT((q - o.start_position).cwiseAbs().maxCoeff() + qd.cwiseAbs().maxCoeff() +
                qdd.cwiseAbs().maxCoeff(),
            1e-12);
  tr.Evaluate(params, 2.0, &q, &qd, &qdd);
  EXPECT_LT((q - o.end_position).cwiseAbs().maxCoeff() + qd.cwiseAbs().maxCoeff() +
                qdd.cwiseAbs().maxCoeff(),
            1e-12);
}

TEST(BSplineTrajectory, JacobianIsSparseAndJointMajor) {
  std::mt19937_64 rng(9);
  const BSplineTrajectory tr(MakeOptions(3, 4, 24, Clamp::kClamped, Clamp::kClamped, rng));
  const int npj = tr.parameters_per_joint();
  SampleWeights w = tr.MakeSampleWeights();
  for (int s = 0; s < 50; ++s) {
    const double t = s == 0 ? tr.t_start() : s == 1 ? tr.t_end() : RandomTime(tr, rng);
    tr.ComputeSampleWeights(t, &w);
    ASSERT_GE(w.first, 0);
    ASSERT_LE(w.first + tr.support_width(), npj);
    const MatrixX J = tr.Jacobian(t);
    for (int d = 0; d < 3; ++d) {
      for (int j = 0; j < 3; ++j) {
        for (int col = 0; col < tr.num_parameters(); ++col) {
          const int joint = col / npj, m = col % npj - w.first;
          const bool inside = joint == j && m >= 0 && m < tr.support_width();
          if (!inside) {
            EXPECT_EQ(J(d * 3 + j, col), 0.0);
          } else {
            EXPECT_EQ(J(d * 3 + j, col), w.weights(m, d));
          }
        }
      }
    }
  }
}

using testing::ExpectError;

TEST(BSplineTrajectory, RejectsBadArguments) {
  std::mt19937_64 rng(10);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto make = [&](auto edit) {
    BSplineOptions o = MakeOptions(2, 4, 24, Clamp::kClamped, Clamp::kClamped, rng);
    edit(o);
    return [o] { BSplineTrajectory tr(o); };
  };
  ExpectError(make([](BSplineOptions& o) { o.degree = 0; }), "degree must be in [1, 15]");
  ExpectError(make([](BSplineOptions& o) { o.degree = -2; }), "degree");
  ExpectError(make([](BSplineOptions& o) { o.degree = 16; }), "degree");
  ExpectError(make([](BSplineOptions& o) { o.degree = 2; }), "need degree >= 3");
  ExpectError(make([](BSplineOptions& o) { o.num_bases = 6; }), "num_bases >= max(degree + 3, 7)");
  ExpectError(make([](BSplineOptions& o) {
                o.start = o.end = Clamp::kFree;
                o.num_bases = 4;
              }),
              "num_bases must be >= degree + 1");
  ExpectError(make([](BSplineOptions& o) { o.spacing = 0.0; }), "spacing");
  ExpectError(make([](BSplineOptions& o) { o.spacing = -0.1; }), "spacing");
  ExpectError(make([nan](BSplineOptions& o) { o.spacing = nan; }), "spacing");
  ExpectError(make([nan](BSplineOptions& o) { o.t_start = nan; }), "t_start");
  ExpectError(make([](BSplineOptions& o) { o.dof = 0; }), "dof");
  ExpectError(make([](BSplineOptions& o) { o.start_position = VectorX::Zero(3); }),
              "start_position has size 3");
  ExpectError(make([nan](BSplineOptions& o) { o.end_position[1] = nan; }),
              "end_position is not finite");
  ExpectError(make([](BSplineOptions& o) { o.end_position.resize(0); }), "end_position");

  // A free spline accepts degrees 1 and 2 and the smallest basis count.
  BSplineOptions free = MakeOptions(1, 1, 2, Clamp::kFree, Clamp::kFree, rng);
  EXPECT_NO_THROW(BSplineTrajectory{free});
  std::string why;
  free.degree = 0;
  EXPECT_FALSE(free.IsValid(&why));
  EXPECT_NE(why.find("degree"), std::string::npos);

  const BSplineTrajectory tr(MakeOptions(2, 4, 24, Clamp::kClamped, Clamp::kClamped, rng));
  const VectorX params = VectorX::Zero(tr.num_parameters());
  VectorX q;
  ExpectError([&] { tr.Evaluate(params, nan, &q, nullptr, nullptr); }, "outside the span");
  ExpectError([&] { tr.Evaluate(params, tr.t_end() + 0.01, &q, nullptr, nullptr); },
              "outside the span");
  ExpectError([&] { tr.Evaluate(params, tr.t_start() - 0.01, &q, nullptr, nullptr); },
              "outside the span");
  ExpectError([&] { tr.Evaluate(VectorX::Zero(3), tr.t_start(), &q, nullptr, nullptr); },
              "params has size 3");
  ExpectError([&] { tr.Coefficients(VectorX::Zero(3)); }, "params has size 3");
  ExpectError([&] { tr.ParametersFromCoefficients(MatrixX::Zero(2, 3)); }, "expected 2 x 24");

  ExpectError([] { BSplineNumBases(4, 0.0, 2.05, 0.1); }, "not a whole number of spacings");
  ExpectError([] { BSplineNumBases(0, 0.0, 2.0, 0.1); }, "degree");
  ExpectError([] { BSplineNumBases(4, 0.0, 2.0, 0.0); }, "spacing");
  ExpectError([nan] { BSplineNumBases(4, 0.0, nan, 0.1); }, "t_start < t_end");
}

}  // namespace
}  // namespace motid
