// DesignExcitation(model, options), the whole pipeline: the samples it returns against inverse
// dynamics of the model at the designed trajectory, the limits it reports against a direct check
// of the samples, the designed criterion against the baseline, the gradient check, and bad options.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/excite/design_excitation.h"
#include "motid/model/builders.h"
#include "motid/testing/expect_error.h"

namespace motid {
namespace {

DesignExcitationOptions Serial3Options(const Model& model) {
  DesignExcitationOptions o;
  o.regressor.viscous_friction = true;
  o.trajectory.duration = 4.0;
  o.trajectory.harmonics = 3;
  o.trajectory.start_position = VectorX::Constant(model.nv(), 0.2);
  o.q_lower = VectorX::Constant(model.nv(), -1.5);
  o.q_upper = VectorX::Constant(model.nv(), 1.8);
  o.qd_max = VectorX::Constant(model.nv(), 2.0);
  o.tau_max = VectorX::Constant(model.nv(), 60.0);
  o.design.num_starts = 2;
  o.design.num_baseline = 8;
  o.design.max_iterations = 30;
  o.design.num_threads = 1;
  return o;
}

TEST(DesignExcitationPipeline, SamplesLimitsAndCriterion) {
  const Model model = MakeSerialRevoluteChain(3, 5);
  const DesignExcitationOptions options = Serial3Options(model);
  int lines = 0;
  DesignExcitationOptions with_progress = options;
  with_progress.progress = [&](const std::string&) { ++lines; };
  const DesignExcitationResult r = DesignExcitation(model, with_progress);
  EXPECT_EQ(lines, 2);
  const int nv = model.nv();
  ASSERT_EQ(r.output_times.size(), 401);  // 4 s at 100 Hz, both ends
  ASSERT_EQ(r.q.rows(), r.output_times.size());
  ASSERT_EQ(r.q.cols(), nv);
  // The torques are those of inverse dynamics at the sampled motion.
  Data data(model);
  for (Eigen::Index k = 0; k < r.q.rows(); k += 50) {
    const VectorX tau = ComputeInverseDynamics(
        model, r.q.row(k).transpose(), r.qd.row(k).transpose(), r.qdd.row(k).transpose(), &data);
    EXPECT_LT((tau - r.tau.row(k).transpose()).norm(), 1e-9 * (1.0 + tau.norm())) << k;
  }
  // At rest at both ends, at the start posture.
  EXPECT_LT((r.q.row(0).transpose() - options.trajectory.start_position).norm(), 1e-9);
  EXPECT_LT(r.qd.row(0).norm() + r.qd.row(r.qd.rows() - 1).norm(), 1e-9);
  // Every reported limit is met, and the samples agree with the reported velocity margins.
  ASSERT_EQ(r.limits.size(), r.limit_names.size());
  EXPECT_EQ(static_cast<int>(r.limits.size()), r.num_limit_terms);
  for (const TermReport& t : r.limits) EXPECT_LE(t.max_violation, 1e-9);
  EXPECT_LE(r.qd.cwiseAbs().maxCoeff(), 2.0 + 1e-9);
  EXPECT_LE(r.q.maxCoeff(), 1.8 + 1e-9);
  EXPECT_GE(r.q.minCoeff(), -1.5 - 1e-9);
  EXPECT_LE(r.design.value.value, r.design.baseline.value);
  EXPECT_LT(r.gradient.max_relative_difference, 1e-4);
  EXPECT_EQ(r.base.rank(), static_cast<int>(r.base.independent.size()));
}

TEST(DesignExcitationPipeline, BadOptionsAreErrors) {
  const Model model = MakeSerialRevoluteChain(3, 5);
  DesignExcitationOptions o = Serial3Options(model);
  o.output_rate_hz = 0.0;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  testing::ExpectError([&] { DesignExcitation(model, o); }, "sampling rates");
  o = Serial3Options(model);
  o.design.num_starts = 0;
  testing::ExpectError([&] { DesignExcitation(model, o); }, "num_starts");
}

}  // namespace
}  // namespace motid
