#include "motid/calib/calibrate_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motid {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

MarkerResiduals ComputeMarkerResiduals(const IkResult& ik, const std::vector<bool>& lower_body) {
  const int F = static_cast<int>(ik.marker_error.rows());
  const int M = static_cast<int>(ik.marker_error.cols());
  MarkerResiduals r;
  r.rms.assign(F, kNaN);
  r.max.assign(F, kNaN);
  r.lower_rms.assign(F, kNaN);
  r.lower_max.assign(F, kNaN);
  r.worst.assign(F, -1);
  r.observed.assign(F, 0);
  for (int f = 0; f < F; ++f) {
    double sq = 0.0, sq_lower = 0.0;
    int n_lower = 0;
    for (int m = 0; m < M; ++m) {
      const double e = ik.marker_error(f, m);
      if (!std::isfinite(e)) continue;
      ++r.observed[f];
      sq += e * e;
      if (r.worst[f] < 0 || e > r.max[f]) {
        r.max[f] = e;
        r.worst[f] = m;
      }
      if (lower_body[m]) {
        ++n_lower;
        sq_lower += e * e;
        r.lower_max[f] = std::isnan(r.lower_max[f]) ? e : std::max(r.lower_max[f], e);
      }
    }
    if (r.observed[f] > 0) r.rms[f] = std::sqrt(sq / r.observed[f]);
    if (n_lower > 0) r.lower_rms[f] = std::sqrt(sq_lower / n_lower);
    r.underdetermined_frames += !ik.underdetermined_bodies[f].empty();
  }
  r.marker_rms.assign(M, kNaN);
  r.marker_max.assign(M, kNaN);
  r.marker_frames.assign(M, 0);
  for (int m = 0; m < M; ++m) {
    double sq = 0.0;
    for (int f = 0; f < F; ++f) {
      const double e = ik.marker_error(f, m);
      if (!std::isfinite(e)) continue;
      sq += e * e;
      ++r.marker_frames[m];
      r.marker_max[m] = std::isnan(r.marker_max[m]) ? e : std::max(r.marker_max[m], e);
    }
    if (r.marker_frames[m] > 0) r.marker_rms[m] = std::sqrt(sq / r.marker_frames[m]);
  }
  return r;
}

double MeanOfFinite(const std::vector<double>& values) {
  double sum = 0.0;
  int n = 0;
  for (double x : values)
    if (std::isfinite(x)) {
      sum += x;
      ++n;
    }
  return n > 0 ? sum / n : kNaN;
}

void WriteCalibrateSummary(const Skeleton& skeleton, const CalibrateSubjectOptions& options,
                           const CalibrateSubjectResult& result, const MarkerResiduals& residuals,
                           JsonWriter* json) {
  const IkResult& ik = result.ik;
  const int F = static_cast<int>(residuals.rms.size());
  const double fps = F / std::max(result.ik_seconds, 1e-9);
  json->Member("frames", F);
  json->Member("mean_frame_rms_m", MeanOfFinite(residuals.rms));
  json->Member("mean_frame_max_m", MeanOfFinite(residuals.max));
  json->Member("max_frame_rms_m",
               F > 0 ? *std::max_element(residuals.rms.begin(), residuals.rms.end()) : kNaN);
  json->Member("mean_lower_body_rms_m", MeanOfFinite(residuals.lower_rms));
  json->Member("mean_lower_body_max_m", MeanOfFinite(residuals.lower_max));
  json->Member("underdetermined_frames", residuals.underdetermined_frames);
  {
    // The frames in which every body is determined by its markers.
    std::vector<double> complete_rms, complete_max;
    for (int f = 0; f < F; ++f)
      if (ik.underdetermined_bodies[f].empty()) {
        complete_rms.push_back(residuals.rms[f]);
        complete_max.push_back(residuals.max[f]);
      }
    json->Member("complete_frames", static_cast<int>(complete_rms.size()));
    json->Member("mean_complete_frame_rms_m", MeanOfFinite(complete_rms));
    json->Member("mean_complete_frame_max_m", MeanOfFinite(complete_max));
  }
  json->Member("calibration_frames", result.calibration_frames);
  json->Member("calibration_parameters", static_cast<int>(options.parameters.size()));
  json->Member("calibration_wall_time_s", result.calibration_seconds);
  json->Member("calibration_iterations", result.calibrated ? result.calibration.iterations : 0);
  json->Key("calibration_converged");
  json->Bool(result.calibrated && result.calibration.converged);
  json->Member("ik_wall_time_s", result.ik_seconds);
  json->Member("ik_frames_per_second", fps);
  json->Member("ik_threads", options.ik.threads);
  json->Member("ik_mean_iterations", ik.iterations.cast<double>().mean());
  json->Key("scale");
  json->BeginObject();
  for (int i = 0; i < skeleton.num_links(); ++i)
    if (result.geometry.scale[i] != Vector3::Ones())
      json->Member(skeleton.model().link(i).name, result.geometry.scale[i]);
  json->EndObject();
  json->Key("markers");
  json->BeginObject();
  for (int m = 0; m < skeleton.num_markers(); ++m) {
    if (options.motion_weights[m] <= 0.0) continue;
    json->Key(skeleton.markers().markers[m].name);
    json->BeginObject();
    json->Member("rms_m", residuals.marker_rms[m]);
    json->Member("max_m", residuals.marker_max[m]);
    json->Member("frames", residuals.marker_frames[m]);
    json->EndObject();
  }
  json->EndObject();
}

}  // namespace motid
