// Residual reduction: the analytic Jacobian of a frame's root residual against central
// differences on random floating trees (coupled joints included) and the humanoid, and the
// reduction of the residuals that a smooth error of the coordinates creates on a trial whose
// loads are exactly those of its true motion.
#include "motid/dynamics/residual_reduction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "humanoid_trial.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/ident/base_parameters.h"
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
  VectorX q, qd, qdd;
  RandomIdentificationState(model, seed, &q, &qd, &qdd);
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

// The coordinates handed to the reduction carry a smooth 1 deg error, which leaves residuals;
// the correction removes most of them.
TEST(ResidualReduction, RemovesTheResidualsOfASmoothCoordinateError) {
  const Model model = MakeHumanoid();
  const ResidualReductionInput in = testing::HumanoidTrial(model, model, 81, 1.0, 4u);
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
