#include "motid/excite/excite_summary.h"

#include <string>

namespace motid {

namespace {

void WriteValue(JsonWriter* json, const std::string& key, const CriterionValue& v) {
  json->Key(key);
  json->BeginObject();
  json->Member("criterion", v.value);
  json->Member("condition_number", v.condition_number);
  json->Member("sigma_max", v.sigma_max);
  json->Member("sigma_min", v.sigma_min);
  json->Member("log_determinant", v.log_determinant);
  json->EndObject();
}

}  // namespace

void WriteExciteSummary(const Model& model, const DesignExcitationOptions& options,
                        const DesignExcitationResult& r, JsonWriter* json) {
  const ExcitationDesign& design = r.design;
  json->Member("model", model.name());
  json->Member("nv", model.nv());
  json->Member("trajectory", ExcitationTrajectoryName(options.trajectory.kind));
  json->Member("num_trajectory_parameters", r.trajectory->num_parameters());
  json->Member("num_base_parameters", r.base.rank());
  json->Member("criterion_kind", CriterionName(options.criterion.criterion));
  json->Member("criterion", design.value.value);
  json->Member("condition_number", design.value.condition_number);
  json->Member("condition_number_at_output_rate", r.value_at_output_rate.condition_number);
  json->Member("sigma_min", design.value.sigma_min);
  json->Member("log_determinant", design.value.log_determinant);
  json->Member("worst_limit_margin", design.worst_limit_margin);
  json->Member("baseline_condition_number", design.baseline.condition_number);
  json->Member("baseline_criterion", design.baseline.value);
  json->Member("baseline_worst_limit_margin", design.baseline_worst_limit_margin);
  json->Member("num_baseline", options.design.num_baseline);
  json->Member("wall_time_s", r.wall_time_s);
  json->Member("design_wall_time_s", design.wall_time_s);
  json->Member("criterion_samples", static_cast<int>(r.criterion_times.size()));
  json->Member("check_samples", static_cast<int>(r.check_times.size()));
  json->Key("gradient");
  json->BeginObject();
  json->Member("analytic_s", r.gradient.analytic_s);
  json->Member("finite_difference_s", r.gradient.finite_difference_s);
  json->Member("speedup", r.gradient.finite_difference_s / r.gradient.analytic_s);
  json->Member("max_relative_difference", r.gradient.max_relative_difference);
  json->EndObject();
  json->Member("best_start", design.best_start);
  json->Key("starts");
  json->BeginArray();
  for (const ExcitationStart& s : design.starts) {
    json->BeginObject();
    json->Member("initial_condition_number", s.initial.condition_number);
    json->Member("condition_number", s.final.condition_number);
    json->Member("criterion", s.final.value);
    json->Member("worst_limit_margin", s.worst_limit_margin);
    json->Member("feasibility_scale", s.alpha);
    json->Key("kept_start");
    json->Bool(s.kept_start);
    json->Member("iterations", s.iterations);
    json->Member("penalty_stages", s.stages);
    json->Member("message", s.message);
    json->EndObject();
  }
  json->EndArray();
  json->Key("limits");
  json->BeginArray();
  for (std::size_t t = 0; t < r.limits.size(); ++t) {
    json->BeginObject();
    json->Member("name", r.limit_names[t]);
    json->Member("margin", -r.limits[t].max_violation);
    json->Member("worst_time_s", r.limits[t].worst_time);
    json->Member("min", r.limits[t].min_value);
    json->Member("max", r.limits[t].max_value);
    json->EndObject();
  }
  json->EndArray();
  WriteValue(json, "designed", design.value);
  WriteValue(json, "baseline", design.baseline);
}

}  // namespace motid
