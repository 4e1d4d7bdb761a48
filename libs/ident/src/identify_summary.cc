#include "motid/ident/identify_summary.h"

#include <vector>

#include "motid/ident/estimation.h"
#include "motid/model/coordinate_names.h"

namespace motid {

void WriteIdentifySummary(const Model& model, const std::string& model_path,
                          const IdentifyFromLogsOptions& options, const IdentifyFromLogsResult& id,
                          JsonWriter* json) {
  const int nv = model.nv();
  const BaseParameters& base = id.base;
  const LeastSquaresResult& ls = id.least_squares;
  const int r = base.rank();
  json->Key("model");
  json->BeginObject();
  json->Member("path", model_path);
  json->Member("name", model.name());
  json->Member("num_links", model.num_links());
  json->Member("nv", nv);
  json->EndObject();
  json->Key("joints");
  json->BeginArray();
  for (const std::string& j : CoordinateNames(model)) json->String(j);
  json->EndArray();
  json->Member("method", IdentifyMethodName(options.method));
  json->Member("training_samples", static_cast<int>(id.train.t.size()));
  json->Member("validation_samples",
               id.has_validation ? static_cast<int>(id.validation.t.size()) : 0);
  json->Member("sample_rate_hz", id.train.rate_hz);
  json->Member("num_standard_parameters", id.num_standard_parameters);
  json->Member("num_base_parameters", r);
  json->Member("condition_number", ls.condition_number);
  json->Member("relative_error", id.fit.relative_error);
  json->Member("rms_residual_per_joint", id.fit.rms_residual);
  json->Member("rms_measured_per_joint", ls.rms_measured);
  json->Member("noise_sigma_per_joint", ls.channel_sigma);
  if (id.has_validation) {
    json->Member("validation_rms_per_joint", id.validation_fit.rms_residual);
    json->Member("validation_relative_error", id.validation_fit.relative_error);
    json->Member("validation_rms_measured_per_joint", RmsPerChannel(id.validation_tau, nv));
  }
  json->Key("consistent");
  json->BeginObject();
  json->Member("relative_error", id.fit_consistent.relative_error);
  json->Member("rms_residual_per_joint", id.fit_consistent.rms_residual);
  if (id.has_validation)
    json->Member("validation_rms_per_joint", id.validation_fit_consistent.rms_residual);
  json->Member("iterations", id.consistent.iterations);
  json->Key("converged");
  json->Bool(id.consistent.converged);
  json->Member("prior_weight", options.prior_weight);
  json->EndObject();
  json->Key("base_parameters");
  json->BeginArray();
  for (int k = 0; k < r; ++k) {
    json->BeginObject();
    json->Member("expression", base.expressions[k]);
    json->Member("value", id.beta[k]);
    json->Member("std_dev", ls.std_dev[k]);
    json->Member("relative_std_percent", ls.relative_std_percent[k]);
    json->EndObject();
  }
  json->EndArray();
  json->Key("warnings");
  json->BeginArray();
  for (const std::string& w : id.warnings) json->String(w);
  json->EndArray();
}

}  // namespace motid
