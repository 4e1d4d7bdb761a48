// TrajectoryGrid over both trajectory kinds: agreement with pointwise evaluation, the chain rule
// against dense Jacobians and finite differences, fitting, and no allocation per sample.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/fourier_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/core/error.h"
#include "motid/testing/finite_difference.h"
#include "motid/testing/malloc_counter.h"

namespace motid {
namespace {

VectorX RandomVector(int n, std::mt19937_64& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorX v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

MatrixX RandomMatrix(int rows, int cols, std::mt19937_64& rng) {
  MatrixX m(rows, cols);
  for (int j = 0; j < cols; ++j) m.col(j) = RandomVector(rows, rng);
  return m;
}

// The trajectories every grid test runs on: the paper's clamped quartic spline, a free cubic, a
// clamped quintic, a free Fourier series and the rest-to-rest Fourier form.
std::vector<std::unique_ptr<JointTrajectory>> Trajectories(int dof, std::mt19937_64& rng) {
  std::vector<std::unique_ptr<JointTrajectory>> out;
  BSplineOptions paper;
  paper.dof = dof;
  paper.start = paper.end = BoundaryCondition::kClamped;
  paper.start_position = RandomVector(dof, rng);
  paper.end_position = RandomVector(dof, rng);
  out.push_back(std::make_unique<BSplineTrajectory>(paper));
  BSplineOptions cubic = paper;
  cubic.degree = 3;
  cubic.num_bases = 23;
  cubic.start = cubic.end = BoundaryCondition::kFree;
  out.push_back(std::make_unique<BSplineTrajectory>(cubic));
  BSplineOptions quintic = paper;
  quintic.degree = 5;
  quintic.num_bases = 25;
  out.push_back(std::make_unique<BSplineTrajectory>(quintic));
  FourierOptions fourier;
  fourier.dof = dof;
  fourier.num_harmonics = 5;
  fourier.base_frequency = 2.0 * std::numbers::pi / 2.0;
  fourier.t_end = 2.0;
  out.push_back(std::make_unique<FourierTrajectory>(fourier));
  fourier.rest_at_ends = true;
  fourier.start_position = RandomVector(dof, rng);
  out.push_back(std::make_unique<FourierTrajectory>(fourier));
  return out;
}

TEST(UniformTimes, CoversTheSpan) {
  const VectorX t = UniformTimes(0.0, 2.0, 2001);
  ASSERT_EQ(t.size(), 2001);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_EQ(t[2000], 2.0);
  EXPECT_NEAR(t[1000], 1.0, 1e-15);
  EXPECT_NEAR(t[1] - t[0], 1e-3, 1e-15);
  EXPECT_THROW(UniformTimes(0.0, 2.0, 1), Error);
  EXPECT_THROW(UniformTimes(2.0, 2.0, 10), Error);
  EXPECT_THROW(UniformTimes(0.0, std::numeric_limits<double>::quiet_NaN(), 10), Error);
}

TEST(TrajectoryGrid, MatchesPointwiseEvaluation) {
  std::mt19937_64 rng(31);
  for (const auto& tr : Trajectories(3, rng)) {
    const TrajectoryGrid grid(*tr, 301);
    ASSERT_EQ(grid.num_parameters(), tr->num_parameters());
    const VectorX params = RandomVector(tr->num_parameters(), rng);
    MatrixX Q, Qd, Qdd;
    grid.Evaluate(params, &Q, &Qd, &Qdd);
    ASSERT_EQ(Q.rows(), 301);
    ASSERT_EQ(Q.cols(), 3);
    SampleWeights w = tr->MakeSampleWeights();
    for (int k = 0; k < grid.num_samples(); ++k) {
      VectorX q, qd, qdd, gq, gqd, gqdd;
      tr->Evaluate(params, grid.times()[k], &q, &qd, &qdd);
      grid.EvaluateSample(params, k, &gq, &gqd, &gqdd);
      EXPECT_LT((Q.row(k).transpose() - q).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((Qd.row(k).transpose() - qd).cwiseAbs().maxCoeff(), 1e-11);
      EXPECT_LT((Qdd.row(k).transpose() - qdd).cwiseAbs().maxCoeff(), 1e-10);
      EXPECT_EQ(gq, Q.row(k).transpose());
      EXPECT_EQ(gqdd, Qdd.row(k).transpose());
      tr->ComputeSampleWeights(grid.times()[k], &w);
      EXPECT_EQ(grid.first(k), w.first);
      EXPECT_EQ(MatrixX(grid.weights(k)), MatrixX(w.weights));
    }
  }
}

TEST(TrajectoryGrid, GradientMatchesDenseJacobians) {
  std::mt19937_64 rng(32);
  for (const auto& tr : Trajectories(2, rng)) {
    const TrajectoryGrid grid(*tr, 57);
    const int n = grid.num_samples(), dof = tr->dof();
    const MatrixX gq = RandomMatrix(n, dof, rng), gqd = RandomMatrix(n, dof, rng),
                  gqdd = RandomMatrix(n, dof, rng);
    VectorX expected = VectorX::Zero(tr->num_parameters());
    VectorX expected_q_only = expected;
    for (int k = 0; k < n; ++k) {
      const MatrixX J = tr->Jacobian(grid.times()[k]);
      VectorX g(3 * dof);
      g << gq.row(k).transpose(), gqd.row(k).transpose(), gqdd.row(k).transpose();
      expected += J.transpose() * g;
      expected_q_only += J.topRows(dof).transpose() * gq.row(k).transpose();
    }
    VectorX grad = VectorX::Ones(tr->num_parameters());
    grid.AccumulateGradient(gq, gqd, gqdd, &grad);
    EXPECT_LT((grad - VectorX::Ones(grad.size()) - expected).cwiseAbs().maxCoeff(),
              1e-10 * std::max(1.0, expected.cwiseAbs().maxCoeff()));
    VectorX grad_q = VectorX::Zero(tr->num_parameters());
    grid.AccumulateGradient(gq, MatrixX(), MatrixX(), &grad_q);
    EXPECT_LT((grad_q - expected_q_only).cwiseAbs().maxCoeff(), 1e-12);
    VectorX grad_samples = VectorX::Zero(tr->num_parameters());
    VectorX grad_weights = VectorX::Zero(tr->num_parameters());
    SampleWeights w = tr->MakeSampleWeights();
    for (int k = 0; k < n; ++k) {
      grid.AccumulateSampleGradient(k, gq.row(k).transpose(), gqd.row(k).transpose(),
                                    gqdd.row(k).transpose(), &grad_samples);
      tr->ComputeSampleWeights(grid.times()[k], &w);
      tr->AccumulateSampleGradient(w, gq.row(k).transpose(), gqd.row(k).transpose(),
                                   gqdd.row(k).transpose(), &grad_weights);
    }
    EXPECT_LT((grad_samples - expected).cwiseAbs().maxCoeff(),
              1e-10 * std::max(1.0, expected.cwiseAbs().maxCoeff()));
    EXPECT_LT((grad_weights - expected).cwiseAbs().maxCoeff(),
              1e-10 * std::max(1.0, expected.cwiseAbs().maxCoeff()));
  }
}

// A smooth cost of the whole motion, c = sum_k sum_j sin(q) + qd^2 / 2 + qdd^2 / 200: its gradient
// by the grid's chain rule against central differences in the parameters.
TEST(TrajectoryGrid, ChainRuleMatchesFiniteDifferences) {
  std::mt19937_64 rng(33);
  for (const auto& tr : Trajectories(2, rng)) {
    const TrajectoryGrid grid(*tr, 201);
    auto cost = [&](const VectorX& a) {
      MatrixX Q, Qd, Qdd;
      grid.Evaluate(a, &Q, &Qd, &Qdd);
      VectorX c(1);
      c[0] = Q.array().sin().sum() + 0.5 * Qd.squaredNorm() + Qdd.squaredNorm() / 200.0;
      return c;
    };
    const VectorX params = RandomVector(tr->num_parameters(), rng, 0.5);
    MatrixX Q, Qd, Qdd;
    grid.Evaluate(params, &Q, &Qd, &Qdd);
    VectorX grad = VectorX::Zero(tr->num_parameters());
    grid.AccumulateGradient(Q.array().cos().matrix(), Qd, Qdd / 100.0, &grad);
    const MatrixX numeric = motid::testing::CentralDifference(cost, params, 1e-6);
    EXPECT_LT(motid::testing::MaxError(grad.transpose(), numeric), 1e-6);
  }
}

TEST(TrajectoryGrid, FitRecoversParameters) {
  std::mt19937_64 rng(34);
  for (const auto& tr : Trajectories(3, rng)) {
    const TrajectoryGrid grid(*tr, 400);
    const VectorX params = RandomVector(tr->num_parameters(), rng);
    MatrixX Q;
    grid.Evaluate(params, &Q, nullptr, nullptr);
    const VectorX fitted = grid.FitPositions(Q);
    EXPECT_LT((fitted - params).cwiseAbs().maxCoeff(), 1e-8);
  }
  const auto trs = Trajectories(2, rng);
  const TrajectoryGrid sparse(*trs[0], 5);
  EXPECT_THROW(sparse.FitPositions(MatrixX::Zero(5, 2)), Error);
  const TrajectoryGrid grid(*trs[0], 100);
  EXPECT_THROW(grid.FitPositions(MatrixX::Zero(100, 3)), Error);
}

TEST(TrajectoryGrid, RejectsBadArguments) {
  std::mt19937_64 rng(35);
  const auto trs = Trajectories(2, rng);
  const JointTrajectory& tr = *trs[0];
  VectorX times = UniformTimes(tr.t_start(), tr.t_end(), 10);
  times[3] = tr.t_end() + 0.5;
  EXPECT_THROW(TrajectoryGrid(tr, times), Error);
  times[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TrajectoryGrid(tr, times), Error);
  EXPECT_THROW(TrajectoryGrid(tr, VectorX()), Error);
  const TrajectoryGrid grid(tr, 10);
  MatrixX Q;
  EXPECT_THROW(grid.Evaluate(VectorX::Zero(3), &Q, nullptr, nullptr), Error);
  VectorX grad = VectorX::Zero(tr.num_parameters());
  EXPECT_THROW(grid.AccumulateGradient(MatrixX::Zero(9, 2), MatrixX(), MatrixX(), &grad), Error);
  VectorX short_grad = VectorX::Zero(2);
  EXPECT_THROW(grid.AccumulateGradient(MatrixX(), MatrixX(), MatrixX(), &short_grad), Error);
  VectorX q;
  EXPECT_THROW(grid.EvaluateSample(VectorX::Zero(tr.num_parameters()), 10, &q, nullptr, nullptr),
               Error);
  // Times rounded just past the span are clamped, not rejected.
  times[3] = tr.t_end() * (1.0 + 1e-14);
  EXPECT_NO_THROW(TrajectoryGrid(tr, times));
}

#if MOTID_MALLOC_COUNTER_AVAILABLE
// 2000 samples of the 2 s motion: once the grid and the outputs exist, evaluating and
// back-propagating allocate nothing, for both kinds.
TEST(TrajectoryGrid, NoAllocationPerSample) {
  std::mt19937_64 rng(36);
  for (const auto& tr : Trajectories(7, rng)) {
    const TrajectoryGrid grid(*tr, 2000);
    const int n = grid.num_samples(), dof = tr->dof();
    const VectorX params = RandomVector(tr->num_parameters(), rng);
    MatrixX Q(n, dof), Qd(n, dof), Qdd(n, dof);
    const MatrixX gq = RandomMatrix(n, dof, rng), gqd = RandomMatrix(n, dof, rng),
                  gqdd = RandomMatrix(n, dof, rng);
    VectorX grad = VectorX::Zero(tr->num_parameters());
    VectorX q(dof), qd(dof), qdd(dof), sq(dof), sqd(dof), sqdd(dof);
    const MatrixX empty;
    SampleWeights w = tr->MakeSampleWeights();
    double checksum = 0.0;
    {
      const motid::testing::MallocCounter counter;
      grid.Evaluate(params, &Q, &Qd, &Qdd);
      grid.AccumulateGradient(gq, gqd, gqdd, &grad);
      grid.AccumulateGradient(gq, empty, empty, &grad);
      for (int k = 0; k < n; ++k) {
        grid.EvaluateSample(params, k, &q, &qd, &qdd);
        sq = gq.row(k).transpose();
        sqd = gqd.row(k).transpose();
        sqdd = gqdd.row(k).transpose();
        grid.AccumulateSampleGradient(k, sq, sqd, sqdd, &grad);
        tr->ComputeSampleWeights(grid.times()[k], &w);
        tr->Evaluate(params, w, &q, &qd, &qdd);
        tr->AccumulateSampleGradient(w, sq, sqd, sqdd, &grad);
        checksum += q[0];
      }
      EXPECT_EQ(counter.count(), 0);
    }
    EXPECT_TRUE(std::isfinite(checksum + Q.sum() + grad.sum()));
  }
}
#endif

}  // namespace
}  // namespace motid
