#include "motid/dynamics/residual_reduction_report.h"

#include <cmath>

namespace motid {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

void Table(const Eigen::MatrixX3d& force, const Eigen::MatrixX3d& moment, JsonWriter* j) {
  j->BeginObject();
  j->Member("residual_force_rms_n", Eigen::VectorXd(AxisRms(force)));
  j->Member("residual_moment_rms_nm", Eigen::VectorXd(AxisRms(moment)));
  j->Member("residual_force_peak_n", Eigen::VectorXd(AxisPeak(force)));
  j->Member("residual_moment_peak_nm", Eigen::VectorXd(AxisPeak(moment)));
  j->EndObject();
}

}  // namespace

Eigen::Vector3d AxisRms(const Eigen::MatrixX3d& x) {
  if (x.rows() == 0) return Eigen::Vector3d::Zero();
  return (x.colwise().squaredNorm() / static_cast<double>(x.rows())).cwiseSqrt().transpose();
}

Eigen::Vector3d AxisPeak(const Eigen::MatrixX3d& x) {
  if (x.rows() == 0) return Eigen::Vector3d::Zero();
  return x.cwiseAbs().colwise().maxCoeff().transpose();
}

double MaxAngleChangeDeg(const ResidualReductionResult& r, const std::vector<bool>& rotational) {
  double worst = 0.0;
  for (int v = 0; v < r.change_rms.size(); ++v)
    if (rotational[static_cast<std::size_t>(v)])
      worst = std::max(worst, kRadToDeg * r.change_rms[v]);
  return worst;
}

void WriteReductionSummary(const ResidualReductionResult& r,
                           const std::vector<std::string>& coordinate_names,
                           const std::vector<bool>& rotational, JsonWriter* j) {
  j->Member("residual_force_rms_n", Eigen::VectorXd(AxisRms(r.force_after)));
  j->Member("residual_moment_rms_nm", Eigen::VectorXd(AxisRms(r.moment_after)));
  j->Key("marker_rms_m");
  j->Null();
  j->Member("tracking", "coordinates");
  j->Member("max_angle_change_deg", MaxAngleChangeDeg(r, rotational));
  j->Key("reduce_residuals");
  j->BeginObject();
  j->Key("before");
  Table(r.force_before, r.moment_before, j);
  j->Key("after");
  Table(r.force_after, r.moment_after, j);
  j->Key("coordinate_changes");
  j->BeginArray();
  for (std::size_t v = 0; v < coordinate_names.size(); ++v) {
    const double s = rotational[v] ? kRadToDeg : 1.0;
    j->BeginObject();
    j->Member("coordinate", coordinate_names[v]);
    j->Member("unit", rotational[v] ? "deg" : "m");
    j->Member("rms", s * r.change_rms[static_cast<int>(v)]);
    j->Member("max", s * r.change_max[static_cast<int>(v)]);
    j->EndObject();
  }
  j->EndArray();
  j->Member("iterations", r.iterations);
  j->Key("converged");
  j->Bool(r.converged);
  j->Member("solver", r.message);
  j->EndObject();
}

}  // namespace motid
