// motid: one command with subcommands, each in its own file (docs/apps.md).
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "calibrate_command.h"
#include "common.h"
#include "convert_command.h"
#include "dynamics_command.h"
#include "eval_command.h"
#include "excite_command.h"
#include "identify_command.h"
#include "jacobian_command.h"
#include "optimize_command.h"
#include "render_command.h"
#include "version.h"

namespace motid::app {
namespace {

// The subcommand registry: a new subcommand adds its file and one line here.
constexpr Subcommand kSubcommands[] = {
    {"eval", "kinematics and dynamics of a model (URDF or built-in) at one state (q, qd, qdd)",
     &AddEvalCommand},
    {"convert", "marker and trajectory files between C3D, TRC, MOT/STO and CSV, by extension",
     &AddConvertCommand},
    {"jacobian", "an analytical Jacobian (torques, joint or link forces, link motion) at one state",
     &AddJacobianCommand},
    {"optimize", "a trajectory optimization from a YAML config (costs, constraints, B-splines)",
     &AddOptimizeCommand},
    {"render", "a model at a configuration or along a trajectory, with markers, to PNG or video",
     &AddRenderCommand},
    {"identify", "inertial parameters, friction and rotor inertias from a logged run",
     &AddIdentifyCommand},
    {"calibrate", "a subject-specific skeleton and joint angles from marker trials",
     &AddCalibrateCommand},
    {"excite", "an exciting trajectory for identification within the robot's limits",
     &AddExciteCommand},
    {"dynamics", "joint moments, powers and root residuals of a measured trial (force plates)",
     &AddDynamicsCommand},
};

void PrintError(std::string_view prefix, std::string_view message) {
  std::cerr << prefix << ": error: " << message << '\n';
}

int Main(int argc, char** argv) {
  CLI::App app("motid: motion identification and optimization of robots and human skeletons",
               "motid");
  app.set_version_flag("--version", "motid " + std::string(kVersion));
  app.require_subcommand(1);
  app.footer("Exit status: 0 success, 1 the computation failed, 2 bad input.");

  struct Registered {
    std::string_view name;
    CLI::App* command;
    SubcommandAction action;
  };
  std::vector<Registered> registered;
  for (const Subcommand& sub : kSubcommands) {
    CLI::App* command = app.add_subcommand(std::string(sub.name), std::string(sub.summary));
    registered.push_back({sub.name, command, sub.add(command)});
  }

  // CLI11 reports a mistyped subcommand only as "A subcommand is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const Subcommand& sub : kSubcommands) {
      known = known || sub.name == argv[1];
      names += (names.empty() ? "" : ", ") + std::string(sub.name);
    }
    if (!known) {
      PrintError("motid", "unknown subcommand '" + std::string(argv[1]) + "' (one of: " + names +
                              "; see 'motid --help')");
      return kExitBadInput;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::vector<CLI::App*> chosen = app.get_subcommands();
    const std::string prefix = chosen.empty() ? "motid" : "motid " + chosen.front()->get_name();
    PrintError(prefix, std::string(e.what()) + " (see '" + prefix + " --help')");
    return kExitBadInput;
  }

  for (const Registered& r : registered) {
    if (!r.command->parsed()) continue;
    const std::string prefix = "motid " + std::string(r.name);
    try {
      return r.action();
    } catch (const Error& e) {  // bad input (exit 2) or a failed computation (exit 1)
      PrintError(prefix, e.what());
      return ExitCodeOf(e.tier());
    } catch (const std::exception& e) {
      PrintError(prefix, e.what());
      return kExitFailure;
    }
  }
  return kExitBadInput;  // unreachable: require_subcommand(1) guarantees a parsed subcommand
}

}  // namespace
}  // namespace motid::app

int main(int argc, char** argv) { return motid::app::Main(argc, argv); }
