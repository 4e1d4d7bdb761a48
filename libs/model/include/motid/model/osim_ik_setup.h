// OpenSim's InverseKinematicsTool setup files (e.g. subject01_Setup_IK.xml): the task set, the
// files and the time range (docs/osim.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace motid {

struct OsimIkMarkerTask {
  std::string name;
  bool apply = true;
  double weight = 1.0;
};

/// value_type "default_value" (the coordinate's default), "manual_value" (`value`) or
/// "from_file" (the coordinate file's value at each time).
struct OsimIkCoordinateTask {
  std::string name;
  bool apply = true;
  double weight = 1.0;
  std::string value_type = "default_value";
  double value = 0.0;
};

struct OsimIkSetup {
  std::string model_file, marker_file, coordinate_file, output_motion_file;
  double start_time = 0.0, end_time = 0.0;
  double accuracy = 1e-5;
  std::vector<OsimIkMarkerTask> marker_tasks;
  std::vector<OsimIkCoordinateTask> coordinate_tasks;
};

/// Reads an InverseKinematicsTool document. Throws motid::Error naming the file, line and element.
OsimIkSetup ReadOsimIkSetup(const std::filesystem::path& path);

}  // namespace motid
