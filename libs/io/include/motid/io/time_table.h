// A table of samples over time: joint trajectories, generic channels. Read and written by the
// OpenSim .mot/.sto and CSV functions.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motid/io/units.h"
#include "motid/spatial/types.h"

namespace motid {

/// Whether the angular columns of a table are in degrees, and how that is known. Converts from
/// bool (a program that made the angles says which) and tests as true only for degrees.
struct InDegrees {
  enum class State { kUnknown, kNo, kYes };
  State state = State::kUnknown;
  /// How the state was found, for messages: "walk.mot:5: inDegrees=yes", "walk.mot:8: header
  /// text 'Angles are in degrees.'", "walk.mot: no inDegrees line ...", "set by the program".
  std::string reason = "not stated";

  InDegrees() = default;
  InDegrees(bool degrees)  // NOLINT(google-explicit-constructor): tables are set from bools
      : state(degrees ? State::kYes : State::kNo), reason("set by the program") {}
  InDegrees(State s, std::string why) : state(s), reason(std::move(why)) {}

  bool known() const { return state != State::kUnknown; }
  explicit operator bool() const { return state == State::kYes; }
  /// Equal states (the reason is not compared).
  bool operator==(const InDegrees& other) const { return state == other.state; }
  /// "yes", "no" or "unknown".
  const char* Text() const;
};

/// R rows (samples) of C named columns with a time column.
struct TimeTable {
  std::string name;                 ///< table name (first header line of a .mot), may be empty
  std::string time_label = "time";  ///< label of the time column
  std::vector<std::string> labels;  ///< C column labels, without the time column
  VectorX time;                     ///< R sample times [s]
  MatrixX values;                   ///< R x C; NaN = missing
  /// Whether the angular columns are in degrees (OpenSim `inDegrees=yes|no`, or the header's
  /// words; unknown when the file does not say). Which columns are angular is not stored:
  /// translations stay in metres either way.
  InDegrees in_degrees;
  /// Other `key=value` header lines in file order (e.g. version, DataRate, DataType).
  std::vector<std::pair<std::string, std::string>> metadata;

  int num_rows() const { return static_cast<int>(values.rows()); }
  int num_columns() const { return static_cast<int>(labels.size()); }
  /// Index of the column labelled `label`, or -1.
  int Find(std::string_view label) const;
  /// Value of `key` in metadata, or empty if absent.
  std::string Metadata(std::string_view key) const;

  /// Throws motid::Error (prefixed by `context`) if time, values and labels disagree in size.
  void CheckConsistent(std::string_view context) const;
};

/// Converts the columns named in `angular_labels` so that the table holds angles in `unit`, and
/// sets in_degrees accordingly. Does nothing to the values when already in `unit`.
/// @throws motid::Error if a label is not a column, or if the table's angle unit is unknown
/// (the message gives in_degrees.reason); set in_degrees first when the caller knows it.
void ConvertAngles(TimeTable* table, AngleUnit unit,
                   const std::vector<std::string>& angular_labels);

}  // namespace motid
