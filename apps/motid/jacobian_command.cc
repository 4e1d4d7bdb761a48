#include "jacobian_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/cmtm/jacobians.h"
#include "motid/model/coordinate_names.h"

namespace motid::app {
namespace {

constexpr std::string_view kName = "jacobian";

enum class Of { kTorque, kTorqueRow, kLinkMotion, kLinkForce, kJointForce };

struct JacobianArgs {
  CommonOptions common;
  std::string model, q, qd, qdd, of = "torque", link, wrt = "coordinates", format = "csv";
  CLI::Option *model_option = nullptr, *q_option = nullptr, *qd_option = nullptr,
              *qdd_option = nullptr, *of_option = nullptr, *link_option = nullptr,
              *wrt_option = nullptr, *format_option = nullptr;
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
  std::optional<Config> config;
  if (!args.common.config_path.empty()) {
    config = Config::Load(args.common.config_path);
    config->Keys(config->root(), "", {"model", "q", "qd", "qdd", "of", "link", "wrt", "format"});
  }
  const auto where = [&](std::string_view key) {
    return config->Where(config->root()[std::string(key)], key);
  };
  // A command-line option wins over the config's key.
  const auto text = [&](CLI::Option* option, const std::string& value, std::string_view key,
                        std::string* what) -> std::optional<std::string> {
    if (*option) {
      *what = "--" + std::string(key);
      return value;
    }
    if (config && config->Has(key)) {
      *what = where(key);
      return config->GetString(key);
    }
    return std::nullopt;
  };
  Request r;
  std::string what;
  const auto model = text(args.model_option, args.model, "model", &what);
  if (!model)
    throw Error("--model: no model given (a URDF or .osim path or one of " +
                std::string(kModelSpecHelp) + ")");
  r.model_spec = *model;
  r.model = LoadModel(*model, what);
  const int nv = r.model.nv();
  const auto state = [&](CLI::Option* option, const std::string& value, std::string_view key) {
    VectorX v;
    std::string w;
    if (*option) {
      w = "--" + std::string(key);
      v = ParseNumberList(value, w);
    } else if (config && config->Has(key)) {
      w = where(key);
      v = config->GetNumberList(key);
    } else {
      return VectorX(VectorX::Zero(nv));
    }
    CheckSize(v, nv, w, "nv of model " + r.model_spec);
    return v;
  };
  r.q = state(args.q_option, args.q, "q");
  r.qd = state(args.qd_option, args.qd, "qd");
  r.qdd = state(args.qdd_option, args.qdd, "qdd");
  if (const auto of = text(args.of_option, args.of, "of", &what)) r.of = ParseOf(*of, what);
  if (const auto link = text(args.link_option, args.link, "link", &what)) {
    r.link = ParseLink(r.model, *link, what);
  } else if (r.of != Of::kTorque) {
    throw Error("--link: required for --of " + args.of + " (a link or joint name)");
  }
  if (r.of == Of::kTorqueRow && r.link >= 0 && r.model.link(r.link).nv == 0)
    throw Error("--link: joint of link '" + r.model.link(r.link).name + "' is fixed (no torque)");
  if (const auto wrt = text(args.wrt_option, args.wrt, "wrt", &what)) {
    r.vars =
        Config::EnumFromText<JacobianVariables>(*wrt, what,
                                                {{"coordinates", JacobianVariables::kCoordinates},
                                                 {"tangent", JacobianVariables::kTangent}});
  }
  if (const auto f = text(args.format_option, args.format, "format", &what)) {
    r.json = Config::EnumFromText<bool>(*f, what, {{"csv", false}, {"json", true}});
  }
  // The full torque Jacobian is nv x 3 nv: its memory and text grow with nv^2.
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

// Column names: [q | qd | qdd] (or [theta | psi | psidot]) per coordinate.
std::vector<std::string> ColumnNames(const Model& model, JacobianVariables vars) {
  const char* names[2][3] = {{"q", "qd", "qdd"}, {"theta", "psi", "psidot"}};
  const int form = vars == JacobianVariables::kCoordinates ? 0 : 1;
  const std::vector<std::string> coordinates = CoordinateNames(model);
  std::vector<std::string> out;
  for (int b = 0; b < 3; ++b)
    for (const std::string& c : coordinates) out.push_back(std::string(names[form][b]) + ":" + c);
  return out;
}

std::vector<std::string> RowNames(const Request& r) {
  std::vector<std::string> out;
  const char* axes[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  auto six = [&](std::string_view prefix) {
    for (const char* a : axes) {
      std::ostringstream name;
      name << prefix << '.' << a;
      out.push_back(name.str());
    }
  };
  switch (r.of) {
    case Of::kTorque:
      for (const std::string& c : CoordinateNames(r.model)) out.push_back("tau:" + c);
      break;
    case Of::kTorqueRow: {
      const Link& l = r.model.link(r.link);
      const std::vector<std::string> coordinates = CoordinateNames(r.model);
      for (int k = 0; k < l.nv; ++k) out.push_back("tau:" + coordinates[l.idx_v + k]);
      break;
    }
    case Of::kLinkMotion:
      six("dalpha");
      six("dv");
      six("dvdot");
      break;
    case Of::kLinkForce:
      six("df");
      break;
    case Of::kJointForce:
      six("df_joint");
      break;
  }
  return out;
}

MatrixX Compute(Request& r) {
  const int nv = r.model.nv();
  Data d(r.model);
  const JacobianTermsKind kind =
      r.of == Of::kLinkMotion ? JacobianTermsKind::kKinematics : JacobianTermsKind::kDynamics;
  ComputeJacobianTerms(r.model, r.q, r.qd, r.qdd, kind, &d);
  MatrixX J;
  switch (r.of) {
    case Of::kTorque:
      J.resize(nv, 3 * nv);
      GetTorqueJacobian(r.model, &d, r.vars, J);
      break;
    case Of::kTorqueRow:
      J.resize(r.model.link(r.link).nv, 3 * nv);
      GetTorqueJacobianRows(r.model, d, r.link, r.vars, J);
      break;
    case Of::kLinkMotion:
      J.resize(18, 3 * nv);
      GetLinkMotionJacobian(r.model, d, r.link, r.vars, J);
      break;
    case Of::kLinkForce:
      J.resize(6, 3 * nv);
      GetLinkForceJacobian(r.model, d, r.link, r.vars, J);
      break;
    case Of::kJointForce:
      J.resize(6, 3 * nv);
      GetJointForceJacobian(r.model, d, r.link, r.vars, J);
      break;
  }
  if (!J.allFinite()) throw std::runtime_error("the Jacobian has non-finite entries at this state");
  return J;
}

std::string Csv(const MatrixX& J, const std::vector<std::string>& rows,
                const std::vector<std::string>& cols) {
  std::ostringstream s;
  s << "row";
  for (const std::string& c : cols) s << "," << c;
  s << "\n";
  for (int i = 0; i < J.rows(); ++i) {
    s << rows[i];
    for (int j = 0; j < J.cols(); ++j) s << "," << FormatShortest(J(i, j));
    s << "\n";
  }
  return s.str();
}

std::string Quoted(const std::string& x) { return "\"" + x + "\""; }

std::string Json(const Request& r, const MatrixX& J, const std::vector<std::string>& rows,
                 const std::vector<std::string>& cols) {
  std::ostringstream s;
  s << "{\n  \"model\": " << Quoted(r.model_spec) << ",\n  \"nv\": " << r.model.nv()
    << ",\n  \"variables\": "
    << Quoted(r.vars == JacobianVariables::kCoordinates ? "coordinates" : "tangent")
    << ",\n  \"rows\": [";
  for (size_t i = 0; i < rows.size(); ++i) s << (i ? ", " : "") << Quoted(rows[i]);
  s << "],\n  \"columns\": [";
  for (size_t i = 0; i < cols.size(); ++i) s << (i ? ", " : "") << Quoted(cols[i]);
  s << "],\n  \"matrix\": [\n";
  for (int i = 0; i < J.rows(); ++i) {
    s << "    [";
    for (int j = 0; j < J.cols(); ++j) s << (j ? ", " : "") << FormatShortest(J(i, j));
    s << "]" << (i + 1 < J.rows() ? "," : "") << "\n";
  }
  s << "  ]\n}\n";
  return s.str();
}

int Run(Request r) {
  Progress(kName, "model " + r.model_spec + " (nv = " + std::to_string(r.model.nv()) + ")");
  const MatrixX J = Compute(r);
  const std::vector<std::string> rows = RowNames(r), cols = ColumnNames(r.model, r.vars);
  const std::string text = r.json ? Json(r, J, rows, cols) : Csv(J, rows, cols);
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
  args->model_option =
      command
          ->add_option("--model", args->model,
                       "a URDF or .osim file or a built-in model: " + std::string(kModelSpecHelp))
          ->type_name("MODEL");
  const std::string list_help = " (nv comma-separated numbers; default zeros)";
  args->q_option =
      command->add_option("--q", args->q, "joint coordinates" + list_help)->type_name("LIST");
  args->qd_option =
      command->add_option("--qd", args->qd, "joint velocities" + list_help)->type_name("LIST");
  args->qdd_option =
      command->add_option("--qdd", args->qdd, "joint accelerations" + list_help)->type_name("LIST");
  args->of_option =
      command
          ->add_option("--of", args->of,
                       "torque (nv x 3nv, default), torque-row (of --link's joint), link-motion "
                       "(18 x 3nv), link-force or joint-force (6 x 3nv)")
          ->type_name("WHAT");
  args->link_option =
      command->add_option("--link", args->link, "link (or joint) name for all but torque")
          ->type_name("NAME");
  args->wrt_option =
      command
          ->add_option("--wrt", args->wrt,
                       "coordinates: columns [q | qd | qdd] (default); tangent: [theta | psi | "
                       "psidot] of the paper's Eq. 49")
          ->type_name("VARS");
  args->format_option =
      command->add_option("--format", args->format, "csv (default) or json")->type_name("FORMAT");
  command->footer(
      "Columns: 3*nv, ordered [q | qd | qdd], each block in coordinate order, named "
      "'q:<joint>[k]'. Rows: tau:<joint> for torques; dalpha.*, dv.*, dvdot.* ([linear; angular], "
      "link frame) for link motion; df.* or df_joint.* ([force; moment], link frame) for forces. "
      "Torques and forces include gravity. With --out DIR also writes DIR/jacobian.csv (or "
      ".json).");
  return [args] { return Run(Resolve(*args)); };
}

}  // namespace motid::app
