// The one joint-trajectory file of motid: a CSV table with time first and one column per
// coordinate and quantity, written by every subcommand that produces joint motion and read by
// every one that consumes it.
//
// Layout:
//   time,q:joint1,q:joint2,qd:joint1,qd:joint2,qdd:joint1,qdd:joint2,tau:joint1,tau:joint2
//   0,0.1,0.2,...
// Columns: `time` [s] (strictly increasing), then for each quantity present, in the order q, qd,
// qdd, tau, one column `<quantity>:<name>` per coordinate, in the coordinates' order. Units are
// SI: q in rad or m, qd in rad/s or m/s, qdd in rad/s^2 or m/s^2, tau in N m or N. motid's
// coordinates and velocity variables correspond one to one (spherical and free joints use the
// rotation vector), so every quantity has the same names. Values are written as the shortest
// text that reads back to the same double.
// Reading also accepts the spellings of older files: `q_<name>`, `qd_<name>`, `qdd_<name>`,
// `tau_<name>`, and a bare `<name>` for q. Comment lines (`# key=value`) are kept as metadata.
#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "motid/spatial/types.h"

namespace motid {

/// The quantities a trajectory file may hold, in file order.
enum class TrajectoryQuantity { kQ, kQd, kQdd, kTau };

/// "q", "qd", "qdd" or "tau".
const char* ToString(TrajectoryQuantity quantity);

/// Joint trajectories sampled at R times for N coordinates (the contents of a trajectory file;
/// the continuous trajectories of libs/bspline are JointTrajectory). A quantity that is absent has
/// zero columns; a present one has R x N values. NaN marks a missing sample.
struct SampledTrajectory {
  std::vector<std::string> names;  ///< N coordinate names (e.g. "joint1", "hip_r[0]")
  VectorX time;                    ///< R sample times [s], strictly increasing
  MatrixX q, qd, qdd, tau;         ///< R x N each, or R x 0 (absent)
  /// Comment lines `# key=value` of the file, in order (written back the same way).
  std::vector<std::pair<std::string, std::string>> metadata;

  int num_samples() const { return static_cast<int>(time.size()); }
  int num_coordinates() const { return static_cast<int>(names.size()); }
  bool has(TrajectoryQuantity quantity) const { return values(quantity).cols() > 0; }
  const MatrixX& values(TrajectoryQuantity quantity) const;
  MatrixX& values(TrajectoryQuantity quantity);

  /// Throws motid::Error (prefixed by `context`) if names are empty or repeat, q is absent, a
  /// present quantity is not R x N, or time is not finite and strictly increasing.
  void CheckConsistent(std::string_view context) const;
};

/// Choices for ReadTrajectory().
struct TrajectoryReadOptions {
  /// Coordinate names the file must cover (e.g. Model::coordinate names), in the order the result
  /// uses; empty: the names in the file, in file order. With names, legacy bare columns are
  /// matched against them, and a column for another name is an error.
  std::vector<std::string> names;
  /// Quantities that must be present besides q.
  std::vector<TrajectoryQuantity> required;
};

/// Reads a trajectory file (layout above).
/// @throws motid::Error naming the file and line (or column) at fault: no time column, an unknown
/// or repeated column, a quantity given for some coordinates only, a required quantity missing,
/// time not strictly increasing, non-numeric cells.
SampledTrajectory ReadTrajectory(const std::filesystem::path& path,
                                 const TrajectoryReadOptions& options = {});

/// As above, from a stream; `name` is used in messages.
SampledTrajectory ReadTrajectory(std::istream& in, std::string_view name,
                                 const TrajectoryReadOptions& options = {});

/// Writes `trajectory` in the layout above, atomically.
/// @throws motid::Error if it is inconsistent (CheckConsistent), a name holds a comma, quote,
/// line break or blanks around it, a value is infinite, or on I/O failure.
void WriteTrajectory(const std::filesystem::path& path, const SampledTrajectory& trajectory);

/// As above, to a stream.
void WriteTrajectory(std::ostream& out, const SampledTrajectory& trajectory);

}  // namespace motid
