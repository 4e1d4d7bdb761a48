#include "motid/dynamics/dynamics_report.h"

#include <string>
#include <vector>

#include "motid/io/opensim_table.h"

namespace motid {

namespace {

TimeTable Table(const std::string& name, const VectorX& time,
                const std::vector<std::string>& labels, const MatrixX& values) {
  TimeTable t;
  t.name = name;
  t.time = time;
  t.labels = labels;
  t.values = values;
  t.in_degrees = false;
  return t;
}

}  // namespace

void WriteDynamicsTables(const std::filesystem::path& out, const TrialDynamicsResult& r) {
  std::vector<std::string> power_labels,
      residual_labels = {"residual_fx", "residual_fy", "residual_fz",
                         "residual_mx", "residual_my", "residual_mz"};
  for (const std::string& c : r.coordinate_names) power_labels.push_back(c + "_power");
  WriteOpenSimTable(
      out / "inverse_dynamics.sto",
      Table("Inverse Dynamics Generalized Forces", r.time, r.ForceLabels(), r.generalized_forces));
  WriteOpenSimTable(out / "joint_powers.sto",
                    Table("Joint Powers", r.time, power_labels, r.powers));
  MatrixX residuals(r.time.size(), 6);
  residuals << r.residual_force, r.residual_moment;
  WriteOpenSimTable(out / "residuals.sto",
                    Table("Root Residuals", r.time, residual_labels, residuals));
}

void WriteDynamicsSummaryMembers(const DynamicsRequest& request, const DynamicsReport& report,
                                 double wall_time, JsonWriter* json) {
  JsonWriter& j = *json;
  const TrialDynamicsResult& r = report.result;
  j.Member("model", request.model.string());
  j.Member("model_format", report.model_format);
  j.Member("coordinates", request.coordinates.string());
  j.Member("external_loads",
           request.external_loads.empty()
               ? (request.c3d.empty() ? std::string("none") : request.c3d.string())
               : request.external_loads.string());
  j.Key("plate_bodies");
  j.BeginArray();
  for (const std::string& b : report.plate_bodies) b.empty() ? j.Null() : j.String(b);
  j.EndArray();
  j.Member("lowpass_hz", request.trial.cutoff_hz);
  j.Member("frames", static_cast<int>(r.time.size()));
  j.Member("start_time_s", r.time.size() > 0 ? r.time[0] : 0.0);
  j.Member("end_time_s", r.time.size() > 0 ? r.time[r.time.size() - 1] : 0.0);
  j.Member("residual_force_rms_n", report.residual_force_rms);
  j.Member("residual_moment_rms_nm", report.residual_moment_rms);
  j.Member("residual_force_peak_n", report.residual_force_peak);
  j.Member("residual_moment_peak_nm", report.residual_moment_peak);
  j.Key("missing_coordinates");
  j.BeginArray();
  for (const std::string& m : r.missing_coordinates) j.String(m);
  j.EndArray();
  j.Member("wall_time_s", wall_time);
  j.Member("frames_per_second", wall_time > 0 ? r.time.size() / wall_time : 0.0);
}

}  // namespace motid
