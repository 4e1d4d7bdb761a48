#include "convert_command.h"

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "motid/io/convert.h"

namespace motid::app {
namespace {

constexpr std::string_view kName = "convert";

struct ConvertArgs {
  std::string in, out, units, angles, forces;
  double cop_threshold = 0.0;
  CLI::Option *units_option = nullptr, *angles_option = nullptr, *forces_option = nullptr;
};

int Run(const ConvertArgs& a) {
  ConvertOptions options;
  if (*a.units_option) {
    options.units = ParseLengthUnit(a.units);
    if (!options.units) throw Config::EnumError("--units", a.units, "m, cm, mm");
  }
  if (*a.angles_option) {
    options.angles = Config::EnumFromText<AngleUnit>(
        a.angles, "--angles", {{"deg", AngleUnit::kDegree}, {"rad", AngleUnit::kRadian}});
  }
  if (*a.forces_option) {
    options.forces = Config::EnumFromText<ForcePlatePoint>(
        a.forces, "--forces",
        {{"origin", ForcePlatePoint::kOrigin}, {"cop", ForcePlatePoint::kCop}});
  }
  options.cop_threshold = a.cop_threshold;
  options.prepare_output_folder = [](const std::filesystem::path& folder) {
    PrepareOutputDirectory(folder, "OUT");
  };
  const ConvertResult result = ConvertFile(a.in, a.out, options);
  Progress(kName, "wrote " + result.description + " to " + a.out);
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddConvertCommand(CLI::App* command) {
  auto args = std::make_shared<ConvertArgs>();
  command->add_option("IN", args->in, "input: .c3d, .trc, .mot, .sto or .csv")->required();
  command->add_option("OUT", args->out, "output: .trc, .csv, .mot or .sto")->required();
  args->units_option = command
                           ->add_option("--units", args->units,
                                        "length units of marker output: m, cm or mm "
                                        "(default: those of the input)")
                           ->type_name("UNIT");
  args->angles_option =
      command
          ->add_option("--angles", args->angles,
                       "angles of table output: deg or rad (columns ending in _tx/_ty/_tz are "
                       "translations and stay in metres)")
          ->type_name("UNIT");
  args->forces_option =
      command
          ->add_option("--forces", args->forces,
                       "the C3D's force plates instead of its markers: force at the plate "
                       "centre with its moment (origin) or at the centre of pressure with the "
                       "free moment (cop), to STO, MOT or CSV")
          ->type_name("origin|cop");
  command->add_option("--cop-threshold", args->cop_threshold,
                      "with --forces cop: no load where the normal force is at or below this [N]");
  command->footer(
      "By extension: C3D -> TRC or CSV, TRC <-> CSV (columns <marker>_x, _y, _z, units in a "
      "'# units=' comment), MOT/STO <-> CSV. Gaps stay missing (NaN). Output is written "
      "atomically.");
  return [args] { return Run(*args); };
}

}  // namespace motid::app
