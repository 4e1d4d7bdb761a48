// Marker trajectories in memory: the common result of the TRC and C3D readers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "motid/io/units.h"
#include "motid/spatial/types.h"

namespace motid {

/// Boolean matrix, frames x markers.
using MissingMask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;

/// Positions of M markers over F frames, in metres in the lab frame of the source file (no axis
/// change is applied). A missing sample (gap, occlusion, empty or NaN cell) is NaN in all three
/// coordinates of that marker and frame; never a position.
struct MarkerTrajectories {
  std::vector<std::string> labels;  ///< M marker names
  VectorX time;                     ///< F sample times [s]
  Eigen::VectorXi frame_numbers;    ///< F frame numbers as in the file (TRC Frame#, C3D frame)
  MatrixX positions;                ///< F x 3M, columns [x0 y0 z0 x1 ...] [m], NaN = missing
  double rate = 0.0;                ///< sample rate [Hz] as stated by the file
  LengthUnit source_units = LengthUnit::kMetre;  ///< units the file stored lengths in

  int num_frames() const { return static_cast<int>(positions.rows()); }
  int num_markers() const { return static_cast<int>(labels.size()); }

  /// Index of the marker labelled `label`, or -1.
  int Find(std::string_view label) const;

  /// Position of `marker` at `frame` [m]; NaN if missing. Indices must be in range.
  Vector3 Position(int frame, int marker) const {
    return positions.row(frame).segment<3>(3 * marker).transpose();
  }
  /// True if any coordinate of `marker` at `frame` is NaN.
  bool IsMissing(int frame, int marker) const;
  /// F x M mask, true where the sample is missing.
  MissingMask Missing() const;
  /// Number of missing frames of `marker`.
  int CountMissing(int marker) const;
  /// Number of missing samples over all markers and frames.
  int CountMissing() const;

  /// Throws motid::Error (prefixed by `context`) if sizes disagree: labels vs columns, time and
  /// frame numbers vs rows, or a non-positive rate.
  void CheckConsistent(std::string_view context) const;
};

}  // namespace motid
