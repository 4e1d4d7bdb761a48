#include "motid/io/marker_trajectories.h"

#include <cmath>
#include <string>

#include "motid/core/error.h"

namespace motid {

int MarkerTrajectories::Find(std::string_view label) const {
  for (int i = 0; i < num_markers(); ++i)
    if (labels[i] == label) return i;
  return -1;
}

bool MarkerTrajectories::IsMissing(int frame, int marker) const {
  for (int k = 0; k < 3; ++k)
    if (std::isnan(positions(frame, 3 * marker + k))) return true;
  return false;
}

MissingMask MarkerTrajectories::Missing() const {
  MissingMask mask(num_frames(), num_markers());
  for (int f = 0; f < num_frames(); ++f)
    for (int m = 0; m < num_markers(); ++m) mask(f, m) = IsMissing(f, m);
  return mask;
}

int MarkerTrajectories::CountMissing(int marker) const {
  int n = 0;
  for (int f = 0; f < num_frames(); ++f) n += IsMissing(f, marker) ? 1 : 0;
  return n;
}

int MarkerTrajectories::CountMissing() const {
  int n = 0;
  for (int m = 0; m < num_markers(); ++m) n += CountMissing(m);
  return n;
}

void MarkerTrajectories::CheckConsistent(std::string_view context) const {
  const std::string where(context);
  if (positions.cols() != 3 * static_cast<Eigen::Index>(labels.size()))
    throw Error(where + ": positions has " + std::to_string(positions.cols()) +
                " columns, expected 3 x " + std::to_string(labels.size()) + " markers");
  if (time.size() != positions.rows())
    throw Error(where + ": time has " + std::to_string(time.size()) + " samples, positions " +
                std::to_string(positions.rows()) + " frames");
  if (frame_numbers.size() != 0 && frame_numbers.size() != positions.rows())
    throw Error(where + ": frame_numbers has " + std::to_string(frame_numbers.size()) +
                " entries, positions " + std::to_string(positions.rows()) + " frames");
  if (!(rate > 0.0) || !std::isfinite(rate))
    throw Error(where + ": rate must be positive and finite");
}

}  // namespace motid
