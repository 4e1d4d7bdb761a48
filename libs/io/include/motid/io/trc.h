// TRC marker files (OpenSim's and Motion Analysis' tab-separated marker format).
//
// Layout (tab-separated; `\t` shown as a tab):
//   line 1  PathFileType  4  (X/Y/Z)  <file name>
//   line 2  DataRate CameraRate NumFrames NumMarkers Units OrigDataRate OrigDataStartFrame
//           OrigNumFrames                        (names of the header fields, any order)
//   line 3  their values; Units is m, cm or mm
//   line 4  Frame#  Time  <label 1>  <empty>  <empty>  <label 2> ...
//   line 5  <empty> <empty> X1 Y1 Z1 X2 Y2 Z2 ...
//   then blank lines are skipped, and each data row is Frame#, Time [s], then X Y Z per marker.
// An empty cell or NaN in any coordinate makes that marker missing in that frame.
#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "motid/io/marker_trajectories.h"
#include "motid/io/units.h"

namespace motid {

/// The header fields of a TRC file as written in it.
struct TrcHeader {
  std::string path_file_type;  ///< second cell of line 1, usually "4"
  std::string file_name;       ///< fourth cell of line 1 (may be empty)
  double data_rate = 0.0;      ///< [Hz]
  double camera_rate = 0.0;    ///< [Hz]; DataRate when the file omits it
  long long num_frames = 0;
  int num_markers = 0;
  std::string units;            ///< as written, e.g. "mm"
  double orig_data_rate = 0.0;  ///< [Hz]; DataRate when omitted
  long long orig_data_start_frame = 1;
  long long orig_num_frames = 0;  ///< NumFrames when omitted
};

/// Reads a TRC file; positions are converted to metres (source_units records the file's units).
/// NumFrames and NumMarkers must agree with the rows and labels present.
/// @param[out] header  optional; receives the header fields.
/// @throws motid::Error naming the file, line and field at fault.
MarkerTrajectories ReadTrc(const std::filesystem::path& path, TrcHeader* header = nullptr);

/// As above, from a stream; `name` is used in error messages.
MarkerTrajectories ReadTrc(std::istream& in, std::string_view name, TrcHeader* header = nullptr);

/// Choices for WriteTrc().
struct TrcWriteOptions {
  LengthUnit units = LengthUnit::kMillimetre;  ///< units of the written coordinates
  /// Digits of coordinates (in `units`), 1 - 17 (default 12); 0: the shortest text that ReadTrc
  /// converts back to the same metres, so a file read and written again in its own units keeps
  /// its text. After a change of units, where that would take 16 or 17 digits, the shortest
  /// text that reads back within 1 ulp (the conversion's own rounding): 639.60638 mm becomes
  /// 63.960638 cm, not 63.96063799999999.
  int significant_digits = 12;
  bool missing_as_empty = false;  ///< write missing samples as empty cells, not NaN
  std::optional<double> camera_rate = std::nullopt;     ///< [Hz]; default: markers.rate
  std::optional<double> orig_data_rate = std::nullopt;  ///< [Hz]; default: markers.rate
  std::optional<long long> orig_data_start_frame =
      std::nullopt;                                         ///< default: the first frame number
  std::optional<long long> orig_num_frames = std::nullopt;  ///< default: the number of frames
};

/// Writes `markers` (positions in metres) as TRC, atomically. Frame numbers default to 1..F
/// when markers.frame_numbers is empty.
/// @throws motid::Error on inconsistent sizes, labels holding tabs or line breaks, or I/O failure.
void WriteTrc(const std::filesystem::path& path, const MarkerTrajectories& markers,
              const TrcWriteOptions& options = {});

/// As above, to a stream; `file_name` goes into line 1.
void WriteTrc(std::ostream& out, const MarkerTrajectories& markers, std::string_view file_name,
              const TrcWriteOptions& options = {});

}  // namespace motid
