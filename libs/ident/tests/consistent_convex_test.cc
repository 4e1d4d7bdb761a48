// The convex (ADMM) physically consistent fit against independent references: the exact answer
// when the data are consistent, the log-Cholesky fit's optimum and random consistent neighbours
// when the data ask for an impossible body.
#include "motid/ident/consistent_convex.h"

#include <gtest/gtest.h>

#include <random>

#include "motid/core/error.h"
#include "motid/ident/consistent.h"

namespace motid {
namespace {

struct Problem {
  MatrixX W;
  VectorX phi;  // consistent, 10 per link
};

// A random well-conditioned 200 x 30 system and three random consistent bodies.
Problem RandomProblem(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Problem pr;
  pr.W = MatrixX::NullaryExpr(200, 30, [&] { return n(rng); });
  pr.phi.resize(30);
  for (int l = 0; l < 3; ++l) {
    Vector10 theta;
    for (int k = 0; k < 10; ++k) theta[k] = 0.3 * n(rng);
    pr.phi.segment<10>(10 * l) = LogCholeskyToParameters(theta);
  }
  return pr;
}

double Cost(const Problem& pr, const VectorX& tau, const VectorX& phi) {
  return 0.5 * (pr.W * phi - tau).squaredNorm();
}

TEST(ConvexConsistent, ReturnsTheTruthWhenTheDataAreConsistent) {
  const Problem pr = RandomProblem(1u);
  const VectorX tau = pr.W * pr.phi;
  VectorX start = pr.phi;
  for (int l = 0; l < 3; ++l) start[10 * l] *= 1.5;
  const ConvexConsistentResult r = SolveConsistentConvex(pr.W, tau, 3, start);
  EXPECT_TRUE(r.converged);
  EXPECT_LT((r.phi - pr.phi).norm(), 1e-5 * pr.phi.norm()) << r.iterations;
}

TEST(ConvexConsistent, FindsTheConstrainedOptimumForAnImpossibleBody) {
  const Problem pr = RandomProblem(2u);
  VectorX bad = pr.phi;
  bad[10] = -1.0;  // link 1 asks for a negative mass
  bad[24] = -0.5;  // link 2 for an impossible moment of inertia
  const VectorX tau = pr.W * bad;
  const ConvexConsistentResult r = SolveConsistentConvex(pr.W, tau, 3, pr.phi);
  EXPECT_TRUE(r.converged);
  for (int l = 0; l < 3; ++l) EXPECT_TRUE(IsPhysicallyConsistent(r.phi.segment<10>(10 * l)));
  const double cost = Cost(pr, tau, r.phi);
  // The log-Cholesky fit of the same problem does not do better ...
  ConsistentOptions lc;
  lc.max_iterations = 2000;
  const ConsistentResult ref = SolveConsistent(pr.W, tau, 3, pr.phi, lc);
  EXPECT_LE(cost, Cost(pr, tau, ref.phi) * (1.0 + 1e-6) + 1e-9);
  // ... nor does any random consistent neighbour (the problem is convex: local is global).
  std::mt19937 rng(5u);
  std::normal_distribution<double> n(0.0, 1e-3);
  for (int trial = 0; trial < 200; ++trial) {
    VectorX other = r.phi;
    for (int l = 0; l < 3; ++l) {
      Vector10 theta = ParametersToLogCholesky(r.phi.segment<10>(10 * l));
      for (int k = 0; k < 10; ++k) theta[k] += n(rng);
      other.segment<10>(10 * l) = LogCholeskyToParameters(theta);
    }
    EXPECT_GE(Cost(pr, tau, other), cost * (1.0 - 1e-6));
  }
}

TEST(ConvexConsistent, RejectsBadInput) {
  const Problem pr = RandomProblem(3u);
  const VectorX tau = pr.W * pr.phi;
  EXPECT_THROW(SolveConsistentConvex(pr.W, tau.head(10), 3, pr.phi), Error);
  EXPECT_THROW(SolveConsistentConvex(pr.W, tau, 2, pr.phi), Error);
  EXPECT_THROW(SolveConsistentConvex(MatrixX::Zero(200, 30), tau, 3, pr.phi), Error);
  ConvexConsistentOptions o;
  o.eigenvalue_floor = 0.0;
  EXPECT_THROW(SolveConsistentConvex(pr.W, tau, 3, pr.phi, o), Error);
  VectorX nan_tau = tau;
  nan_tau[3] = std::nan("");
  EXPECT_THROW(SolveConsistentConvex(pr.W, nan_tau, 3, pr.phi), Error);
}

}  // namespace
}  // namespace motid
