#include "motid/ident/identify_report.h"

#include <iomanip>
#include <sstream>

#include "motid/core/format.h"
#include "motid/model/coordinate_names.h"

namespace motid {

namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void WriteIdentifyReportMembers(const Model& model, const IdentifyFromLogsOptions& options,
                                const IdentifyFromLogsResult& id, JsonWriter* json_writer) {
  JsonWriter& json = *json_writer;
  const int nv = model.nv(), r = id.base.rank();
  const LeastSquaresResult& ls = id.least_squares;
  json.Key("joints");
  json.BeginArray();
  for (const std::string& j : CoordinateNames(model)) json.String(j);
  json.EndArray();
  json.Member("method", IdentifyMethodName(options.method));
  json.Member("training_samples", static_cast<int>(id.train.t.size()));
  json.Member("validation_samples",
              id.has_validation ? static_cast<int>(id.validation.t.size()) : 0);
  json.Member("sample_rate_hz", id.train.rate_hz);
  json.Member("num_standard_parameters", id.num_standard_parameters);
  json.Member("num_base_parameters", r);
  json.Member("condition_number", ls.condition_number);
  json.Member("relative_error", id.fit.relative_error);
  json.Member("rms_residual_per_joint", id.fit.rms_residual);
  json.Member("rms_measured_per_joint", ls.rms_measured);
  json.Member("noise_sigma_per_joint", ls.channel_sigma);
  if (id.has_validation) {
    json.Member("validation_rms_per_joint", id.validation_fit.rms_residual);
    json.Member("validation_relative_error", id.validation_fit.relative_error);
    json.Member("validation_rms_measured_per_joint", RmsPerChannel(id.validation_tau, nv));
  }
  json.Key("consistent");
  json.BeginObject();
  json.Member("relative_error", id.fit_consistent.relative_error);
  json.Member("rms_residual_per_joint", id.fit_consistent.rms_residual);
  if (id.has_validation)
    json.Member("validation_rms_per_joint", id.validation_fit_consistent.rms_residual);
  json.Member("iterations", id.consistent.iterations);
  json.Key("converged");
  json.Bool(id.consistent.converged);
  json.Member("prior_weight", options.prior_weight);
  json.EndObject();
  json.Key("base_parameters");
  json.BeginArray();
  for (int k = 0; k < r; ++k) {
    json.BeginObject();
    json.Member("expression", id.base.expressions[k]);
    json.Member("value", id.beta[k]);
    json.Member("std_dev", ls.std_dev[k]);
    json.Member("relative_std_percent", ls.relative_std_percent[k]);
    json.EndObject();
  }
  json.EndArray();
  json.Key("warnings");
  json.BeginArray();
  for (const std::string& w : id.warnings) json.String(w);
  json.EndArray();
}

void WriteIdentifyTable(const Model& model, const IdentifyFromLogsOptions& options,
                        const IdentifyFromLogsResult& id, std::ostream& out) {
  const int nv = model.nv(), r = id.base.rank();
  const LeastSquaresResult& ls = id.least_squares;
  const std::vector<std::string> joints = CoordinateNames(model);
  out << "model " << model.name() << ": nv = " << nv << ", " << id.num_standard_parameters
      << " standard and " << r << " base parameters, method " << IdentifyMethodName(options.method)
      << "\n";
  out << "training: " << id.train.t.size() << " samples; condition number "
      << FormatShortest(ls.condition_number) << "; relative error " << std::setprecision(4)
      << id.fit.relative_error << "\n";
  out << std::left << std::setw(24) << "joint" << std::right << std::setw(14) << "rms tau"
      << std::setw(14) << "rms residual" << (id.has_validation ? "  validation rms" : "") << "\n";
  for (int j = 0; j < nv; ++j) {
    out << std::left << std::setw(24) << joints[j] << std::right << std::setw(14)
        << ls.rms_measured[j] << std::setw(14) << id.fit.rms_residual[j];
    if (id.has_validation) out << std::setw(16) << id.validation_fit.rms_residual[j];
    out << "\n";
  }
  out << "\nbase parameters (value, %sigma, combination)\n";
  for (int k = 0; k < r; ++k)
    out << std::setw(4) << k + 1 << std::setw(14) << id.beta[k] << std::setw(10)
        << ls.relative_std_percent[k] << "  " << id.base.expressions[k] << "\n";
}

std::string BaseParametersCsv(const IdentifyFromLogsResult& id) {
  const LeastSquaresResult& ls = id.least_squares;
  std::ostringstream b;
  b << "index,expression,value,std_dev,relative_std_percent\n";
  for (int k = 0; k < id.base.rank(); ++k)
    b << k + 1 << "," << Quote(id.base.expressions[k]) << "," << FormatShortest(id.beta[k]) << ","
      << FormatShortest(ls.std_dev[k]) << "," << FormatShortest(ls.relative_std_percent[k]) << "\n";
  return b.str();
}

std::string StandardParametersCsv(const IdentifyFromLogsResult& id) {
  std::ostringstream s;
  s << "name,value,prior\n";
  for (int c = 0; c < id.num_standard_parameters; ++c)
    s << id.base.standard_names[c] << "," << FormatShortest(id.consistent.phi[c]) << ","
      << FormatShortest(id.prior[c]) << "\n";
  return s.str();
}

}  // namespace motid
