// Marker sets: markers attached to links at fixed offsets, read from and written to YAML.
//
// File format (YAML):
//   units: m                 # optional: m (default), cm or mm; applies to every offset
//   markers:                 # required, a sequence (may be empty)
//     - name: RASI           # required, unique, non-empty
//       link: pelvis         # required, non-empty: the link the marker is attached to
//       offset: [0.12, 0.0, 0.08]   # required: position in the link frame, in `units`
//       weight: 1.0          # optional, finite and >= 0, default 1
//       fixed: false         # optional, default false: true if calibration must not move it
// The flow form `- {name: RASI, link: pelvis, offset: [0.12, 0, 0.08]}` is equivalent.
// Other keys are rejected, as are missing fields and values that are not numbers; messages name
// the file, the line and the key path (e.g. `markers[3].offset[1]`).
#pragma once

#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "motid/spatial/types.h"

namespace motid {

/// A marker fixed to a link.
struct Marker {
  std::string name;
  std::string link;                  ///< name of the link it is attached to
  Vector3 offset = Vector3::Zero();  ///< position in the link frame [m]
  double weight = 1.0;               ///< relative weight in fitting, >= 0
  bool fixed = false;                ///< true: calibration keeps the offset
};

/// An ordered set of markers with unique names.
struct MarkerSet {
  std::vector<Marker> markers;

  int size() const { return static_cast<int>(markers.size()); }
  /// Index of the marker named `name`, or -1.
  int Find(std::string_view name) const;
};

/// Reads a marker set from a YAML file (offsets converted to metres).
/// @throws motid::Error naming the file, line and key path at fault.
MarkerSet ReadMarkerSet(const std::filesystem::path& path);

/// As above, from a stream; `name` is used in error messages.
MarkerSet ReadMarkerSet(std::istream& in, std::string_view name);

/// The YAML text of `set` (units: m, one flow mapping per marker), which ReadMarkerSet reads
/// back to the same values.
/// @throws motid::Error if a name or link is empty, names repeat or a value is not finite.
std::string MarkerSetToYaml(const MarkerSet& set);

/// One entry of a marker map: the label a file uses and the marker-set name it stands for.
struct MarkerMapEntry {
  std::string label;   ///< label in the data file
  std::string marker;  ///< name in the marker set
  std::string where;   ///< "file:line: key" of the entry, for messages
};

/// The marker-set names of data `labels` under `map`: a label listed in the map becomes its
/// marker, the others keep their name.
/// @throws motid::Error naming the entries (their `where`) when a label is mapped twice, when two
/// entries have one target, or when a mapped label lands on the name of another label of the
/// file that is kept as it is (two columns would then feed one marker).
std::vector<std::string> MapMarkerLabels(const std::vector<std::string>& labels,
                                         const std::vector<MarkerMapEntry>& map);

/// Writes MarkerSetToYaml(set) to `path` atomically.
void WriteMarkerSet(const std::filesystem::path& path, const MarkerSet& set);

}  // namespace motid
