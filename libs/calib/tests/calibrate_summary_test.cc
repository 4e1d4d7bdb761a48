// Marker residual statistics of a calibration on a hand-made IK result (values worked out by hand:
// gaps, a frame with nothing observed, ties for the worst marker, the lower-body subset).
#include "motid/calib/calibrate_summary.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace motid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(MarkerResidualsTest, PerFrameAndPerMarkerOverTheObservedMarkers) {
  IkResult ik;
  ik.marker_error.resize(3, 3);
  ik.marker_error << 0.3, 0.4, kNaN,  //
      kNaN, kNaN, kNaN,               //
      0.1, 0.2, 0.2;
  ik.underdetermined_bodies = {{}, {"pelvis"}, {}};
  const MarkerResiduals r = ComputeMarkerResiduals(ik, {true, false, true});

  EXPECT_DOUBLE_EQ(r.rms[0], std::sqrt(0.125));
  EXPECT_DOUBLE_EQ(r.max[0], 0.4);
  EXPECT_EQ(r.worst[0], 1);
  EXPECT_EQ(r.observed[0], 2);
  EXPECT_DOUBLE_EQ(r.lower_rms[0], 0.3);
  EXPECT_DOUBLE_EQ(r.lower_max[0], 0.3);

  EXPECT_TRUE(std::isnan(r.rms[1]) && std::isnan(r.max[1]) && std::isnan(r.lower_rms[1]));
  EXPECT_EQ(r.worst[1], -1);
  EXPECT_EQ(r.observed[1], 0);

  EXPECT_DOUBLE_EQ(r.rms[2], std::sqrt(0.03));
  EXPECT_EQ(r.worst[2], 1);  // the first of two equal errors
  EXPECT_DOUBLE_EQ(r.lower_rms[2], std::sqrt(0.025));
  EXPECT_DOUBLE_EQ(r.lower_max[2], 0.2);

  EXPECT_DOUBLE_EQ(r.marker_rms[0], std::sqrt(0.05));
  EXPECT_DOUBLE_EQ(r.marker_max[1], 0.4);
  EXPECT_EQ(r.marker_frames[2], 1);
  EXPECT_DOUBLE_EQ(r.marker_rms[2], 0.2);
  EXPECT_EQ(r.underdetermined_frames, 1);

  EXPECT_DOUBLE_EQ(MeanOfFinite(r.rms), 0.5 * (std::sqrt(0.125) + std::sqrt(0.03)));
  EXPECT_TRUE(std::isnan(MeanOfFinite({kNaN})));
}

}  // namespace
}  // namespace motid
