// Subject calibration end to end: marker trials matched to a skeleton's marker set, the geometry
// calibrated on frames sampled from a static and a motion trial, then the inverse kinematics of
// every motion frame with the calibrated geometry (docs/calibration.md).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "motid/calib/calibration.h"
#include "motid/calib/inverse_kinematics.h"
#include "motid/calib/skeleton.h"
#include "motid/io/marker_trajectories.h"

namespace motid {

/// A marker trial in the skeleton's marker order and the world frame.
struct MarkerTrial {
  VectorX time;
  MatrixX measured;  ///< F x 3M, world frame, NaN = missing
  int matched = 0;   ///< markers of the set found in the file
};

/// How the labels of a file are matched and which frames are kept.
struct MarkerTrialOptions {
  std::map<std::string, std::string> marker_map;  ///< file label -> marker-set name
  char lab_up = 'z';            ///< 'y': a y-up lab (OpenSim's), mapped to the z-up world
  std::optional<VectorX> time;  ///< [start, end] kept [s]
  std::string where;            ///< prefix of error messages (the file, the config key)
};

/// The frames and markers of `data` that `skeleton` knows. Throws motid::Error (prefixed with
/// options.where) when no frame is in the time range or no marker matches.
MarkerTrial MatchMarkerTrial(const MarkerTrajectories& data, const Skeleton& skeleton,
                             const MarkerTrialOptions& options);

/// `count` row indices spread evenly over [0, rows).
std::vector<int> SampleRows(int rows, int count);

struct CalibrateSubjectOptions {
  std::vector<CoordinateTask> tasks;
  std::vector<GeometryParameter> parameters;  ///< empty: inverse kinematics only
  double marker_noise = 0.01;                 ///< [m]
  double robust_loss = 0.0;                   ///< 0: squared errors
  IkOptions ik;
  int calibration_iterations = 100;
  int static_frames = 1;  ///< frames of the static trial sampled for the calibration
  int motion_frames = 0;  ///< frames of the motion sampled for the calibration
  VectorX static_weights, motion_weights;  ///< per marker of the skeleton
  /// Called with progress lines; may be empty.
  std::function<void(const std::string&)> progress;
  /// Called after every iteration of the calibration with (iteration, max_iterations, cost);
  /// may be empty. The inverse kinematics reports its frames through ik.progress.
  std::function<void(int, int, double)> calibration_progress;

  bool IsValid(const Skeleton& skeleton, std::string* error) const;
};

struct CalibrateSubjectResult {
  SkeletonGeometry geometry;  ///< calibrated (nominal when nothing was calibrated)
  bool calibrated = false;
  CalibrationResult calibration;
  int calibration_frames = 0;
  IkResult ik;  ///< of every motion frame
  double calibration_seconds = 0.0, ik_seconds = 0.0;
};

/// Calibrates `skeleton` on frames of `static_trial` (optional) and `motion`, then solves the
/// inverse kinematics of every motion frame. Throws motid::Error on invalid options.
CalibrateSubjectResult CalibrateSubject(const Skeleton& skeleton,
                                        const std::optional<MarkerTrial>& static_trial,
                                        const MarkerTrial& motion,
                                        const CalibrateSubjectOptions& options);

}  // namespace motid
