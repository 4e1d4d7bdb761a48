// Ground reaction wrenches from the force platforms of a C3D file, in the lab frame.
//
// Each platform of the FORCE_PLATFORM group has a frame of its own: its axes follow from the four
// CORNERS (x from corner 2 to corner 1, y from corner 4 to corner 1, z = x cross y, which points
// into the plate for the usual corner order), its reference point is the geometric centre of the
// working surface (the mean of the corners), and ORIGIN is the vector from that centre to the
// transducer origin, in plate axes. The analog channels (FORCE_PLATFORM:CHANNEL, already scaled by
// ANALOG:SCALE, OFFSET and GEN_SCALE) give, per TYPE:
//   1  Fx Fy Fz, centre of pressure x y (plate axes, from the surface centre), free moment Tz
//   2  Fx Fy Fz Mx My Mz about the transducer origin
//   3  Kistler: fx12 fx34 fy14 fy23 fz1 fz2 fz3 fz4; the sensor offsets a, b are ORIGIN x, y and
//      the sensor plane lies |ORIGIN z| below the surface
//   4  as 2, after multiplying the six channels by FORCE_PLATFORM:CAL_MATRIX
// The wrench is the load the plate measures (the force applied to it), rotated into the lab:
//   f = R F,   m_c = R (M + ORIGIN x F)   (moment about the surface centre)
// The centre of pressure is the point of the surface where that wrench reduces to a force and a
// moment about the plate normal (the free moment):
//   cop = c + R [-m_y / F_z, m_x / F_z, 0],   free moment = R [0, 0, m_z + cop_y F_x - cop_x F_y]
// (m, cop in plate axes). Where |F_z| is at or below a threshold the point is undefined (NaN).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/io/c3d.h"
#include "motid/io/time_table.h"
#include "motid/io/units.h"
#include "motid/spatial/types.h"

namespace motid {

/// Which samples ComputeForcePlates() returns.
enum class ForcePlateRate {
  kAnalog,  ///< every analog sample
  kPoint,   ///< the analog sample at each point frame's time (the first of its frame)
};

/// Choices for ComputeForcePlates().
struct ForcePlateOptions {
  ForcePlateRate rate = ForcePlateRate::kAnalog;
  /// [N] The centre of pressure and the free moment are NaN where |F_z| (normal to the plate)
  /// is at or below this. 0 defines them wherever the normal force is not zero.
  double cop_threshold = 0.0;

  /// False with a reason in `error` if a value is out of range.
  bool IsValid(std::string* error) const;
};

/// One platform's wrenches over time, in the lab frame, SI units. S rows, one per sample.
struct ForcePlateSignals {
  int type = 0;                            ///< FORCE_PLATFORM:TYPE
  Vector3 centre = Vector3::Zero();        ///< geometric centre of the surface, lab [m]
  Matrix3 rotation = Matrix3::Identity();  ///< columns: the plate axes in the lab
  Eigen::MatrixX3d force;                  ///< [N] force applied to the plate
  Eigen::MatrixX3d moment;                 ///< [N m] moment about `centre`
  Eigen::MatrixX3d cop;                    ///< [m] centre of pressure, NaN where undefined
  Eigen::MatrixX3d free_moment;            ///< [N m] along the plate normal, NaN where undefined
};

/// All platforms of a trial on one time base.
struct ForcePlateData {
  VectorX time;  ///< S sample times [s]
  std::vector<ForcePlateSignals> plates;
};

/// Computes every platform of FORCE_PLATFORM:USED from the analog channels of `c3d`.
/// `name` (the file) prefixes error messages.
/// @throws motid::Error naming the parameter at fault: an unsupported TYPE, too few CHANNEL
/// entries for the type, a missing or wrongly sized CAL_MATRIX for type 4, degenerate CORNERS,
/// force or moment channels in units that are not forces and moments, or invalid options.
ForcePlateData ComputeForcePlates(const C3dData& c3d, std::string_view name,
                                  const ForcePlateOptions& options = {});

/// The point at which TimeTableOfForcePlates() applies each force.
enum class ForcePlatePoint {
  kOrigin,  ///< the surface centre, with the full moment about it
  kCop,     ///< the centre of pressure, with the free moment
};

/// Units of the table written by TimeTableOfForcePlates(): forces in N, points in
/// `length`, moments in N times `length`.
struct ForcePlateTableOptions {
  ForcePlatePoint point = ForcePlatePoint::kOrigin;
  LengthUnit length = LengthUnit::kMetre;
};

/// The columns of OpenSim's ground-reaction files: time, then per platform k (1-based)
/// f<k>_1..3, p<k>_1..3, m<k>_1..3. With kCop, samples where the centre of pressure is undefined
/// are written as no load: zero force and moment at the surface centre.
TimeTable TimeTableOfForcePlates(const ForcePlateData& data,
                                 const ForcePlateTableOptions& options = {});

/// The length unit of a C3D file's points (POINT:UNITS), millimetres when it has none.
LengthUnit C3dPointUnit(const C3dData& c3d);

}  // namespace motid
