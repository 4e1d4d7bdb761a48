// The marker residuals of a subject calibration (per frame and per marker) and its summary, the
// summary.json of `motid calibrate`, written by the command and by the Python binding alike.
#pragma once

#include <vector>

#include "motid/calib/calibrate_subject.h"
#include "motid/calib/inverse_kinematics.h"
#include "motid/calib/skeleton.h"
#include "motid/core/json_writer.h"

namespace motid {

/// Distances between model and measured markers after the inverse kinematics [m]; NaN where a
/// frame or marker has nothing observed.
struct MarkerResiduals {
  // Per frame (F): over the observed markers, and over the lower-body ones.
  std::vector<double> rms, max, lower_rms, lower_max;
  std::vector<int> worst;     ///< the marker of the largest error, -1 when none is observed
  std::vector<int> observed;  ///< markers observed
  // Per marker (M): over the frames where it is observed.
  std::vector<double> marker_rms, marker_max;
  std::vector<int> marker_frames;
  int underdetermined_frames = 0;  ///< frames with a body that has too few markers
};

/// The residuals of `ik`; `lower_body[m]` says whether marker m counts for the lower-body numbers.
MarkerResiduals ComputeMarkerResiduals(const IkResult& ik, const std::vector<bool>& lower_body);

/// The mean of the finite entries of `values` (NaN when there is none).
double MeanOfFinite(const std::vector<double>& values);

/// Writes the summary of a calibration (frames, mean residuals, the complete frames, calibration
/// and IK statistics, the calibrated scales per link and the residuals per marker weighted in the
/// motion) as the members of the JSON object that `json` has open.
void WriteCalibrateSummary(const Skeleton& skeleton, const CalibrateSubjectOptions& options,
                           const CalibrateSubjectResult& result, const MarkerResiduals& residuals,
                           JsonWriter* json);

}  // namespace motid
