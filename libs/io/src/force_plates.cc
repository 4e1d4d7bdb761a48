#include "motid/io/force_plates.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "motid/core/error.h"

namespace motid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Lower(std::string_view text) {
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c)) && c != '.' && c != '*' && c != '-' &&
        c != '_')
      s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// What one analog channel of a platform holds, for its unit check.
enum class ChannelKind { kForce, kMoment, kLength };

// Factor from the channel's unit (ANALOG:UNITS) to N, N m or m. An empty unit is taken as N,
// N times the point unit, or the point unit.
double ChannelScale(const C3dAnalog& analog, int channel, ChannelKind kind, LengthUnit point_unit,
                    std::string_view name) {
  const std::string unit =
      channel < static_cast<int>(analog.units.size()) ? Lower(analog.units[channel]) : "";
  auto fail = [&]() -> double {
    throw Error(std::string(name) + ": ANALOG:UNITS of channel " + std::to_string(channel + 1) +
                " ('" + analog.labels[channel] + "') is '" + analog.units[channel] +
                "', expected " +
                (kind == ChannelKind::kForce    ? "a force (N)"
                 : kind == ChannelKind::kMoment ? "a moment (Nmm, Nm)"
                                                : "a length (mm, m)") +
                " for a force-platform channel");
  };
  switch (kind) {
    case ChannelKind::kForce:
      if (unit.empty() || unit == "n") return 1.0;
      if (unit == "kn") return 1000.0;
      return fail();
    case ChannelKind::kMoment: {
      if (unit.empty()) return MetresPer(point_unit);
      if (unit.size() < 2 || unit[0] != 'n') return fail();
      const std::optional<LengthUnit> length = ParseLengthUnit(unit.substr(1));
      if (!length) return fail();
      return MetresPer(*length);
    }
    case ChannelKind::kLength: {
      if (unit.empty()) return MetresPer(point_unit);
      const std::optional<LengthUnit> length = ParseLengthUnit(unit);
      if (!length) return fail();
      return MetresPer(*length);
    }
  }
  return fail();
}

int ChannelsOfType(int type) {
  switch (type) {
    case 1:
    case 2:
    case 4:
      return 6;
    case 3:
      return 8;
    default:
      return 0;
  }
}

// Plate axes from the corners: x from corner 2 to 1 and from 3 to 4, y from 4 to 1 and from 3
// to 2 (the means of the two parallel edges), made orthonormal with x kept.
Matrix3 PlateRotation(const Eigen::Matrix<double, 3, 4>& c, std::string_view name, int plate) {
  const Vector3 x = (c.col(0) - c.col(1)) + (c.col(3) - c.col(2));
  const Vector3 y = (c.col(0) - c.col(3)) + (c.col(1) - c.col(2));
  const Vector3 z = x.cross(y);
  if (x.norm() < 1e-9 || z.norm() < 1e-12 * (1.0 + x.squaredNorm() + y.squaredNorm()))
    throw Error(std::string(name) + ": FORCE_PLATFORM:CORNERS of platform " +
                std::to_string(plate + 1) + " do not span a plane");
  Matrix3 R;
  R.col(0) = x.normalized();
  R.col(2) = z.normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  return R;
}

}  // namespace

bool ForcePlateOptions::IsValid(std::string* error) const {
  if (!std::isfinite(cop_threshold) || cop_threshold < 0.0) {
    if (error) *error = "cop_threshold must be a finite number >= 0 [N]";
    return false;
  }
  return true;
}

LengthUnit C3dPointUnit(const C3dData& c3d) {
  if (const C3dParameter* p = c3d.FindParameter("POINT", "UNITS"); p && !p->strings.empty())
    if (std::optional<LengthUnit> u = ParseLengthUnit(p->strings.front())) return *u;
  return LengthUnit::kMillimetre;
}

ForcePlateData ComputeForcePlates(const C3dData& c3d, std::string_view name,
                                  const ForcePlateOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error(std::string(name) + ": force plates: " + why);
  const C3dAnalog& analog = c3d.analog;
  const LengthUnit point_unit = C3dPointUnit(c3d);
  const Eigen::Index total = analog.values.rows();
  const int spf = std::max(analog.samples_per_frame, 1);

  ForcePlateData out;
  // Sample rows of analog.values that make up the output, and their times.
  std::vector<Eigen::Index> rows;
  if (options.rate == ForcePlateRate::kAnalog) {
    rows.resize(static_cast<std::size_t>(total));
    for (Eigen::Index k = 0; k < total; ++k) rows[static_cast<std::size_t>(k)] = k;
  } else {
    for (Eigen::Index k = 0; k < total; k += spf) rows.push_back(k);
  }
  const Eigen::Index S = static_cast<Eigen::Index>(rows.size());
  out.time.resize(S);
  const double rate = analog.rate > 0.0 ? analog.rate : 1.0;
  for (Eigen::Index s = 0; s < S; ++s)
    out.time[s] = analog.start_time + static_cast<double>(rows[static_cast<std::size_t>(s)]) / rate;
  if (!c3d.force_platforms.empty() && !(analog.rate > 0.0))
    throw Error(std::string(name) + ": ANALOG:RATE must be positive for force platforms");

  for (std::size_t p = 0; p < c3d.force_platforms.size(); ++p) {
    const ForcePlatform& fp = c3d.force_platforms[p];
    const int plate = static_cast<int>(p);
    const std::string which = "platform " + std::to_string(plate + 1);
    const int needed = ChannelsOfType(fp.type);
    if (needed == 0)
      throw Error(std::string(name) + ": FORCE_PLATFORM:TYPE of " + which + " is " +
                  std::to_string(fp.type) + ", supported are 1, 2, 3 and 4");
    if (static_cast<int>(fp.channels.size()) < needed)
      throw Error(std::string(name) + ": FORCE_PLATFORM:CHANNEL of " + which + " has " +
                  std::to_string(fp.channels.size()) + " channels, type " +
                  std::to_string(fp.type) + " needs " + std::to_string(needed));
    for (int k = 0; k < needed; ++k)
      if (fp.channels[k] < 0)
        throw Error(std::string(name) + ": FORCE_PLATFORM:CHANNEL of " + which +
                    " leaves channel " + std::to_string(k + 1) + " unassigned");
    if (fp.type == 4 && (fp.calibration.rows() != 6 || fp.calibration.cols() != 6))
      throw Error(std::string(name) + ": FORCE_PLATFORM:CAL_MATRIX of " + which +
                  " must be 6 x 6 for a type-4 platform (has " +
                  std::to_string(fp.calibration.rows()) + " x " +
                  std::to_string(fp.calibration.cols()) + ")");

    // Unit factors per channel of the type's layout.
    std::array<ChannelKind, 8> kinds{};
    kinds.fill(ChannelKind::kForce);
    if (fp.type == 1) kinds[3] = kinds[4] = ChannelKind::kLength, kinds[5] = ChannelKind::kMoment;
    if (fp.type == 2 || fp.type == 4) kinds[3] = kinds[4] = kinds[5] = ChannelKind::kMoment;
    // A type-4 matrix maps the channels as stored (often volts) to N and N times the point
    // unit, so only its output is scaled.
    std::array<double, 8> scale{};
    scale.fill(1.0);
    if (fp.type != 4)
      for (int k = 0; k < needed; ++k)
        scale[k] = ChannelScale(analog, fp.channels[k], kinds[k], point_unit, name);
    const double cal_moment_scale = MetresPer(point_unit);

    ForcePlateSignals sig;
    sig.type = fp.type;
    sig.centre = fp.corners.rowwise().mean();
    sig.rotation = PlateRotation(fp.corners, name, plate);
    const Matrix3& R = sig.rotation;
    const Vector3 origin(fp.origin.x(), fp.origin.y(),
                         fp.type == 3 ? std::abs(fp.origin.z()) : fp.origin.z());
    sig.force.resize(S, 3);
    sig.moment.resize(S, 3);
    sig.cop.resize(S, 3);
    sig.free_moment.resize(S, 3);

    Eigen::Matrix<double, 8, 1> raw;
    for (Eigen::Index s = 0; s < S; ++s) {
      const Eigen::Index row = rows[static_cast<std::size_t>(s)];
      for (int k = 0; k < needed; ++k) raw[k] = analog.values(row, fp.channels[k]) * scale[k];
      Vector3 F, M;  // plate axes; M about the surface centre
      switch (fp.type) {
        case 1: {
          F = raw.head<3>();
          const double cx = raw[3], cy = raw[4], tz = raw[5];
          M = Vector3(cy * F.z(), -cx * F.z(), tz + cx * F.y() - cy * F.x());
          break;
        }
        case 3: {
          const double a = origin.x(), b = origin.y();
          F = Vector3(raw[0] + raw[1], raw[2] + raw[3], raw[4] + raw[5] + raw[6] + raw[7]);
          const Vector3 Ms(b * (raw[4] + raw[5] - raw[6] - raw[7]),
                           a * (-raw[4] + raw[5] + raw[6] - raw[7]),
                           b * (-raw[0] + raw[1]) + a * (raw[2] - raw[3]));
          M = Ms + Vector3(0.0, 0.0, origin.z()).cross(F);
          break;
        }
        default: {
          Vector6 w = raw.head<6>();
          if (fp.type == 4) {
            w = fp.calibration * w;
            w.tail<3>() *= cal_moment_scale;
          }
          F = w.head<3>();
          M = w.tail<3>() + origin.cross(F);
          break;
        }
      }
      sig.force.row(s) = (R * F).transpose();
      sig.moment.row(s) = (R * M).transpose();
      if (std::abs(F.z()) > options.cop_threshold && F.z() != 0.0) {
        const double px = -M.y() / F.z(), py = M.x() / F.z();
        const double tz = M.z() + py * F.x() - px * F.y();
        sig.cop.row(s) = (sig.centre + R * Vector3(px, py, 0.0)).transpose();
        sig.free_moment.row(s) = (R.col(2) * tz).transpose();
      } else {
        sig.cop.row(s).setConstant(kNaN);
        sig.free_moment.row(s).setConstant(kNaN);
      }
    }
    out.plates.push_back(std::move(sig));
  }
  return out;
}

TimeTable TimeTableOfForcePlates(const ForcePlateData& data,
                                 const ForcePlateTableOptions& options) {
  TimeTable table;
  table.time = data.time;
  const Eigen::Index S = data.time.size();
  const int P = static_cast<int>(data.plates.size());
  table.values.resize(S, 9 * P);
  const double per_length = 1.0 / MetresPer(options.length);
  for (int p = 0; p < P; ++p) {
    const std::string k = std::to_string(p + 1);
    for (const char* q : {"f", "p", "m"})
      for (int c = 1; c <= 3; ++c) table.labels.push_back(q + k + "_" + std::to_string(c));
    const ForcePlateSignals& sig = data.plates[static_cast<std::size_t>(p)];
    for (Eigen::Index s = 0; s < S; ++s) {
      Vector3 f = sig.force.row(s).transpose(), point = sig.centre;
      Vector3 m = sig.moment.row(s).transpose();
      if (options.point == ForcePlatePoint::kCop) {
        if (std::isnan(sig.cop(s, 0))) {
          f.setZero();
          m.setZero();
        } else {
          point = sig.cop.row(s).transpose();
          m = sig.free_moment.row(s).transpose();
        }
      }
      table.values.block<1, 3>(s, 9 * p) = f.transpose();
      table.values.block<1, 3>(s, 9 * p + 3) = per_length * point.transpose();
      table.values.block<1, 3>(s, 9 * p + 6) = per_length * m.transpose();
    }
  }
  return table;
}

}  // namespace motid
