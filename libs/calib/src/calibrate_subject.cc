#include "motid/calib/calibrate_subject.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "motid/core/error.h"

namespace motid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

MarkerTrial MatchMarkerTrial(const MarkerTrajectories& data, const Skeleton& skeleton,
                             const MarkerTrialOptions& options) {
  MarkerTrial trial;
  std::vector<int> rows;
  for (int f = 0; f < data.num_frames(); ++f) {
    const double t = data.time[f];
    if (options.time && (t < (*options.time)[0] - 1e-9 || t > (*options.time)[1] + 1e-9)) continue;
    rows.push_back(f);
  }
  if (rows.empty()) throw Error(options.where + ": no frames in the time range");
  const int M = skeleton.num_markers();
  trial.time.resize(static_cast<Eigen::Index>(rows.size()));
  trial.measured = MatrixX::Constant(static_cast<Eigen::Index>(rows.size()), 3 * M, kNaN);
  std::vector<int> column(M, -1);
  for (int l = 0; l < data.num_markers(); ++l) {
    const auto it = options.marker_map.find(data.labels[l]);
    const std::string name = it != options.marker_map.end() ? it->second : data.labels[l];
    const int m = skeleton.markers().Find(name);
    if (m >= 0 && column[m] < 0) column[m] = l;
  }
  for (int m = 0; m < M; ++m) trial.matched += column[m] >= 0;
  if (trial.matched == 0)
    throw Error(options.where +
                ": no marker of the marker set is in the file (a marker_map may be needed)");
  for (std::size_t r = 0; r < rows.size(); ++r) {
    trial.time[static_cast<Eigen::Index>(r)] = data.time[rows[r]];
    for (int m = 0; m < M; ++m) {
      if (column[m] < 0) continue;
      const Vector3 p = data.Position(rows[r], column[m]);
      // A y-up lab (OpenSim's convention) maps into the z-up world as (x, y, z) -> (x, -z, y).
      const Vector3 w = options.lab_up == 'y' ? Vector3(p.x(), -p.z(), p.y()) : p;
      trial.measured.block<1, 3>(static_cast<Eigen::Index>(r), 3 * m) = w.transpose();
    }
  }
  return trial;
}

std::vector<int> SampleRows(int rows, int count) {
  std::vector<int> out;
  count = std::min(count, rows);
  for (int k = 0; k < count; ++k)
    out.push_back(count == 1 ? rows / 2
                             : static_cast<int>(std::lround(k * (rows - 1.0) / (count - 1.0))));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool CalibrateSubjectOptions::IsValid(const Skeleton& skeleton, std::string* error) const {
  const auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const int M = skeleton.num_markers();
  if (motion_weights.size() != M) return fail("motion: one weight per marker is needed");
  if (static_weights.size() != 0 && static_weights.size() != M)
    return fail("static: one weight per marker is needed");
  if (!(marker_noise > 0.0)) return fail("geometry.marker_noise must be > 0");
  if (!(robust_loss >= 0.0)) return fail("robust_loss must be >= 0");
  if (calibration_iterations < 1) return fail("calibration_iterations must be >= 1");
  if (static_frames < 0 || motion_frames < 0) return fail("calibration_frames must be >= 0");
  return true;
}

CalibrateSubjectResult CalibrateSubject(const Skeleton& skeleton,
                                        const std::optional<MarkerTrial>& static_trial,
                                        const MarkerTrial& motion,
                                        const CalibrateSubjectOptions& options) {
  std::string invalid;
  if (!options.IsValid(skeleton, &invalid)) throw Error(invalid);
  const int M = skeleton.num_markers();
  const SkeletonGeometry nominal = SkeletonGeometry::Nominal(skeleton.num_links(), M);
  IkObjective base = IkObjective::FromModel(skeleton);
  base.tasks = options.tasks;
  base.robust_scale = options.robust_loss;
  IkObjective motion_objective = base;
  motion_objective.marker_weights = options.motion_weights;

  // Calibration frames: sampled from the static trial and from the motion.
  CalibrateSubjectResult out;
  const auto t_calibration = std::chrono::steady_clock::now();
  std::vector<VectorX> rows, weights;
  if (static_trial) {
    for (int f : SampleRows(static_cast<int>(static_trial->time.size()),
                            std::max(1, options.static_frames))) {
      rows.push_back(static_trial->measured.row(f).transpose());
      weights.push_back(options.static_weights);
    }
  }
  for (int f : SampleRows(static_cast<int>(motion.time.size()), options.motion_frames)) {
    rows.push_back(motion.measured.row(f).transpose());
    weights.push_back(options.motion_weights);
  }
  out.geometry = nominal;
  out.calibration_frames = static_cast<int>(rows.size());
  out.calibrated = !rows.empty() && !options.parameters.empty();
  if (out.calibrated) {
    const auto n = static_cast<Eigen::Index>(rows.size());
    MatrixX measured(n, 3 * M), frame_weights(n, M), q_start(n, skeleton.nv());
    for (Eigen::Index k = 0; k < n; ++k) {
      measured.row(k) = rows[k].transpose();
      frame_weights.row(k) = weights[k].transpose();
    }
    // Start: each frame's inverse kinematics with the nominal geometry.
    IkOptions start_options = options.ik;
    start_options.chunk_frames = 1;
    start_options.progress = nullptr;
    if (options.progress)
      options.progress("calibrating " + std::to_string(options.parameters.size()) +
                       " parameters on " + std::to_string(n) + " frames");
    for (Eigen::Index k = 0; k < n; ++k) {
      IkObjective obj = base;
      obj.marker_weights = weights[k];
      q_start.row(k) = SolveIkTrial(skeleton, nominal, obj, start_options, measured.row(k)).q;
    }
    CalibrationOptions calibration;
    calibration.parameters = options.parameters;
    calibration.objective = base;
    calibration.frame_marker_weights = frame_weights;
    calibration.marker_noise = options.marker_noise;
    calibration.max_iterations = options.calibration_iterations;
    calibration.threads = std::max(1, options.ik.threads);
    calibration.progress = options.calibration_progress;
    out.calibration = Calibrate(skeleton, nominal, measured, q_start, calibration);
    out.geometry = out.calibration.geometry;
    if (options.progress)
      options.progress("calibrated " + std::to_string(options.parameters.size()) +
                       " parameters on " + std::to_string(rows.size()) +
                       " frames: " + out.calibration.report);
  }
  out.calibration_seconds = Seconds(t_calibration);

  // Inverse kinematics of every motion frame with the calibrated geometry.
  const auto t_ik = std::chrono::steady_clock::now();
  if (options.progress)
    options.progress("inverse kinematics of " + std::to_string(motion.time.size()) + " frames");
  out.ik = SolveIkTrial(skeleton, out.geometry, motion_objective, options.ik, motion.measured);
  out.ik_seconds = Seconds(t_ik);
  return out;
}

}  // namespace motid
