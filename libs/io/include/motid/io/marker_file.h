// Reading marker trajectories from a file by its extension: the one place that chooses between
// the TRC and C3D readers.
#pragma once

#include <filesystem>
#include <string>

#include "motid/io/marker_trajectories.h"

namespace motid {

/// True if `path` ends in .trc or .c3d (any case).
bool IsMarkerFile(const std::filesystem::path& path);

/// The marker trajectories of a .trc or .c3d file (chosen by the extension, in any case).
/// Throws motid::Error naming the file for another extension and for what the reader rejects.
MarkerTrajectories ReadMarkerFile(const std::filesystem::path& path);

}  // namespace motid
