#include "motid/dynamics/dynamics_summary.h"

#include <string>

#include "motid/dynamics/residual_reduction_report.h"
#include "motid/dynamics/trial_segments.h"

namespace motid {

void WriteDynamicsSummary(const DynamicsRequest& request, const DynamicsReport& report,
                          double wall_time_s, JsonWriter* json) {
  const TrialDynamicsResult& r = report.result;
  json->Member("model", request.model.string());
  json->Member("model_format", report.model_format);
  json->Member("coordinates", request.coordinates.string());
  json->Member("external_loads",
               request.external_loads.empty()
                   ? (request.c3d.empty() ? std::string("none") : request.c3d.string())
                   : request.external_loads.string());
  json->Key("plate_bodies");
  json->BeginArray();
  for (const std::string& b : report.plate_bodies) b.empty() ? json->Null() : json->String(b);
  json->EndArray();
  json->Member("lowpass_hz", request.trial.cutoff_hz);
  json->Member("frames", static_cast<int>(r.time.size()));
  json->Member("start_time_s", r.time.size() > 0 ? r.time[0] : 0.0);
  json->Member("end_time_s", r.time.size() > 0 ? r.time[r.time.size() - 1] : 0.0);
  if (report.reduction) {  // the residuals after the correction, with the before/after tables
    WriteReductionSummary(*report.reduction, r.coordinate_names, r.rotational, json);
  } else {
    json->Member("residual_force_rms_n", report.residual_force_rms);
    json->Member("residual_moment_rms_nm", report.residual_moment_rms);
  }
  json->Member("residual_force_peak_n", report.residual_force_peak);
  json->Member("residual_moment_peak_nm", report.residual_moment_peak);
  if (report.segments) WriteTrialSegmentsSummary(*report.segments, json);
  json->Key("missing_coordinates");
  json->BeginArray();
  for (const std::string& m : r.missing_coordinates) json->String(m);
  json->EndArray();
  json->Member("wall_time_s", wall_time_s);
  json->Member("frames_per_second", wall_time_s > 0 ? r.time.size() / wall_time_s : 0.0);
}

}  // namespace motid
