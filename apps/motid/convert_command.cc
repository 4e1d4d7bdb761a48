#include "convert_command.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "motid/io/c3d.h"
#include "motid/io/csv.h"
#include "motid/io/force_plates.h"
#include "motid/io/marker_file.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trc.h"
#include "motid/io/units.h"

namespace motid::app {
namespace {

constexpr std::string_view kName = "convert";

// A CSV whose first column is not labelled as time is not read with that column as the time.
const CsvOptions kTimedCsv = [] {
  CsvOptions o;
  o.require_time_column = true;
  return o;
}();

struct ConvertArgs {
  std::string in, out, units, angles, forces;
  double cop_threshold = 0.0;
  CLI::Option *units_option = nullptr, *angles_option = nullptr, *forces_option = nullptr;
};

LengthUnit LengthUnitOrThrow(const std::string& text, const std::string& what) {
  const std::optional<LengthUnit> u = ParseLengthUnit(text);
  if (!u) throw Config::EnumError(what, text, "m, cm, mm");
  return *u;
}

std::string Extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Marker trajectories as a table: columns <label>_x, _y, _z in `unit`, the unit kept in the
// metadata (key "units") so that the table converts back.
TimeTable MarkerTable(const MarkerTrajectories& m, LengthUnit unit) {
  TimeTable t;
  t.name = "markers";
  t.time = m.time;
  for (const std::string& label : m.labels)
    for (const char* axis : {"_x", "_y", "_z"}) t.labels.push_back(label + axis);
  t.values = m.positions / MetresPer(unit);
  t.metadata.push_back({"units", std::string(ToString(unit))});
  t.metadata.push_back({"DataRate", FormatShortest(m.rate)});
  return t;
}

MarkerTrajectories MarkersFromTable(const TimeTable& t, const std::string& path) {
  if (t.num_columns() % 3 != 0)
    throw Error(path + ": " + std::to_string(t.num_columns()) +
                " data columns; marker tables need <label>_x, _y, _z triples");
  MarkerTrajectories m;
  const std::string units = t.Metadata("units");
  const LengthUnit unit =
      units.empty() ? LengthUnit::kMetre : LengthUnitOrThrow(units, path + ": units");
  for (int c = 0; c < t.num_columns(); c += 3) {
    const std::string& x = t.labels[c];
    if (x.size() < 3 || x.substr(x.size() - 2) != "_x" ||
        t.labels[c + 1] != x.substr(0, x.size() - 2) + "_y" ||
        t.labels[c + 2] != x.substr(0, x.size() - 2) + "_z")
      throw Error(path + ": columns '" + x + "', '" + t.labels[c + 1] + "', '" + t.labels[c + 2] +
                  "' are not a <label>_x, _y, _z triple");
    m.labels.push_back(x.substr(0, x.size() - 2));
  }
  m.time = t.time;
  m.positions = t.values * MetresPer(unit);
  m.source_units = unit;
  const std::string rate = t.Metadata("DataRate");
  if (!rate.empty()) {
    m.rate = ParseNumber(rate, path + ": DataRate");
  } else if (t.num_rows() > 1) {
    m.rate = (t.num_rows() - 1) / (t.time[t.num_rows() - 1] - t.time[0]);
  }
  m.CheckConsistent(path);
  return m;
}

// Joint-angle columns: all but OpenSim's translations (names ending in _tx, _ty, _tz).
std::vector<std::string> AngularLabels(const TimeTable& t) {
  std::vector<std::string> out;
  for (const std::string& l : t.labels) {
    const bool translation = l.size() > 3 && l[l.size() - 3] == '_' && l[l.size() - 2] == 't' &&
                             (l.back() == 'x' || l.back() == 'y' || l.back() == 'z');
    if (!translation) out.push_back(l);
  }
  return out;
}

// The force plates of a C3D file in the layout of OpenSim's ground-reaction files: per plate
// f<k>_1..3 (N), p<k>_1..3 and m<k>_1..3 in the C3D's own length unit unless --units says.
int ConvertForces(const ConvertArgs& a, const std::string& out_ext,
                  const std::optional<LengthUnit>& units) {
  const ForcePlatePoint point = Config::EnumFromText<ForcePlatePoint>(
      a.forces, "--forces", {{"origin", ForcePlatePoint::kOrigin}, {"cop", ForcePlatePoint::kCop}});
  if (Extension(a.in) != ".c3d") throw Error(a.in + ": --forces reads the plates of a .c3d file");
  if (out_ext != ".sto" && out_ext != ".mot" && out_ext != ".csv")
    throw Error(a.out + ": force plates convert to sto, mot or csv, not '" + out_ext + "'");
  if (!std::isfinite(a.cop_threshold) || a.cop_threshold < 0.0)
    throw Error("--cop-threshold: must be a finite number >= 0 [N]");
  const C3dData c3d = ReadC3d(a.in);
  ForcePlateOptions fo;
  fo.cop_threshold = a.cop_threshold;
  const ForcePlateData plates = ComputeForcePlates(c3d, a.in, fo);
  if (plates.plates.empty()) throw Error(a.in + ": the file has no force plates");
  TimeTable t = TimeTableOfForcePlates(plates, {point, units.value_or(C3dPointUnit(c3d))});
  t.name = "ground reactions";
  t.in_degrees = false;
  if (out_ext == ".csv") {
    WriteCsv(a.out, t);
  } else {
    WriteOpenSimTable(a.out, t);
  }
  Progress(kName, "wrote " + std::to_string(plates.plates.size()) + " force plates x " +
                      std::to_string(t.num_rows()) + " samples to " + a.out);
  return kExitSuccess;
}

int Run(const ConvertArgs& a) {
  const std::string in_ext = Extension(a.in), out_ext = Extension(a.out);
  std::optional<LengthUnit> units;
  if (*a.units_option) units = LengthUnitOrThrow(a.units, "--units");
  std::optional<AngleUnit> angles;
  if (*a.angles_option) {
    angles = Config::EnumFromText<AngleUnit>(
        a.angles, "--angles", {{"deg", AngleUnit::kDegree}, {"rad", AngleUnit::kRadian}});
  }
  if (*a.forces_option) return ConvertForces(a, out_ext, units);
  const bool markers_in = IsMarkerFile(a.in);
  const bool table_in = in_ext == ".mot" || in_ext == ".sto";
  if (!markers_in && !table_in && in_ext != ".csv")
    throw Error(a.in + ": unknown input format '" + in_ext + "' (c3d, trc, mot, sto, csv)");
  if (out_ext != ".trc" && out_ext != ".csv" && out_ext != ".mot" && out_ext != ".sto")
    throw Error(a.out + ": unknown output format '" + out_ext + "' (trc, csv, mot, sto)");
  if (!std::filesystem::exists(a.in)) throw Error(a.in + ": no such file");
  if (const auto folder = std::filesystem::path(a.out).parent_path(); !folder.empty())
    PrepareOutputDirectory(folder, "OUT");

  // Markers: C3D or TRC in, TRC or CSV out; a CSV of <label>_x/_y/_z columns to TRC.
  if (markers_in || (in_ext == ".csv" && out_ext == ".trc")) {
    MarkerTrajectories m;
    m = markers_in ? ReadMarkerFile(a.in) : MarkersFromTable(ReadCsv(a.in, kTimedCsv), a.in);
    const LengthUnit unit = units.value_or(m.source_units);
    if (out_ext == ".trc") {
      TrcWriteOptions o;
      o.units = unit;
      WriteTrc(a.out, m, o);
    } else if (out_ext == ".csv") {
      CsvOptions o;
      o.write_comments = true;
      WriteCsv(a.out, MarkerTable(m, unit), o);
    } else {
      throw Error(a.out + ": markers convert to trc or csv, not '" + out_ext + "'");
    }
    Progress(kName, "wrote " + std::to_string(m.num_markers()) + " markers x " +
                        std::to_string(m.num_frames()) + " frames to " + a.out);
    return kExitSuccess;
  }
  // Tables: .mot/.sto <-> .csv, with optional angle conversion.
  if (out_ext == ".trc") throw Error(a.in + ": a joint table does not convert to trc");
  TimeTable t = table_in ? ReadOpenSimTable(a.in) : ReadCsv(a.in, kTimedCsv);
  if (angles) ConvertAngles(&t, *angles, AngularLabels(t));
  if (out_ext == ".csv") {
    CsvOptions o;
    o.write_comments = true;
    WriteCsv(a.out, t, o);
  } else {
    WriteOpenSimTable(a.out, t);
  }
  Progress(kName, "wrote " + std::to_string(t.num_columns()) + " columns x " +
                      std::to_string(t.num_rows()) + " rows to " + a.out);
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
