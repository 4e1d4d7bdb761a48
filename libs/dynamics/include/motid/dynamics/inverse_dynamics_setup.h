// OpenSim's inverse-dynamics setup files (*_Setup_InverseDynamics.xml), read so that
// `motid dynamics` can run them as they are. Paths are resolved as OpenSim resolves them: relative
// to the setup file's folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace motid {

struct InverseDynamicsSetup {
  std::filesystem::path file;                 ///< the setup file
  std::string name;                           ///< <InverseDynamicsTool name=...>
  std::filesystem::path model_file;           ///< <model_file>
  std::filesystem::path coordinates_file;     ///< <coordinates_file>
  std::filesystem::path external_loads_file;  ///< <external_loads_file>, empty if none
  std::filesystem::path results_directory;    ///< <results_directory>, empty if none
  std::string output_gen_force_file;          ///< <output_gen_force_file> as written
  /// <lowpass_cutoff_frequency_for_coordinates> [Hz]; negative: no filtering (OpenSim's default).
  double cutoff_hz = -1.0;
  std::optional<std::pair<double, double>> time_range;  ///< <time_range>
  std::vector<std::string> forces_to_exclude;           ///< <forces_to_exclude>
  /// <coordinates_in_degrees>: what to assume when the coordinates file does not say.
  std::optional<bool> coordinates_in_degrees;
};

/// Reads a setup file. @throws motid::Error naming the file, line and element (no
/// InverseDynamicsTool, a missing model or coordinates file entry, a malformed number or range).
InverseDynamicsSetup ReadInverseDynamicsSetup(const std::filesystem::path& path);

}  // namespace motid
