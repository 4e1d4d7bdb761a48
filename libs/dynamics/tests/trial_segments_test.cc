// Segment parameters of a trial judged on held-out frames: the humanoid's loads come from its true
// parameters, the model handed in carries wrong ones (every link's log-Cholesky parameters off by
// 15 %); parameters fitted on the first half lower the root residuals of the second half.
#include "motid/dynamics/trial_segments.h"

#include <gtest/gtest.h>

#include "humanoid_trial.h"
#include "motid/core/error.h"
#include "motid/ident/regressor.h"
#include "motid/model/builders.h"

namespace motid {
namespace {

Model WrongModel(const Model& truth, unsigned seed) {
  return ModelWithParameters(
      truth, PerturbedParameters(StandardParameters(truth, RegressorOptions{}), 0.15, seed));
}

TEST(TrialSegments, HeldOutResidualsFallWithTheIdentifiedParameters) {
  const Model truth = MakeHumanoid();
  const Model wrong = WrongModel(truth, 3u);
  const ResidualReductionInput in = testing::HumanoidTrial(truth, wrong, 400, 0.0, 6u);
  TrialSegmentsOptions o;
  o.identification.body_mass = SegmentMasses(StandardParameters(truth, {})).sum();
  const TrialSegmentsReport r = IdentifyTrialSegments(wrong, in, o);
  EXPECT_EQ(r.fit_frames, 200);
  EXPECT_EQ(r.held_out_frames, 200);
  std::cout << "held-out RMS force " << r.held_out_generic.force.transpose() << " -> "
            << r.held_out_identified.force.transpose() << " N, moment "
            << r.held_out_generic.moment.transpose() << " -> "
            << r.held_out_identified.moment.transpose() << " N m\n";
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(r.held_out_identified.force[k], 0.25 * r.held_out_generic.force[k]) << k;
    EXPECT_LT(r.held_out_identified.moment[k], 0.25 * r.held_out_generic.moment[k]) << k;
  }
  // The model carrying the parameters identified on all frames explains the trial.
  const ResidualRms all = RootResidualRms(r.model, in, 0, 400);
  EXPECT_LT(all.force.norm(), 0.1 * RootResidualRms(wrong, in, 0, 400).force.norm());
}

TEST(TrialSegments, RejectsBadInput) {
  const Model model = MakeHumanoid();
  const ResidualReductionInput in = testing::HumanoidTrial(model, model, 15, 0.0, 1u);
  TrialSegmentsOptions o;
  o.fit_fraction = 1.5;
  EXPECT_THROW(IdentifyTrialSegments(model, in, o), Error);
  EXPECT_THROW(IdentifyTrialSegments(model, in), Error);  // 8 and 7 frames
}

}  // namespace
}  // namespace motid
