#include "eval_command.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/json_writer.h"
#include "motid/model/coordinate_names.h"
#include "motid/spatial/so3.h"
#include "version.h"

namespace motid::app {

namespace {

constexpr std::string_view kName = "eval";

/// Per-link results: world-frame motion, and the link and joint forces in the link frame.
struct LinkResult {
  WorldMotion world;
  Vector3 rotation_vector;
  Vector6 force;        ///< f_i (Eq. 13), [force; moment]
  Vector6 joint_force;  ///< f_i^{p(i)} (Eq. 38), [force; moment]
};

struct EvalResult {
  std::vector<LinkResult> links;
  VectorX tau;
};

EvalResult Evaluate(const Model& model, const VectorX& q, const VectorX& qd, const VectorX& qdd) {
  // Two workspaces: inverse dynamics leaves the gravity offset in vdot and does not update the
  // world poses, so the true motion comes from forward kinematics.
  Data kinematics(model);
  Data dynamics(model);
  ComputeForwardKinematics(model, q, qd, qdd, &kinematics);
  ComputeInverseDynamics(model, q, qd, qdd, &dynamics);

  EvalResult result;
  result.tau = dynamics.tau;
  result.links.resize(model.num_links());
  bool finite = result.tau.allFinite();
  for (int i = 0; i < model.num_links(); ++i) {
    LinkResult& link = result.links[i];
    link.world = GetWorldMotion(kinematics, i);
    link.rotation_vector = LogSO3(link.world.rotation);
    link.force = dynamics.f[i];
    link.joint_force = dynamics.f_joint[i];
    finite = finite && link.world.position.allFinite() && link.world.rotation.allFinite() &&
             link.world.linear_velocity.allFinite() && link.world.angular_velocity.allFinite() &&
             link.world.linear_acceleration.allFinite() &&
             link.world.angular_acceleration.allFinite() && link.force.allFinite() &&
             link.joint_force.allFinite();
  }
  if (!finite) throw std::runtime_error("the dynamics produced non-finite values at this state");
  return result;
}

std::string CoordinateRange(const Link& link) {
  if (link.nv == 0) return "-";
  if (link.nv == 1) return "q[" + std::to_string(link.idx_v) + "]";
  return "q[" + std::to_string(link.idx_v) + ".." + std::to_string(link.idx_v + link.nv - 1) + "]";
}

// ---- table ----

void Row(std::ostream& out, std::string_view label, const Eigen::Ref<const VectorX>& values,
         std::string_view unit) {
  out << "  " << std::left << std::setw(22) << label << std::right << '[';
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    if (k == 3 && values.size() == 6) out << " |";
    // Values that round to zero print as 0.000000 rather than -0.000000.
    const double x = std::abs(values[k]) < 5e-7 ? 0.0 : values[k];
    out << std::setw(k == 0 ? 10 : 11) << x;
  }
  out << "]  " << unit << '\n';
}

void WriteTable(const EvalRequest& request, const EvalResult& result, std::ostream& out) {
  const Model& model = request.model;
  out << std::fixed << std::setprecision(6);
  out << "model " << model.name() << ": " << model.num_links() << " links, nv = " << model.nv()
      << ", gravity [" << model.gravity().transpose() << "] m/s^2\n";
  out << "world frame for poses, velocities and accelerations; link frame for forces "
         "[force | moment]\n";
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    const LinkResult& r = result.links[i];
    out << "\nlink " << link.name << "  (parent "
        << (link.parent < 0 ? std::string("world") : model.link(link.parent).name) << ", joint "
        << link.joint_name << ": " << JointTypeName(TypeOf(link.joint)) << ", "
        << CoordinateRange(link) << ")\n";
    Row(out, "position", r.world.position, "m");
    Row(out, "rotation vector", r.rotation_vector, "rad");
    Row(out, "linear velocity", r.world.linear_velocity, "m/s");
    Row(out, "angular velocity", r.world.angular_velocity, "rad/s");
    Row(out, "linear acceleration", r.world.linear_acceleration, "m/s^2");
    Row(out, "angular acceleration", r.world.angular_acceleration, "rad/s^2");
    Row(out, "link force f_i", r.force, "N | N m");
    Row(out, "joint force", r.joint_force, "N | N m");
  }
  out << "\njoint torques tau (N m for rotational, N for translational coordinates)\n";
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    if (link.nv == 0) continue;
    Row(out, link.joint_name + " " + CoordinateRange(link), result.tau.segment(link.idx_v, link.nv),
        JointTypeName(TypeOf(link.joint)));
  }
}

// ---- JSON ----

void WriteJson(const EvalRequest& request, const EvalResult& result, std::ostream& out) {
  const Model& model = request.model;
  JsonWriter json(&out);
  json.BeginObject();
  json.Member("command", kName);
  json.Member("version", kVersion);
  json.Key("model");
  json.BeginObject();
  json.Member("spec", request.model_spec);
  json.Member("name", model.name());
  json.Member("num_links", model.num_links());
  json.Member("nv", model.nv());
  json.Member("gravity", model.gravity());
  json.Key("coordinates");  // the names of q's entries (OpenSim's for an .osim model)
  json.BeginArray();
  for (const std::string& name : CoordinateNames(model)) json.String(name);
  json.EndArray();
  json.EndObject();
  json.Key("state");
  json.BeginObject();
  json.Member("q", request.q);
  json.Member("qd", request.qd);
  json.Member("qdd", request.qdd);
  json.EndObject();
  json.Key("frames");
  json.BeginObject();
  json.Member("motion", "world");
  json.Member("forces", "link");
  json.EndObject();
  json.Key("links");
  json.BeginArray();
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    const LinkResult& r = result.links[i];
    json.BeginObject();
    json.Member("index", i);
    json.Member("name", link.name);
    json.Key("parent");
    if (link.parent < 0) {
      json.Null();
    } else {
      json.String(model.link(link.parent).name);
    }
    json.Member("joint", link.joint_name);
    json.Member("joint_type", JointTypeName(TypeOf(link.joint)));
    json.Member("position", r.world.position);
    json.Member("rotation_vector", r.rotation_vector);
    json.Key("rotation_matrix");
    json.Matrix(r.world.rotation);
    json.Member("linear_velocity", r.world.linear_velocity);
    json.Member("angular_velocity", r.world.angular_velocity);
    json.Member("linear_acceleration", r.world.linear_acceleration);
    json.Member("angular_acceleration", r.world.angular_acceleration);
    json.Member("force", r.force);
    json.Member("joint_force", r.joint_force);
    json.EndObject();
  }
  json.EndArray();
  json.Key("joints");
  json.BeginArray();
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    if (link.nv == 0) continue;
    json.BeginObject();
    json.Member("name", link.joint_name);
    json.Member("link", link.name);
    json.Member("type", JointTypeName(TypeOf(link.joint)));
    json.Member("index", link.idx_v);
    json.Member("tau", result.tau.segment(link.idx_v, link.nv));
    json.EndObject();
  }
  json.EndArray();
  json.Member("tau", result.tau);
  json.EndObject();
}

// ---- options ----

struct EvalArgs {
  CommonOptions common;
  std::string model, q, qd, qdd, format;
  CLI::Option* model_option = nullptr;
  CLI::Option* q_option = nullptr;
  CLI::Option* qd_option = nullptr;
  CLI::Option* qdd_option = nullptr;
  CLI::Option* format_option = nullptr;
};

EvalFormat ParseFormat(const std::string& text, const std::string& what) {
  return Config::EnumFromText<EvalFormat>(
      text, what, {{"table", EvalFormat::kTable}, {"json", EvalFormat::kJson}});
}

/// Merges the config file and the command line (which wins) into a validated request.
EvalRequest ResolveRequest(const EvalArgs& args) {
  std::optional<Config> config;
  if (!args.common.config_path.empty()) {
    config = Config::Load(args.common.config_path);
    config->Keys(config->root(), "", {"model", "q", "qd", "qdd", "format"});
  }
  const auto where = [&](std::string_view key) {
    return config->Where(config->root()[std::string(key)], key);
  };

  EvalRequest request;
  std::string model_what = "--model";
  if (*args.model_option) {
    request.model_spec = args.model;
  } else if (config && config->Has("model")) {
    request.model_spec = config->GetString("model");
    model_what = where("model");
  } else {
    throw Error("--model: no model given (pass --model or set 'model' in the config; one of " +
                std::string(kModelSpecHelp) + ")");
  }
  request.model = LoadModel(request.model_spec, model_what);
  const int nv = request.model.nv();
  const std::string reason = "nv of model " + request.model_spec;

  const auto state = [&](CLI::Option* option, const std::string& text, std::string_view key) {
    VectorX values;
    std::string what;
    if (*option) {
      what = "--" + std::string(key);
      values = ParseNumberList(text, what);
    } else if (config && config->Has(key)) {
      what = where(key);
      values = config->GetNumberList(key);
    } else {
      return VectorX(VectorX::Zero(nv));
    }
    CheckSize(values, nv, what, reason);
    return values;
  };
  request.q = state(args.q_option, args.q, "q");
  request.qd = state(args.qd_option, args.qd, "qd");
  request.qdd = state(args.qdd_option, args.qdd, "qdd");

  if (*args.format_option) {
    request.format = ParseFormat(args.format, "--format");
  } else if (config && config->Has("format")) {
    request.format = ParseFormat(config->GetString("format"), where("format"));
  }

  request.out_dir = args.common.out_dir;
  if (!request.out_dir.empty()) PrepareOutputDirectory(request.out_dir, "--out");
  return request;
}

}  // namespace

int RunEval(const EvalRequest& request, std::ostream& out) {
  const Model& model = request.model;
  Progress(kName, "model " + request.model_spec + " (" + std::to_string(model.num_links()) +
                      " links, nv = " + std::to_string(model.nv()) + ")");
  const EvalResult result = Evaluate(model, request.q, request.qd, request.qdd);

  std::ostringstream json;
  WriteJson(request, result, json);
  if (request.format == EvalFormat::kJson) {
    out << json.str();
  } else {
    WriteTable(request, result, out);
  }
  out.flush();
  if (!request.out_dir.empty()) {
    const std::filesystem::path path = std::filesystem::path(request.out_dir) / "eval.json";
    WriteFileAtomically(path, json.str());
    Progress(kName, "wrote " + path.string());
  }
  if (!out) throw std::runtime_error("cannot write the report to standard output");
  return kExitSuccess;
}

SubcommandAction AddEvalCommand(CLI::App* command) {
  auto args = std::make_shared<EvalArgs>();
  AddCommonOptions(command, &args->common);
  args->model_option =
      command
          ->add_option("--model", args->model,
                       "a URDF or .osim file or a built-in model: " + std::string(kModelSpecHelp))
          ->type_name("NAME");
  const std::string list_help = " (nv comma-separated numbers; default zeros)";
  args->q_option =
      command->add_option("--q", args->q, "joint coordinates q" + list_help)->type_name("LIST");
  args->qd_option =
      command->add_option("--qd", args->qd, "joint velocities qd" + list_help)->type_name("LIST");
  args->qdd_option = command->add_option("--qdd", args->qdd, "joint accelerations qdd" + list_help)
                         ->type_name("LIST");
  args->format_option =
      command->add_option("--format", args->format, "report on stdout: table (default) or json")
          ->type_name("FORMAT");
  command->footer(
      "Spherical and free joints use rotation-vector coordinates (3 entries each, free joints 6: "
      "translation then rotation vector).");
  return [args] { return RunEval(ResolveRequest(*args), std::cout); };
}

}  // namespace motid::app
