// The numbers a residual reduction reports: RMS and peak of the root residuals per world axis
// before and after, coordinate changes per coordinate, written into a summary.json object.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/core/json_writer.h"
#include "motid/dynamics/residual_reduction.h"

namespace motid {

/// Per world axis: the root mean square (rows: frames) and the peak |.|.
Eigen::Vector3d AxisRms(const Eigen::MatrixX3d& x);
Eigen::Vector3d AxisPeak(const Eigen::MatrixX3d& x);

/// The largest RMS change over the rotational coordinates [deg] (0 if there is none).
double MaxAngleChangeDeg(const ResidualReductionResult& r, const std::vector<bool>& rotational);

/// Writes, inside an open object: residual_force_rms_n, residual_moment_rms_nm (after),
/// marker_rms_m (null: the trial is tracked by its coordinates), max_angle_change_deg, and a
/// "reduce_residuals" object with the before/after tables, per-coordinate changes [deg or m]
/// and the solver's report.
void WriteReductionSummary(const ResidualReductionResult& r,
                           const std::vector<std::string>& coordinate_names,
                           const std::vector<bool>& rotational, JsonWriter* j);

}  // namespace motid
