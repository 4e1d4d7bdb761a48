// Length and angle units found in motion-capture and OpenSim files, and conversions between them.
#pragma once

#include <optional>
#include <string_view>

namespace motid {

/// Length units of marker files (TRC `Units`, C3D `POINT:UNITS`). motid stores lengths in metres.
enum class LengthUnit { kMetre, kCentimetre, kMillimetre };

/// Angle units of joint-angle files (OpenSim `inDegrees`). motid stores angles in radians.
enum class AngleUnit { kRadian, kDegree };

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

/// Parses "m", "cm", "mm" and the spelled-out forms ("metres", "meters", "millimeters", ...),
/// ignoring case and surrounding blanks. std::nullopt for anything else.
std::optional<LengthUnit> ParseLengthUnit(std::string_view text);

/// The short name as written to files: "m", "cm" or "mm".
std::string_view ToString(LengthUnit unit);
std::string_view ToString(AngleUnit unit);

/// Metres in one `unit` (1, 0.01 or 0.001).
double MetresPer(LengthUnit unit);

/// Factor f such that a length of x in `from` is x * f in `to`.
double LengthScale(LengthUnit from, LengthUnit to);

/// Factor f such that an angle of x in `from` is x * f in `to`.
double AngleScale(AngleUnit from, AngleUnit to);

inline double DegToRad(double degrees) { return degrees * kDegToRad; }
inline double RadToDeg(double radians) { return radians * kRadToDeg; }

}  // namespace motid
