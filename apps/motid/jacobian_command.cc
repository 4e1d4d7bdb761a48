#include "jacobian_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/cmtm/jacobian_table.h"

namespace motid::app {
namespace {

constexpr std::string_view kName = "jacobian";

using Of = JacobianOf;

struct JacobianArgs {
  CommonOptions common;
  KeyOptions keys;  // every setting is an option and a config key (options win)
};

struct Request {
  std::string model_spec;
  Model model;
  VectorX q, qd, qdd;
  Of of = Of::kTorque;
  int link = -1;
  JacobianVariables vars = JacobianVariables::kCoordinates;
  bool json = false;
  std::string out_dir;
};

Of ParseOf(const std::string& text, const std::string& what) {
  return Config::EnumFromText<Of>(text, what,
                                  {{"torque", Of::kTorque},
                                   {"torque-row", Of::kTorqueRow},
                                   {"link-motion", Of::kLinkMotion},
                                   {"link-force", Of::kLinkForce},
                                   {"joint-force", Of::kJointForce}});
}

int ParseLink(const Model& model, const std::string& text, const std::string& what) {
  int i = model.FindLink(text);
  if (i < 0) i = model.FindJoint(text);
  if (i < 0) {
    std::string names;
    for (const Link& l : model.links()) names += (names.empty() ? "" : ", ") + l.name;
    throw Error(what + ": no link or joint named '" + text + "' (links: " + names + ")");
  }
  return i;
}

Request Resolve(const JacobianArgs& args) {
  const Settings settings(args.common.config_path, args.keys);
  Request r;
  std::string what;
  const auto model = settings.Text("model", &what);
  if (!model)
    throw Error("--model: no model given (a URDF or .osim path or one of " +
                std::string(kModelSpecHelp) + ")");
  r.model_spec = *model;
  r.model = LoadModel(*model, what);
  const std::string reason = "nv of model " + r.model_spec;
  r.q = settings.State("q", r.model.nv(), reason);
  r.qd = settings.State("qd", r.model.nv(), reason);
  r.qdd = settings.State("qdd", r.model.nv(), reason);
  std::string of_text = "torque";
  if (const auto of = settings.Text("of", &what)) {
    r.of = ParseOf(*of, what);
    of_text = *of;
  }
  if (const auto link = settings.Text("link", &what)) {
    r.link = ParseLink(r.model, *link, what);
  } else if (r.of != Of::kTorque) {
    throw Error("--link: required for --of " + of_text + " (a link or joint name)");
  }
  if (r.of == Of::kTorqueRow && r.link >= 0 && r.model.link(r.link).nv == 0)
    throw Error("--link: joint of link '" + r.model.link(r.link).name + "' is fixed (no torque)");
  if (const auto wrt = settings.Text("wrt", &what)) {
    r.vars =
        Config::EnumFromText<JacobianVariables>(*wrt, what,
                                                {{"coordinates", JacobianVariables::kCoordinates},
                                                 {"tangent", JacobianVariables::kTangent}});
  }
  if (const auto f = settings.Text("format", &what)) {
    r.json = Config::EnumFromText<bool>(*f, what, {{"csv", false}, {"json", true}});
  }
  // The full torque Jacobian is nv x 3 nv: its memory and text grow with nv^2.
  const int nv = r.model.nv();
  const double entries = 3.0 * nv * nv;
  if (r.of == Of::kTorque && entries > kMaxJacobianEntries)
    throw Error("--of torque: the torque Jacobian of model " + r.model_spec +
                " (nv = " + std::to_string(nv) + ") has " + FormatShortest(entries) +
                " entries, more than the bound of " + FormatShortest(kMaxJacobianEntries) +
                "; ask for one joint's row with --of torque-row --link NAME");
  r.out_dir = args.common.out_dir;
  if (!r.out_dir.empty()) PrepareOutputDirectory(r.out_dir, "--out");
  return r;
}

int Run(const Request& r) {
  Progress(kName, "model " + r.model_spec + " (nv = " + std::to_string(r.model.nv()) + ")");
  const JacobianTable table = JacobianTableAt(r.model, r.q, r.qd, r.qdd, r.of, r.link, r.vars);
  const std::string text =
      r.json ? JacobianJson(table, r.model_spec, r.model.nv(), r.vars) : JacobianCsv(table);
  std::cout << text;
  std::cout.flush();
  if (!r.out_dir.empty()) {
    const std::filesystem::path path =
        std::filesystem::path(r.out_dir) / (r.json ? "jacobian.json" : "jacobian.csv");
    WriteFileAtomically(path, text);
    Progress(kName, "wrote " + path.string());
  }
  if (!std::cout) throw std::runtime_error("cannot write to standard output");
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddJacobianCommand(CLI::App* command) {
  auto args = std::make_shared<JacobianArgs>();
  AddCommonOptions(command, &args->common);
  args->keys.Add(
      command,
      {{"model",
        {"MODEL", "a URDF or .osim file or a built-in model: " + std::string(kModelSpecHelp)}}});
  args->keys.Add(command, StateKeys());
  args->keys.Add(
      command,
      {{"of",
        {"WHAT",
         "torque (nv x 3nv, default), torque-row (of --link's joint), link-motion (18 x 3nv), "
         "link-force or joint-force (6 x 3nv)"}},
       {"link", {"NAME", "link (or joint) name for all but torque"}},
       {"wrt",
        {"VARS",
         "coordinates: columns [q | qd | qdd] (default); tangent: [theta | psi | psidot] of the "
         "paper's Eq. 49"}},
       {"format", {"FORMAT", "csv (default) or json"}}});
  command->footer(
      "Columns: 3*nv, ordered [q | qd | qdd], each block in coordinate order, named "
      "'q:<joint>[k]'. Rows: tau:<joint> for torques; dalpha.*, dv.*, dvdot.* ([linear; angular], "
      "link frame) for link motion; df.* or df_joint.* ([force; moment], link frame) for forces. "
      "Torques and forces include gravity. With --out DIR also writes DIR/jacobian.csv (or "
      ".json).");
  return [args] { return Run(Resolve(*args)); };
}

}  // namespace motid::app
