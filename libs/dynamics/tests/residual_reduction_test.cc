// Residual reduction: the analytic Jacobian of a frame's root residual against central
// differences on random floating trees (coupled joints included) and the humanoid, and the
// reduction of the residuals that a smooth error of the coordinates creates on a trial whose
// loads are exactly those of its true motion.
#include "motid/dynamics/residual_reduction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"

namespace motid {
namespace {

std::vector<ExternalWrench> RandomLoads(const Model& model, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<ExternalWrench> loads;
  for (int k = 0; k < 3; ++k) {
    ExternalWrench w;
    w.link = model.num_links() - 1 - k;
    w.force = 100.0 * Vector3(n(*rng), n(*rng), n(*rng));
    w.point = Vector3(n(*rng), n(*rng), n(*rng));
    w.moment = 10.0 * Vector3(n(*rng), n(*rng), n(*rng));
    w.in_link_frame = k == 2;  // one load carried by its link
    loads.push_back(w);
  }
  return loads;
}

double MaxRelativeError(const Model& model, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int nv = model.nv();
  VectorX q(nv), qd(nv), qdd(nv);
  for (int j = 0; j < nv; ++j) {
    q[j] = u(rng);
    qd[j] = u(rng);
    qdd[j] = u(rng);
  }
  VectorX time(11);
  for (int k = 0; k < 11; ++k) time[k] = 0.01 * k;
  ResidualReductionOptions o;
  o.knot_spacing = 0.03;
  const BSplineTrajectory spline = CorrectionSpline(time, nv, o);
  SampleWeights w = spline.MakeSampleWeights();
  spline.ComputeSampleWeights(0.047, &w);
  const FrameRootResidual term(model, q, qd, qdd, RandomLoads(model, &rng), w, o);
  MatrixX active(nv, term.width());
  for (int i = 0; i < active.size(); ++i) active.data()[i] = 0.1 * u(rng);
  Data d(model);
  Vector6 r;
  MatrixX J, Jn;
  term.Evaluate(active, &r, &J, &d);
  term.NumericJacobian(active, 1e-6, &Jn, &d);
  return (J - Jn).cwiseAbs().maxCoeff() / J.cwiseAbs().maxCoeff();
}

TEST(ResidualReduction, AnalyticJacobianMatchesCentralDifferences) {
  RandomTreeOptions o;
  o.free_base = true;
  o.allow_coupled = true;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Model model = MakeRandomTree(8, seed, o);
    EXPECT_LT(MaxRelativeError(model, seed), 1e-6) << "seed " << seed;
  }
  EXPECT_LT(MaxRelativeError(MakeHumanoid(), 9u), 1e-6);
}

// A smooth multi-sine trial of the humanoid; its loads are the root wrench of the true motion
// on the two feet, so the true coordinates have no residual. The coordinates handed to the
// reduction carry a smooth error, which leaves residuals; the correction removes most of them.
TEST(ResidualReduction, RemovesTheResidualsOfASmoothCoordinateError) {
  const Model model = MakeHumanoid();
  const int nv = model.nv(), T = 81;
  std::mt19937 rng(4u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorX amp(nv), freq(nv), phase(nv);
  for (int j = 0; j < nv; ++j) {
    amp[j] = j < 3 ? 0.03 : 0.4 * u(rng);
    freq[j] = 2.0 * M_PI * (0.5 + 0.5 * std::abs(u(rng)));
    phase[j] = M_PI * u(rng);
  }
  ResidualReductionInput in;
  in.time.resize(T);
  in.q.resize(T, nv);
  in.qd.resize(T, nv);
  in.qdd.resize(T, nv);
  in.rotational.assign(static_cast<std::size_t>(nv), true);
  for (int j = 0; j < 3; ++j) in.rotational[static_cast<std::size_t>(j)] = false;
  const int foot_l = model.FindLink("left_leg_link6"), foot_r = model.FindLink("right_leg_link6");
  Data d(model);
  for (int f = 0; f < T; ++f) {
    const double t = 0.01 * f;
    in.time[f] = t;
    VectorX q(nv), qd(nv), qdd(nv);
    for (int j = 0; j < nv; ++j) {
      const double s = freq[j] * t + phase[j];
      q[j] = amp[j] * std::sin(s);
      qd[j] = amp[j] * freq[j] * std::cos(s);
      qdd[j] = -amp[j] * freq[j] * freq[j] * std::sin(s);
    }
    q[2] += 0.95;
    const VectorX tau = ComputeInverseDynamics(model, q, qd, qdd, {}, &d);
    const Transform A = d.pose[0];
    const Vector3 force = A.R * tau.head<3>(), moment = A.R * tau.segment<3>(3);
    std::vector<ExternalWrench> loads(2);
    for (int side = 0; side < 2; ++side) {
      ExternalWrench& w = loads[static_cast<std::size_t>(side)];
      w.link = side == 0 ? foot_l : foot_r;
      w.point = d.pose[w.link].p;
      const double share = side == 0 ? 0.6 : 0.4;
      w.force = share * force;
      w.moment = share * (moment - (w.point - A.p).cross(force));
    }
    in.loads.push_back(loads);
    // The measured coordinates: a slow 1 deg error on the trunk and hip joints.
    const double a = M_PI / 180.0, w0 = 2.0 * M_PI * 1.2;
    for (int j = 3; j < 9; ++j) {
      q[j] += a * std::sin(w0 * t + 0.3);
      qd[j] += a * w0 * std::cos(w0 * t + 0.3);
      qdd[j] -= a * w0 * w0 * std::sin(w0 * t + 0.3);
    }
    in.q.row(f) = q.transpose();
    in.qd.row(f) = qd.transpose();
    in.qdd.row(f) = qdd.transpose();
  }
  ResidualReductionOptions o;
  o.max_iterations = 30;
  const ResidualReductionResult r = ReduceResiduals(model, in, o);
  auto rms = [](const Eigen::MatrixX3d& x) { return std::sqrt(x.squaredNorm() / x.rows()); };
  const double before = rms(r.force_before), after = rms(r.force_after);
  const double mbefore = rms(r.moment_before), mafter = rms(r.moment_after);
  std::cout << "residual force RMS " << before << " -> " << after << " N, moment " << mbefore
            << " -> " << mafter << " N m, " << r.message << "\n";
  EXPECT_GT(before, 5.0);
  EXPECT_LT(after, 0.2 * before);
  EXPECT_LT(mafter, 0.2 * mbefore);
  EXPECT_LT(r.change_rms.maxCoeff(), 3.0 * M_PI / 180.0);
}

TEST(ResidualReduction, RejectsBadInput) {
  const Model model = MakeHumanoid();
  ResidualReductionInput in;
  EXPECT_THROW(ReduceResiduals(model, in), Error);
  ResidualReductionOptions o;
  o.knot_spacing = -1.0;
  EXPECT_THROW(ReduceResiduals(model, in, o), Error);
  o = {};
  o.degree = 1;
  EXPECT_THROW(ReduceResiduals(model, in, o), Error);
  in.time = VectorX::LinSpaced(5, 0.0, 0.04);
  in.q = in.qd = in.qdd = MatrixX::Zero(5, model.nv());
  in.loads.resize(5);
  in.rotational.assign(static_cast<std::size_t>(model.nv()), true);
  in.q(2, 3) = std::nan("");
  EXPECT_THROW(ReduceResiduals(model, in), Error);
  const Model fixed = MakeSerialRevoluteChain(3, 1);
  EXPECT_THROW(ReduceResiduals(fixed, in), Error);
}

}  // namespace
}  // namespace motid
