// Conversion between the file formats of motid by extension: markers (C3D, TRC, CSV of
// <label>_x, _y, _z columns), joint tables (MOT/STO <-> CSV) and the force plates of a C3D file.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motid/io/force_plates.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/time_table.h"
#include "motid/io/units.h"

namespace motid {

/// Marker trajectories as a table: columns <label>_x, _y, _z in `unit`, the unit kept in the
/// metadata (key "units") and the rate under "DataRate", so that the table converts back.
TimeTable MarkerTable(const MarkerTrajectories& markers, LengthUnit unit);

/// The inverse of MarkerTable(): marker trajectories in metres from a table of <label>_x, _y, _z
/// triples (units from the "units" metadata, default m; rate from "DataRate" or the time column).
/// Throws motid::Error naming `path` for columns that are not such triples.
MarkerTrajectories MarkersFromTable(const TimeTable& table, const std::string& path);

/// Joint-angle columns of `table`: all but OpenSim's translations (names ending in _tx, _ty, _tz).
std::vector<std::string> AngularLabels(const TimeTable& table);

/// Choices for ConvertFile().
struct ConvertOptions {
  std::optional<LengthUnit> units;  ///< of marker (or force-plate point) output; default: input's
  std::optional<AngleUnit> angles;  ///< of the angle columns of table output; default: input's
  /// Set: convert the force plates of a .c3d file (to .sto, .mot or .csv) instead of its markers.
  std::optional<ForcePlatePoint> forces;
  double cop_threshold = 0.0;  ///< [N], with forces: no load at or below this normal force
  /// When set, called with the folder of `out` (if it names one) once the formats are known and
  /// `in` exists, before anything is read: e.g. to create it or reject an unwritable one.
  std::function<void(const std::filesystem::path&)> prepare_output_folder;

  /// False (with the reason in `why`) for a negative or non-finite cop_threshold.
  bool IsValid(std::string* why) const;
};

/// What ConvertFile() wrote: e.g. "3 markers x 100 frames", "12 columns x 50 rows".
struct ConvertResult {
  std::string description;
};

/// Converts `in` to `out`, the formats chosen by their extensions (any case): C3D -> TRC or CSV,
/// TRC <-> CSV, MOT/STO <-> CSV, and with options.forces C3D plates -> STO, MOT or CSV. Output is
/// written atomically. Throws motid::Error naming the file for unknown or mismatched formats and
/// for what the readers reject.
ConvertResult ConvertFile(const std::filesystem::path& in, const std::filesystem::path& out,
                          const ConvertOptions& options);

}  // namespace motid
