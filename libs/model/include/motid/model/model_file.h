// One entry point for model files: the format follows from the extension (docs/osim.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "motid/model/model.h"
#include "motid/model/osim.h"
#include "motid/model/urdf.h"

namespace motid {

struct ModelLoadOptions {
  UrdfOptions urdf;  ///< for .urdf files
};

/// A model with what its file says about coordinates and markers.
struct LoadedModel {
  Model model;
  /// One per entry of q, in q order. URDF: CoordinateNames() (the joint name for 1-DOF joints,
  /// "<joint>[k]" for coordinate k of a spherical or free joint, as motid's tables name them);
  /// ranges from the joint limits. OpenSim: the model's coordinates with their defaults and flags.
  std::vector<OsimCoordinate> coordinates;
  /// The .osim marker set (link frame positions); empty for URDF.
  std::vector<OsimMarker> markers;
  /// One line per element the reader skipped (OpenSim muscles, controllers, ...).
  std::vector<std::string> ignored;
  std::string format;  ///< "urdf" or "osim"
};

/// Reads `path` by its extension, case-insensitively: .urdf (ReadUrdf) or .osim (ReadOsim).
/// Throws motid::Error naming the file for another extension or any error in the file.
LoadedModel LoadModel(const std::filesystem::path& path, const ModelLoadOptions& options = {});

}  // namespace motid
