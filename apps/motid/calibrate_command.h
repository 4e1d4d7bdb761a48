// `motid calibrate`: a subject-specific skeleton (segment scales, joint and marker offsets) and
// joint angles from a static trial and a motion trial of marker data (docs/calibration.md).
#pragma once

#include <functional>
#include <string>

#include "calibrate_config.h"
#include "common.h"
#include "motid/calib/calibrate_subject.h"
#include "motid/calib/calibrate_summary.h"
#include "motid/calib/skeleton.h"
#include "motid/core/progress.h"

namespace motid::app {

/// A request's calibration: the skeleton, the motion trial (cut to the frames used), the options
/// the request gave CalibrateSubject, its result and the marker residuals.
struct CalibrateOutcome {
  Skeleton skeleton;
  MarkerTrial motion;
  CalibrateSubjectOptions options;
  CalibrateSubjectResult result;
  MarkerResiduals residuals;
};

/// Reads the request's trials (the motion cut to its first `max_frames` frames when > 0),
/// calibrates and solves every motion frame; progress lines go to `progress` (may be empty).
/// Throws motid::Error for bad trials or options.
/// With a `reporter`, also the iterations of the calibration and the frames of the inverse
/// kinematics, throttled.
CalibrateOutcome RunCalibration(const CalibrateRequest& request, int max_frames,
                                const std::function<void(const std::string&)>& progress,
                                ProgressReporter* reporter = nullptr);

/// Registry entry point: declares the options of `motid calibrate` on `command`.
SubcommandAction AddCalibrateCommand(CLI::App* command);

}  // namespace motid::app
