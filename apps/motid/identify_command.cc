#include "identify_command.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <CLI/CLI.hpp>
#include <Eigen/LU>

#include "motid/core/json_writer.h"
#include "motid/ident/base_parameters.h"
#include "motid/ident/consistent.h"
#include "motid/ident/estimation.h"
#include "motid/ident/identify_summary.h"
#include "motid/ident/signal.h"
#include "motid/io/csv.h"
#include "motid/io/number_format.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/urdf.h"
#include "motid/viz/axis_labels.h"
#include "motid/viz/plot.h"
#include "parameters_config.h"
#include "version.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kName = "identify";

// ---- results ----

std::string Csv(double x) { return FormatShortest(x); }

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void WriteTorquePlot(const fs::path& path, const std::string& title, const ProcessedLogs& d,
                     const VectorX& predicted, const std::vector<std::string>& joints,
                     const Model& robot) {
  const int nv = static_cast<int>(joints.size());
  std::vector<PlotPanel> panels;
  // At most ~2000 points per curve keep the picture readable.
  const Eigen::Index n = d.t.size();
  const Eigen::Index step = std::max<Eigen::Index>(1, n / 2000);
  for (int j = 0; j < nv; ++j) {
    PlotPanel panel;
    PlotSeries measured, model;
    measured.label = "measured";
    model.label = "predicted";
    model.style = LineStyle::kDashed;
    measured.line_width = model.line_width = 1.5;
    for (Eigen::Index k = 0; k < n; k += step) {
      measured.x.push_back(d.t[k]);
      model.x.push_back(d.t[k]);
      measured.y.push_back(d.tau(k, j));
      model.y.push_back(predicted[k * nv + j]);
    }
    panel.series = {measured, model};
    panel.options.title = joints[j];
    panel.options.x_label = AxisLabel("time", "s");
    panel.options.y_label = JointQuantityLabel(robot, j, JointQuantity::kTorque);
    panel.options.width = 600;
    panel.options.height = 300;
    panels.push_back(panel);
  }
  WritePlotGrid(path.string(), panels, nv > 4 ? 2 : 1, title);
}

}  // namespace

IdentifyFromLogsOptions IdentifyOptions(const IdentifyRequest& request) {
  IdentifyFromLogsOptions options;
  options.transmission = request.transmission;
  options.processing = request.processing;
  options.regressor = request.regressor;
  options.method = request.method;
  options.prior_weight = request.prior_weight;
  options.condition_warning = request.condition_warning;
  options.validation_fraction = request.validation_fraction;
  return options;
}

IdentifyFromLogsResult Identify(const IdentifyRequest& request,
                                const std::function<void(const std::string&)>& progress) {
  const Model& model = request.model;
  IdentifyFromLogsOptions options = IdentifyOptions(request);
  const std::string model_line = "model " + request.model_path.string() + " (" +
                                 std::to_string(model.num_links()) +
                                 " links, nv = " + std::to_string(model.nv()) + "): ";
  bool first = true;
  options.progress = [&](const std::string& line) {
    if (progress) progress(first ? model_line + line : line);
    first = false;
  };
  const JointLogs logs = ReadJointLogs(request.data, model);
  std::optional<JointLogs> validation_logs;
  if (request.validation) validation_logs = ReadJointLogs(*request.validation, model);
  return IdentifyFromLogs(model, logs, validation_logs, options);
}

int RunIdentify(const IdentifyRequest& request, std::ostream& out) {
  const Model& model = request.model;
  const int nv = model.nv();
  const std::vector<std::string> joints = CoordinateNames(model);
  const IdentifyFromLogsResult id =
      Identify(request, [](const std::string& line) { Progress(kName, line); });
  const ProcessedLogs &train = id.train, &valid = id.validation;
  const bool has_validation = id.has_validation;
  const BaseParameters& base = id.base;
  const LeastSquaresResult& ls = id.least_squares;
  const ConsistentResult& consistent = id.consistent;
  const IdentificationFit &fit = id.fit, &fit_valid = id.validation_fit;
  const VectorX &beta = id.beta, &prior = id.prior;
  const int p = id.num_standard_parameters, r = base.rank();
  const char* method_name = IdentifyMethodName(request.method);
  // ---- report ----
  std::ostringstream json_text;
  {
    JsonWriter json(&json_text);
    json.BeginObject();
    json.Member("command", kName);
    json.Member("version", kVersion);
    WriteIdentifySummary(model, request.model_path.string(), IdentifyOptions(request), id, &json);
    json.EndObject();
  }

  // ---- summary on stdout ----
  out << "model " << model.name() << ": nv = " << nv << ", " << p << " standard and " << r
      << " base parameters, method " << method_name << "\n";
  out << "training: " << train.t.size() << " samples; condition number "
      << FormatDigits(ls.condition_number, 4) << "; relative error "
      << FormatDigits(fit.relative_error, 4) << "\n";
  bool any_translation = false;
  for (int j = 0; j < nv; ++j) any_translation = any_translation || IsTranslation(model, j);
  const std::string unit = any_translation ? "N m or N" : "N m";
  std::vector<TableColumn> columns = {{"rms tau", unit, 4}, {"rms residual", unit, 4}};
  if (has_validation) columns.push_back({"validation rms", unit, 4});
  MatrixX rms(nv, static_cast<Eigen::Index>(columns.size()));
  for (int j = 0; j < nv; ++j) {
    rms(j, 0) = ls.rms_measured[j];
    rms(j, 1) = fit.rms_residual[j];
    if (has_validation) rms(j, 2) = fit_valid.rms_residual[j];
  }
  out << FormatTable("joint", joints, columns, rms);
  out << "\nbase parameters (SI units: kg, kg m, kg m^2; friction N m s/rad and N m; rotor inertia "
         "kg m^2)\n";
  out << std::setw(5) << "index" << std::setw(12) << "value" << std::setw(11) << "sigma [%]"
      << "  combination\n";
  for (int k = 0; k < r; ++k)
    out << std::setw(5) << k + 1 << std::setw(12) << FormatDigits(beta[k], 5) << std::setw(11)
        << FormatDigits(ls.relative_std_percent[k], 3) << "  " << base.expressions[k] << "\n";
  out.flush();
  if (!out) throw std::runtime_error("cannot write the report to standard output");

  if (!request.out_dir.empty()) {
    const fs::path dir(request.out_dir);
    std::ostringstream b;
    b << "index,expression,value,std_dev,relative_std_percent\n";
    for (int k = 0; k < r; ++k)
      b << k + 1 << "," << Quote(base.expressions[k]) << "," << Csv(beta[k]) << ","
        << Csv(ls.std_dev[k]) << "," << Csv(ls.relative_std_percent[k]) << "\n";
    WriteFileAtomically(dir / "base_parameters.csv", b.str());
    std::ostringstream s;
    s << "name,value,prior\n";
    for (int c = 0; c < p; ++c)
      s << base.standard_names[c] << "," << Csv(consistent.phi[c]) << "," << Csv(prior[c]) << "\n";
    WriteFileAtomically(dir / "standard_parameters.csv", s.str());
    try {
      WriteUrdf(ModelWithParameters(model, consistent.phi), (dir / "identified.urdf").string());
    } catch (const Error& e) {
      throw std::runtime_error(std::string("identified.urdf: ") + e.what());
    }
    WriteFileAtomically(dir / "report.json", json_text.str());
    try {
      WriteTorquePlot(dir / "torques.png", "training: measured and predicted torques", train,
                      fit.predicted, joints, model);
      if (has_validation)
        WriteTorquePlot(dir / "validation_torques.png",
                        "validation: measured and predicted torques", valid, fit_valid.predicted,
                        joints, model);
    } catch (const Error& e) {
      throw std::runtime_error(e.what());
    }
    Progress(kName, "wrote " + dir.string() +
                        "/{base_parameters.csv, standard_parameters.csv, identified.urdf, "
                        "report.json, torques.png" +
                        (has_validation ? std::string(", validation_torques.png}") : "}"));
  }
  return kExitSuccess;
}

// ---- configuration ----

namespace {

IdentifyMethod ParseMethod(const std::string& text, const std::string& what) {
  return Config::EnumFromText<IdentifyMethod>(text, what,
                                              {{"ols", IdentifyMethod::kOls},
                                               {"wls", IdentifyMethod::kWls},
                                               {"consistent", IdentifyMethod::kConsistent}});
}

IdentifyData ReadDataSection(const Config& in, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) throw Error(in.Where(node, key) + ": expected a mapping");
  in.Keys(node, key, {"layout", "file", "q", "qd", "tau", "time", "rate"});
  IdentifyData d;
  if (node["layout"])
    d.layout = in.Enum<IdentifyData::Layout>(node["layout"], key + ".layout",
                                             {{"csv", IdentifyData::Layout::kCsv},
                                              {"tables", IdentifyData::Layout::kTables},
                                              {"stacked", IdentifyData::Layout::kStacked}});
  if (d.layout == IdentifyData::Layout::kCsv) {
    if (!node["file"]) throw Error(in.Where(node, key) + ": layout csv needs 'file'");
    d.csv = in.Path(node["file"], key + ".file");
    return d;
  }
  for (const char* need : {"q", "tau"})
    if (!node[need])
      throw Error(in.Where(node, key) + ": layout " +
                  (d.layout == IdentifyData::Layout::kTables ? "tables" : "stacked") + " needs '" +
                  need + "'");
  d.q = in.Path(node["q"], key + ".q");
  d.tau = in.Path(node["tau"], key + ".tau");
  if (node["qd"]) d.qd = in.Path(node["qd"], key + ".qd");
  if (node["time"]) d.time = in.Path(node["time"], key + ".time");
  if (node["rate"]) {
    d.rate_hz = in.Number(node["rate"], key + ".rate");
    if (!(d.rate_hz > 0.0)) throw Error(in.Where(node["rate"], key + ".rate") + ": must be > 0");
  }
  if (d.time.empty() && d.rate_hz <= 0.0)
    throw Error(in.Where(node, key) + ": give 'time' (a file) or 'rate' (Hz)");
  return d;
}

}  // namespace

IdentifyRequest ReadIdentifyRequest(const IdentifyArgs& args) {
  if (args.common.config_path.empty())
    throw Error("CONFIG: motid identify needs a config file (see 'motid identify --help')");
  const Config config = Config::Load(args.common.config_path);
  const YAML::Node& root = config.root();
  config.Keys(
      root, "",
      {"project_root", "model", "urdf_inertials", "data", "validation", "validation_fraction",
       "transmission", "processing", "parameters", "method", "prior_weight", "condition_warning"});
  const Config& in = config;

  IdentifyRequest request;
  request.config_path = args.common.config_path;
  if (!root["model"]) throw Error(config.path() + ": no 'model' (a URDF file)");
  request.model_path = in.Path(root["model"], "model");
  if (root["urdf_inertials"])
    request.read_urdf_inertials = in.Enum<bool>(root["urdf_inertials"], "urdf_inertials",
                                                {{"read", true}, {"ignore", false}});
  request.model =
      LoadModel(request.model_path.string(), in.Where(root["model"], "model"),
                {.read_inertials = request.read_urdf_inertials, .read_geometry = false});
  const int nv = request.model.nv();
  if (nv == 0) throw Error(in.Where(root["model"], "model") + ": the model has no joints");

  if (!root["data"]) throw Error(config.path() + ": no 'data' section");
  request.data = ReadDataSection(in, root["data"], "data");
  if (root["validation"])
    request.validation = ReadDataSection(in, root["validation"], "validation");
  if (root["validation_fraction"]) {
    request.validation_fraction = in.Number(root["validation_fraction"], "validation_fraction");
    if (!(request.validation_fraction >= 0.0 && request.validation_fraction < 1.0))
      throw Error(in.Where(root["validation_fraction"], "validation_fraction") +
                  ": must lie in [0, 1)");
  }

  if (const YAML::Node t = root["transmission"]) {
    config.Keys(t, "transmission", {"gear_ratios", "couplings", "position_offsets", "motor_terms"});
    IdentifyTransmission& tr = request.transmission;
    tr.enabled = true;
    tr.R = MatrixX::Identity(nv, nv);
    tr.offsets = VectorX::Zero(nv);
    if (t["gear_ratios"]) {
      const VectorX g = in.Numbers(t["gear_ratios"], "transmission.gear_ratios");
      CheckSize(g, nv, in.Where(t["gear_ratios"], "transmission.gear_ratios"), "nv of the model");
      tr.R.diagonal() = g;
    }
    if (const YAML::Node c = t["couplings"]) {
      if (!c.IsSequence())
        throw Error(in.Where(c, "transmission.couplings") +
                    ": expected a list of [row, column, value]");
      for (std::size_t i = 0; i < c.size(); ++i) {
        const std::string key = "transmission.couplings[" + std::to_string(i) + "]";
        const VectorX e = in.Numbers(c[i], key);
        if (e.size() != 3 || e[0] != std::floor(e[0]) || e[1] != std::floor(e[1]) || e[0] < 1 ||
            e[1] < 1 || e[0] > nv || e[1] > nv)
          throw Error(in.Where(c[i], key) +
                      ": expected [row, column, value] with row and column in 1.." +
                      std::to_string(nv));
        tr.R(static_cast<int>(e[0]) - 1, static_cast<int>(e[1]) - 1) = e[2];
      }
    }
    if (t["position_offsets"]) {
      tr.offsets = in.Numbers(t["position_offsets"], "transmission.position_offsets");
      CheckSize(tr.offsets, nv, in.Where(t["position_offsets"], "transmission.position_offsets"),
                "nv of the model");
    }
    if (t["motor_terms"]) tr.motor_terms = in.Bool(t["motor_terms"], "transmission.motor_terms");
    if (!(std::abs(tr.R.determinant()) > 1e-12))
      throw Error(in.Where(t, "transmission") + ": the motor-to-joint matrix is singular");
  }

  if (const YAML::Node pr = root["processing"]) {
    config.Keys(pr, "processing",
                {"resample_hz", "time_range", "lowpass_hz", "filter_torques", "filter_order",
                 "trim", "decimate"});
    IdentifyProcessing& p = request.processing;
    if (pr["resample_hz"]) p.resample_hz = in.Number(pr["resample_hz"], "processing.resample_hz");
    if (pr["time_range"]) {
      const VectorX r = in.Numbers(pr["time_range"], "processing.time_range");
      if (r.size() != 2 || !(r[1] > r[0]))
        throw Error(in.Where(pr["time_range"], "processing.time_range") +
                    ": expected [begin, end] with end > begin");
      p.time_begin = r[0];
      p.time_end = r[1];
    }
    if (pr["lowpass_hz"]) p.lowpass_hz = in.Number(pr["lowpass_hz"], "processing.lowpass_hz");
    if (pr["filter_torques"])
      p.filter_torques = in.Bool(pr["filter_torques"], "processing.filter_torques");
    if (pr["filter_order"])
      p.filter_order = in.Integer(pr["filter_order"], "processing.filter_order", 1, 20);
    if (pr["trim"]) p.trim = in.Integer(pr["trim"], "processing.trim", 0, 1000000);
    if (pr["decimate"]) p.decimate = in.Integer(pr["decimate"], "processing.decimate", 1, 100000);
  }

  if (const YAML::Node pa = root["parameters"]) ReadRegressorParameters(in, pa, &request.regressor);
  if (args.method_option && *args.method_option) {
    request.method = ParseMethod(args.method, "--method");
  } else if (root["method"]) {
    request.method =
        ParseMethod(in.String(root["method"], "method"), in.Where(root["method"], "method"));
  }
  if (root["prior_weight"]) {
    request.prior_weight = in.Number(root["prior_weight"], "prior_weight");
    if (!(request.prior_weight >= 0.0))
      throw Error(in.Where(root["prior_weight"], "prior_weight") + ": must be >= 0");
  }
  if (root["condition_warning"])
    request.condition_warning = in.Number(root["condition_warning"], "condition_warning");

  request.out_dir = args.common.out_dir;
  if (!request.out_dir.empty()) PrepareOutputDirectory(request.out_dir, "--out");
  return request;
}

SubcommandAction AddIdentifyCommand(CLI::App* command) {
  auto args = std::make_shared<IdentifyArgs>();
  AddCommonOptions(command, &args->common);
  args->method_option =
      command
          ->add_option("--method", args->method,
                       "ols, wls (default) or consistent (overrides the config's 'method')")
          ->type_name("METHOD");
  command->footer(
      "The config names the URDF, the data files and the processing; docs/identification.md "
      "describes every key. With --out DIR: base_parameters.csv, standard_parameters.csv, "
      "identified.urdf, report.json, torques.png (and validation_torques.png).");
  return [args] { return RunIdentify(ReadIdentifyRequest(*args), std::cout); };
}

}  // namespace motid::app
