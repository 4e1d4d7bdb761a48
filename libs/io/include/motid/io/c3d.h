// C3D motion-capture files: 3D points with residuals, analog channels and force-platform
// parameters, in the Intel, DEC and MIPS processor formats, with integer or float storage.
//
// A C3D file is a sequence of 512-byte blocks: a header block, a parameter section (groups such
// as POINT, ANALOG, FORCE_PLATFORM and TRIAL, each holding named, typed arrays), then the data:
// for each frame, every point as x, y, z and a residual/camera word, followed by the analog
// samples of that frame (channel-interleaved). The processor byte of the parameter section says
// how numbers are stored: 84 Intel (little-endian IEEE), 85 DEC (little-endian integers, VAX
// F-floating reals), 86 MIPS (big-endian IEEE). A negative POINT:SCALE means the data are
// floats; a positive one means 16-bit integers multiplied by the scale.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "motid/io/marker_trajectories.h"
#include "motid/io/units.h"
#include "motid/spatial/types.h"

namespace motid {

/// Number formats, named by the processor byte of the parameter section.
enum class C3dProcessor { kIntel = 84, kDec = 85, kMips = 86 };

/// One parameter as stored. Multi-dimensional arrays are flattened with the first dimension
/// varying fastest, as in the file.
struct C3dParameter {
  std::string group;  ///< group name, upper case
  std::string name;   ///< parameter name, upper case
  std::string description;
  int type = 0;  ///< -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dimensions;
  std::vector<double> numbers;       ///< types 1 (0..255), 2 (signed) and 4
  std::vector<std::string> strings;  ///< type -1: the first dimension is the string length;
                                     ///< trailing blanks and NULs are removed
  bool locked = false;
  std::size_t offset = 0;  ///< byte offset of the record in the file, for messages
};

/// Analog channels, values scaled to physical units: (raw - OFFSET) * SCALE * GEN_SCALE.
struct C3dAnalog {
  std::vector<std::string> labels;  ///< C channel names (ANALOG:LABELS, LABELS2, ...)
  std::vector<std::string> units;   ///< C unit strings as written (e.g. "N", "Nmm", "V")
  double rate = 0.0;                ///< [Hz] (ANALOG:RATE)
  int samples_per_frame = 0;        ///< analog samples per point frame
  /// (frames * samples_per_frame) x C; sample k is at time start_time + k / rate [s].
  MatrixX values;
  double start_time = 0.0;  ///< [s], the time of the first point frame
  VectorX scale;            ///< C, ANALOG:SCALE
  VectorX offset;           ///< C, ANALOG:OFFSET
  double gen_scale = 1.0;   ///< ANALOG:GEN_SCALE

  int num_channels() const { return static_cast<int>(labels.size()); }
  /// Index of the channel labelled `label`, or -1.
  int Find(std::string_view label) const;
};

/// One force platform of the FORCE_PLATFORM group. Lengths in metres, in the lab frame of the
/// points (corners) or of the platform (origin).
struct ForcePlatform {
  int type = 0;  ///< FORCE_PLATFORM:TYPE (1-4 in the C3D guide)
  /// Columns: the four corners (quadrants 1 to 4) in the lab frame [m].
  Eigen::Matrix<double, 3, 4> corners = Eigen::Matrix<double, 3, 4>::Zero();
  /// Vector from the platform's geometric centre to the transducer origin, platform frame [m].
  Vector3 origin = Vector3::Zero();
  /// 0-based indices into C3dAnalog channels (FORCE_PLATFORM:CHANNEL less one); -1 = unused.
  std::vector<int> channels;
  /// FORCE_PLATFORM:CAL_MATRIX of this platform if present (rows x columns), else empty.
  MatrixX calibration;
};

/// Contents of a C3D file.
struct C3dData {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool float_storage = true;  ///< POINT:SCALE < 0
  double point_scale = -1.0;  ///< POINT:SCALE as stored (in POINT:UNITS)
  /// Points, converted to metres. Gaps (negative residual, all-zero coordinates, NaN) are NaN.
  /// time = (frame number - 1) / rate.
  MarkerTrajectories markers;
  /// F x P residuals [m], NaN where the sample is missing.
  MatrixX residuals;
  /// F x P camera-contribution masks (7 bits), 0 where the sample is missing.
  Eigen::Array<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> camera_masks;
  C3dAnalog analog;
  std::vector<ForcePlatform> force_platforms;
  std::string x_screen, y_screen;  ///< POINT:X_SCREEN / Y_SCREEN, e.g. "+X", "+Z"; may be empty
  std::vector<C3dParameter> parameters;  ///< every parameter in file order
  /// What the reader decided where the header and the parameter section disagree (point count,
  /// data start, frame range, POINT:FRAMES, label counts), one line each naming the file and
  /// the fields and saying which source was used. Callers show them to the user (stderr).
  std::vector<std::string> warnings;

  /// First parameter `group`:`name` (case-insensitive), or nullptr.
  const C3dParameter* FindParameter(std::string_view group, std::string_view name) const;
};

/// Reads a C3D file.
/// Where the header and the parameters disagree on the layout (POINT:USED against the header's
/// point count, POINT:DATA_START against the header's data block, the TRIAL frame fields against
/// the header's first and last frame), the combination whose data fill the file up to its last
/// 512-byte block is read and C3dData::warnings says so; a file where no combination, or more
/// than one, fits that way is rejected. A data start inside the parameter section is never used.
/// @throws motid::Error naming the file, the byte offset and the field at fault (bad key or
/// processor byte, truncated sections, counts that the file size cannot hold, bad parameters,
/// a layout that cannot be decided).
C3dData ReadC3d(const std::filesystem::path& path);

/// As above, from bytes in memory; `name` is used in error messages.
C3dData ReadC3d(std::span<const std::uint8_t> bytes, std::string_view name);

/// Choices for EncodeC3d() / WriteC3d().
struct C3dWriteOptions {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool float_storage = true;                   ///< false: 16-bit integers with a computed scale
  LengthUnit units = LengthUnit::kMillimetre;  ///< POINT:UNITS of the written file
  /// Analog samples per point frame; analog.values must have frames * this many rows.
  int analog_samples_per_frame = 1;
};

/// Encodes `data` as a C3D file. Uses markers (labels, positions, rate, first frame number),
/// residuals and camera_masks (optional: empty means 0), analog (labels, units, values, rate
/// taken as markers.rate * samples per frame) and force_platforms; other fields are ignored.
/// Integer storage picks POINT:SCALE and per-channel ANALOG:SCALE to span +-32000.
/// @throws motid::Error on inconsistent sizes or values that the chosen storage cannot hold.
std::vector<std::uint8_t> EncodeC3d(const C3dData& data, const C3dWriteOptions& options = {});

/// Writes EncodeC3d(data, options) to `path` atomically.
void WriteC3d(const std::filesystem::path& path, const C3dData& data,
              const C3dWriteOptions& options = {});

}  // namespace motid
