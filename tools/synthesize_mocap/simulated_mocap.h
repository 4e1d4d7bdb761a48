// Simulated motion capture of the bundled gait2354 skeleton: a walking-on-the-spot motion and the
// marker trajectories it produces in a y-up lab, shared by tools/synthesize_mocap (which writes
// data/examples/synthetic_mocap) and the app tests of `motid calibrate`.
#pragma once

#include <random>

#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid::testing {

/// The walking-on-the-spot motion, every angle scaled by the trial's amplitude [rad].
struct GaitMotion {
  double forward_speed = 0.3;   ///< pelvis forward along the model's x [m/s]
  double pelvis_height = 0.97;  ///< pelvis height (the model's y) [m]
  double frequency = 5.0;       ///< hip flexion, knees and ankles [rad/s]
  double adduction_right = 0.2, adduction_left = -0.2;  ///< hip adduction, cos(5 t)
  double ankle = 0.4;
  double back = 0.15, back_frequency = 2.5;  ///< lumbar flexion
};

/// The coordinates of `model` (a gait2354 skeleton) at time `t`.
VectorX GaitPose(const Model& model, const GaitMotion& motion, double t, double amplitude);

/// How a trial is sampled.
struct SimulatedTrialOptions {
  int frames = 30;
  double rate = 60.0;      ///< [Hz]
  double amplitude = 0.0;  ///< 0: a static trial
  double noise = 0.0;      ///< standard deviation of the lab coordinates [m]; 0: none drawn
  int gap_period = 0;  ///< > 0: marker m is missing at frame f when (f + stride m) % period == 0
  int gap_marker_stride = 1;
};

/// The marker trajectories of `markers` on `model` moving by `motion`, in a y-up lab: the
/// model's world (z up) maps to the lab by (x, y, z) -> (x, z, -y). `rng` draws the noise (may
/// be null when options.noise is 0). `missing` (optional) counts the gaps.
MarkerTrajectories SimulateMarkerTrial(const Model& model, const MarkerSet& markers,
                                       const GaitMotion& motion,
                                       const SimulatedTrialOptions& options, std::mt19937_64* rng,
                                       int* missing = nullptr);

}  // namespace motid::testing
