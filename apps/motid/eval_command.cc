#include "eval_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/cmtm/state_report.h"
#include "motid/core/json_writer.h"

namespace motid::app {

namespace {

constexpr std::string_view kName = "eval";

// ---- options ----

struct EvalArgs {
  CommonOptions common;
  KeyOptions keys;  // every setting is an option and a config key (options win)
};

/// Merges the config file and the command line (which wins) into a validated request.
EvalRequest ResolveRequest(const EvalArgs& args) {
  const Settings settings(args.common.config_path, args.keys);
  EvalRequest request;
  std::string what;
  const auto model = settings.Text("model", &what);
  if (!model)
    throw Error("--model: no model given (pass --model or set 'model' in the config; one of " +
                std::string(kModelSpecHelp) + ")");
  request.model_spec = *model;
  request.model = LoadModel(request.model_spec, what);
  const int nv = request.model.nv();
  const std::string reason = "nv of model " + request.model_spec;
  request.q = settings.State("q", nv, reason);
  request.qd = settings.State("qd", nv, reason);
  request.qdd = settings.State("qdd", nv, reason);
  if (const auto format = settings.Text("format", &what))
    request.format = Config::EnumFromText<EvalFormat>(
        *format, what, {{"table", EvalFormat::kTable}, {"json", EvalFormat::kJson}});
  request.out_dir = args.common.out_dir;
  if (!request.out_dir.empty()) PrepareOutputDirectory(request.out_dir, "--out");
  return request;
}

}  // namespace

int RunEval(const EvalRequest& request, std::ostream& out) {
  const Model& model = request.model;
  Progress(kName, "model " + request.model_spec + " (" + std::to_string(model.num_links()) +
                      " links, nv = " + std::to_string(model.nv()) + ")");
  const StateReport result = EvaluateState(model, request.q, request.qd, request.qdd);

  std::ostringstream text;
  JsonWriter json(&text);
  json.BeginObject();
  WriteCommandMembers(kName, &json);
  WriteStateReportMembers(model, request.model_spec, result, &json);
  json.EndObject();
  if (request.format == EvalFormat::kJson) {
    out << text.str();
  } else {
    WriteStateTable(model, result, out);
  }
  out.flush();
  if (!request.out_dir.empty()) {
    const std::filesystem::path path = std::filesystem::path(request.out_dir) / "eval.json";
    WriteFileAtomically(path, text.str());
    Progress(kName, "wrote " + path.string());
  }
  if (!out) throw std::runtime_error("cannot write the report to standard output");
  return kExitSuccess;
}

SubcommandAction AddEvalCommand(CLI::App* command) {
  auto args = std::make_shared<EvalArgs>();
  AddCommonOptions(command, &args->common);
  args->keys.Add(
      command,
      {{"model",
        {"NAME", "a URDF or .osim file or a built-in model: " + std::string(kModelSpecHelp)}}});
  args->keys.Add(command, StateKeys());
  args->keys.Add(command, {{"format", {"FORMAT", "report on stdout: table (default) or json"}}});
  command->footer(
      "Spherical and free joints use rotation-vector coordinates (3 entries each, free joints 6: "
      "translation then rotation vector).");
  return [args] { return RunEval(ResolveRequest(*args), std::cout); };
}

}  // namespace motid::app
