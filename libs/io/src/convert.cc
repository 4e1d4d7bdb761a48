#include "motid/io/convert.h"

#include <cmath>

#include "motid/core/error.h"
#include "motid/core/file_extension.h"
#include "motid/core/format.h"
#include "motid/io/c3d.h"
#include "motid/io/csv.h"
#include "motid/io/marker_file.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trc.h"

namespace motid {

namespace {

// A CSV whose first column is not labelled as time is not read with that column as the time.
CsvOptions TimedCsv() {
  CsvOptions o;
  o.require_time_column = true;
  return o;
}

// The force plates of a C3D file in the layout of OpenSim's ground-reaction files: per plate
// f<k>_1..3 (N), p<k>_1..3 and m<k>_1..3 in the C3D's own length unit unless options.units says.
ConvertResult ConvertForces(const std::string& in, const std::string& out,
                            const ConvertOptions& options) {
  const std::string out_ext = LowerCaseExtension(out);
  if (LowerCaseExtension(in) != ".c3d")
    throw Error(in + ": --forces reads the plates of a .c3d file");
  if (out_ext != ".sto" && out_ext != ".mot" && out_ext != ".csv")
    throw Error(out + ": force plates convert to sto, mot or csv, not '" + out_ext + "'");
  std::string why;
  if (!options.IsValid(&why)) throw Error(why);
  const C3dData c3d = ReadC3d(in);
  ForcePlateOptions fo;
  fo.cop_threshold = options.cop_threshold;
  const ForcePlateData plates = ComputeForcePlates(c3d, in, fo);
  if (plates.plates.empty()) throw Error(in + ": the file has no force plates");
  TimeTable t =
      TimeTableOfForcePlates(plates, {*options.forces, options.units.value_or(C3dPointUnit(c3d))});
  t.name = "ground reactions";
  t.in_degrees = false;
  if (out_ext == ".csv") {
    WriteCsv(out, t);
  } else {
    WriteOpenSimTable(out, t);
  }
  return {std::to_string(plates.plates.size()) + " force plates x " + std::to_string(t.num_rows()) +
          " samples"};
}

}  // namespace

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
  LengthUnit unit = LengthUnit::kMetre;
  if (!units.empty()) {
    const std::optional<LengthUnit> u = ParseLengthUnit(units);
    if (!u) throw Error(path + ": units: '" + units + "' is not one of m, cm, mm");
    unit = *u;
  }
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

std::vector<std::string> AngularLabels(const TimeTable& t) {
  std::vector<std::string> out;
  for (const std::string& l : t.labels) {
    const bool translation = l.size() > 3 && l[l.size() - 3] == '_' && l[l.size() - 2] == 't' &&
                             (l.back() == 'x' || l.back() == 'y' || l.back() == 'z');
    if (!translation) out.push_back(l);
  }
  return out;
}

bool ConvertOptions::IsValid(std::string* why) const {
  if (!std::isfinite(cop_threshold) || cop_threshold < 0.0) {
    *why = "--cop-threshold: must be a finite number >= 0 [N]";
    return false;
  }
  return true;
}

ConvertResult ConvertFile(const std::filesystem::path& in_path,
                          const std::filesystem::path& out_path, const ConvertOptions& options) {
  const std::string in = in_path.string(), out = out_path.string();
  const std::string in_ext = LowerCaseExtension(in), out_ext = LowerCaseExtension(out);
  if (options.forces) return ConvertForces(in, out, options);
  const bool markers_in = IsMarkerFile(in);
  const bool table_in = in_ext == ".mot" || in_ext == ".sto";
  if (!markers_in && !table_in && in_ext != ".csv")
    throw Error(in + ": unknown input format '" + in_ext + "' (c3d, trc, mot, sto, csv)");
  if (out_ext != ".trc" && out_ext != ".csv" && out_ext != ".mot" && out_ext != ".sto")
    throw Error(out + ": unknown output format '" + out_ext + "' (trc, csv, mot, sto)");
  if (!std::filesystem::exists(in_path)) throw Error(in + ": no such file");
  if (options.prepare_output_folder && !out_path.parent_path().empty())
    options.prepare_output_folder(out_path.parent_path());

  // Markers: C3D or TRC in, TRC or CSV out; a CSV of <label>_x/_y/_z columns to TRC.
  if (markers_in || (in_ext == ".csv" && out_ext == ".trc")) {
    const MarkerTrajectories m =
        markers_in ? ReadMarkerFile(in) : MarkersFromTable(ReadCsv(in, TimedCsv()), in);
    const LengthUnit unit = options.units.value_or(m.source_units);
    if (out_ext == ".trc") {
      TrcWriteOptions o;
      o.units = unit;
      WriteTrc(out, m, o);
    } else if (out_ext == ".csv") {
      CsvOptions o;
      o.write_comments = true;
      WriteCsv(out, MarkerTable(m, unit), o);
    } else {
      throw Error(out + ": markers convert to trc or csv, not '" + out_ext + "'");
    }
    return {std::to_string(m.num_markers()) + " markers x " + std::to_string(m.num_frames()) +
            " frames"};
  }
  // Tables: .mot/.sto <-> .csv, with optional angle conversion.
  if (out_ext == ".trc") throw Error(in + ": a joint table does not convert to trc");
  TimeTable t = table_in ? ReadOpenSimTable(in) : ReadCsv(in, TimedCsv());
  if (options.angles) ConvertAngles(&t, *options.angles, AngularLabels(t));
  if (out_ext == ".csv") {
    CsvOptions o;
    o.write_comments = true;
    WriteCsv(out, t, o);
  } else {
    WriteOpenSimTable(out, t);
  }
  return {std::to_string(t.num_columns()) + " columns x " + std::to_string(t.num_rows()) + " rows"};
}

}  // namespace motid
