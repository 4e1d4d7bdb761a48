// motid.calibrate, motid.identify, motid.excite and motid.dynamics: the pipelines of the motid
// subcommands from the same configs, read by the command's own request readers, run by the
// libraries' pipeline functions with the GIL released. The summary is the command's, written by
// the same Write<Name>Summary function into JSON text (python/motid/_pipelines.py parses it).
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "calibrate_command.h"
#include "dynamics_config.h"
#include "excite_config.h"
#include "identify_command.h"
#include "motid/core/format.h"
#include "motid/core/json_writer.h"
#include "motid/dynamics/dynamics_summary.h"
#include "motid/excite/excite_summary.h"
#include "motid/ident/identify_summary.h"
#include "motid/model/coordinate_names.h"
#include "version.h"

namespace motid::python {

namespace {

using Log = std::function<void(const std::string&)>;

// Progress from C++ (any thread) to the Python callable `log`, with the GIL, one line at a time.
// The returned function refers to `log`, which must outlive it.
std::function<void(const std::string&)> ToPython(const Log& log) {
  return [&log](const std::string& line) {
    py::gil_scoped_acquire acquire;
    log(line);
  };
}

// A summary object: `members` writes what goes between the braces.
std::string SummaryJson(const std::function<void(JsonWriter*)>& members) {
  std::ostringstream text;
  JsonWriter json(&text);
  json.BeginObject();
  members(&json);
  json.EndObject();
  return text.str();
}

// Rows of a sample-major vector (n * nv) as an n x nv matrix.
MatrixX SampleRows(const VectorX& v, int nv) {
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      v.data(), v.size() / nv, nv);
}

// arrays[prefix + "q"], [.. "qd"], [.. "qdd"]: a motion sampled over time (samples x nv).
void SetMotion(py::dict& arrays, const std::string& prefix, const MatrixX& q, const MatrixX& qd,
               const MatrixX& qdd) {
  arrays[py::str(prefix + "q")] = q;
  arrays[py::str(prefix + "qd")] = qd;
  arrays[py::str(prefix + "qdd")] = qdd;
}

VectorX Column(const std::vector<double>& v) {
  return Eigen::Map<const VectorX>(v.data(), static_cast<Eigen::Index>(v.size()));
}

py::tuple Calibrate(const std::string& config_path, int frames, int threads, const Log& log) {
  app::CalibrateArgs args;
  args.common.config_path = config_path;
  args.max_frames = frames;
  args.threads = threads;
  args.no_video = true;
  std::optional<app::CalibrateRequest> r;
  std::optional<app::CalibrateOutcome> o;
  std::string summary;
  {
    py::gil_scoped_release release;
    r.emplace(app::ReadCalibrateRequest(args));
    o.emplace(app::RunCalibration(*r, args.max_frames, ToPython(log)));
    summary = SummaryJson([&](JsonWriter* json) {
      WriteCalibrateSummary(o->skeleton, o->options, o->result, o->residuals, json);
    });
  }
  const MarkerResiduals& res = o->residuals;
  py::dict arrays;
  arrays["time"] = o->motion.time;
  arrays["q"] = o->result.ik.q;
  arrays["marker_error"] = o->result.ik.marker_error;
  arrays["frame_rms"] = Column(res.rms);
  arrays["frame_max"] = Column(res.max);
  arrays["ik_cost"] = o->result.ik.cost;
  std::vector<GeometryParameter>& parameters = r->parameters;
  arrays["parameters"] = Skeleton::ExtractParameters(parameters, o->result.geometry);
  VectorX nominal(static_cast<Eigen::Index>(parameters.size()));
  std::vector<std::string> parameter_names, marker_names;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    nominal[static_cast<Eigen::Index>(k)] = parameters[k].nominal();
    parameter_names.push_back(parameters[k].name);
  }
  arrays["nominal_parameters"] = nominal;
  for (const auto& marker : r->markers.markers) marker_names.push_back(marker.name);
  py::dict labels;
  labels["coordinates"] = CoordinateNames(r->model);
  labels["markers"] = marker_names;
  labels["parameters"] = parameter_names;
  // The calibrated skeleton (the command's model.urdf), with the request's coordinate names.
  py::object model = py::cast(o->skeleton.ScaledModel(o->result.geometry));
  model.attr("_coordinate_names") = labels["coordinates"];
  return py::make_tuple(summary, arrays, labels, model);
}

py::tuple Identify(const std::string& config_path, const Log& log) {
  app::IdentifyArgs args;
  args.common.config_path = config_path;
  std::optional<app::IdentifyRequest> request;
  std::optional<IdentifyFromLogsResult> id;
  std::string summary;
  {
    py::gil_scoped_release release;
    request.emplace(app::ReadIdentifyRequest(args));
    id.emplace(app::Identify(*request, ToPython(log)));
    summary = SummaryJson([&](JsonWriter* json) {
      json->Member("command", "identify");
      json->Member("version", app::kVersion);
      WriteIdentifySummary(request->model, request->model_path.string(),
                           app::IdentifyOptions(*request), *id, json);
    });
  }
  const int nv = request->model.nv();
  py::dict arrays;
  const auto add_run = [&](const std::string& prefix, const ProcessedLogs& d,
                           const IdentificationFit& fit, const IdentificationFit& consistent) {
    arrays[(prefix + "time").c_str()] = d.t;
    SetMotion(arrays, prefix, d.q, d.qd, d.qdd);
    arrays[(prefix + "tau").c_str()] = d.tau;
    const MatrixX predicted = SampleRows(fit.predicted, nv);
    arrays[(prefix + "predicted_tau").c_str()] = predicted;
    arrays[(prefix + "residuals").c_str()] = MatrixX(d.tau - predicted);
    arrays[(prefix + "consistent_predicted_tau").c_str()] = SampleRows(consistent.predicted, nv);
  };
  add_run("", id->train, id->fit, id->fit_consistent);
  if (id->has_validation)
    add_run("validation_", id->validation, id->validation_fit, id->validation_fit_consistent);
  arrays["base_parameters"] = id->beta;
  arrays["base_std_dev"] = id->least_squares.std_dev;
  arrays["parameters"] = id->consistent.phi;
  arrays["prior_parameters"] = id->prior;
  py::dict labels;
  labels["joints"] = CoordinateNames(request->model);
  labels["base_parameters"] = id->base.expressions;
  labels["parameters"] = id->base.standard_names;
  return py::make_tuple(summary, arrays, labels);
}

py::tuple Excite(const std::string& config_path, const Log& log) {
  app::ExciteArgs args;
  args.common.config_path = config_path;
  std::optional<app::ExciteRequest> req;
  std::optional<DesignExcitationResult> r;
  std::string summary;
  {
    py::gil_scoped_release release;
    req.emplace(app::ReadExciteRequest(args));
    DesignExcitationOptions options = req->options;
    const auto say = ToPython(log);
    options.progress = say;
    options.design.progress = [&say](int start, int stage, int iteration, double cost) {
      say("start " + std::to_string(start) + " stage " + std::to_string(stage) + " iteration " +
          std::to_string(iteration) + ": cost " + FormatShortest(cost));
      return true;
    };
    r.emplace(DesignExcitation(req->model, options));
    summary = SummaryJson([&](JsonWriter* json) {
      json->Member("command", "excite");
      json->Member("version", app::kVersion);
      json->Member("config", req->config_path);
      WriteExciteSummary(req->model, options, *r, json);
    });
  }
  py::dict arrays;
  arrays["times"] = r->output_times;
  SetMotion(arrays, "", r->q, r->qd, r->qdd);
  arrays["tau"] = r->tau;
  SetMotion(arrays, "baseline_", r->baseline_q, r->baseline_qd, r->baseline_qdd);
  arrays["baseline_tau"] = r->baseline_tau;
  arrays["parameters"] = r->design.params;
  arrays["baseline_parameters"] = r->design.baseline_params;
  py::dict labels;
  labels["joints"] = CoordinateNames(req->model);
  labels["limits"] = r->limit_names;
  return py::make_tuple(summary, arrays, labels);
}

py::tuple Dynamics(const std::string& config_path, const Log& log) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<app::DynamicsConfig> config;
  std::optional<DynamicsReport> report;
  std::string summary;
  {
    py::gil_scoped_release release;
    config.emplace(app::ReadDynamicsFile(config_path));
    const auto say = ToPython(log);
    say("model " + config->request.model.string());
    config->request.trial.progress = [&say](int done, int total) {
      if (done == total) say(std::to_string(done) + " of " + std::to_string(total) + " frames");
    };
    report.emplace(RunDynamics(config->request));
    for (const std::string& note : report->notes) say(note);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary = SummaryJson([&](JsonWriter* json) {
      json->Member("source", config->source);
      WriteDynamicsSummary(config->request, *report, wall, json);
    });
  }
  const TrialDynamicsResult& r = report->result;
  py::dict arrays;
  arrays["time"] = r.time;
  SetMotion(arrays, "", r.q, r.qd, r.qdd);
  arrays["moments"] = r.generalized_forces;
  arrays["powers"] = r.powers;
  arrays["residual_force"] = MatrixX(r.residual_force);
  arrays["residual_moment"] = MatrixX(r.residual_moment);
  py::dict labels;
  labels["coordinates"] = r.coordinate_names;
  labels["moments"] = r.ForceLabels();
  return py::make_tuple(summary, arrays, labels);
}

}  // namespace

void BindCommands(py::module_& m) {
  m.def("_calibrate", &Calibrate, py::arg("config_path"), py::arg("frames"), py::arg("threads"),
        py::arg("log"),
        "_calibrate(config_path, frames, threads, log) -> (summary_json, arrays, labels, model); "
        "motid.calibrate() wraps it.");
  m.def("_identify", &Identify, py::arg("config_path"), py::arg("log"),
        "_identify(config_path, log) -> (summary_json, arrays, labels); motid.identify() wraps "
        "it.");
  m.def("_excite", &Excite, py::arg("config_path"), py::arg("log"),
        "_excite(config_path, log) -> (summary_json, arrays, labels); motid.excite() wraps it.");
  m.def("_dynamics", &Dynamics, py::arg("config_path"), py::arg("log"),
        "_dynamics(config_path, log) -> (summary_json, arrays, labels); motid.dynamics() wraps "
        "it.");
}

}  // namespace motid::python
