// Pictures and videos of a model along a joint trajectory with its markers and measured markers
// (what `motid render` draws), and plots of the columns of a table over time.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/time_table.h"
#include "motid/model/model.h"

namespace motid {

/// Joint configurations over time.
struct SceneTrajectory {
  std::vector<double> time;  ///< [s]
  std::vector<VectorX> q;    ///< nv each
};

/// The table of a .csv, .mot or .sto file (by extension). Throws motid::Error starting with
/// `what` for another extension or a missing file.
TimeTable ReadTableFile(const std::string& path, const std::string& what);

/// Index of each coordinate's column in `table`: named <joint> (1-DOF) or <joint>[k], optionally
/// prefixed "q:", or else q0 ... q<nv-1> in coordinate order. Throws motid::Error starting with
/// `what` naming the first coordinate without a column.
std::vector<int> CoordinateColumns(const Model& model, const TimeTable& table,
                                   const std::string& what);

/// The joint trajectory of a .csv, .mot or .sto file (CoordinateColumns(); angles in degrees
/// when the table says so). Throws motid::Error naming the file, row and column of a bad value.
SceneTrajectory ReadSceneTrajectory(const Model& model, const std::string& path,
                                    const std::string& what);

/// The frame of `markers` nearest to `time`, or -1 if none lies within half a sample period.
int NearestFrame(const MarkerTrajectories& markers, double time);

/// Choices for RenderScene().
struct SceneOptions {
  MarkerSet markers;              ///< model markers, drawn as dots joined to their link
  std::vector<int> marker_links;  ///< link index of each marker
  std::optional<SceneTrajectory> trajectory;
  VectorX q;                                        ///< the configuration without a trajectory (nv)
  std::optional<MarkerTrajectories> measured;       ///< drawn as crosses, matched by name
  Matrix3 measured_to_world = Matrix3::Identity();  ///< lab frame of the measured markers
  std::optional<double> time;  ///< still picture: the instant of the trajectory / measured frame
  double azimuth = -37.0, elevation = 20.0;  ///< [deg]
  std::optional<double> distance;            ///< [m]; default: frame the scene
  std::optional<Vector3> target, eye;        ///< [m]; an eye overrides azimuth and elevation
  double fov = 35.0;                         ///< [deg]
  int width = 800, height = 600;
  /// A .png picture; with a trajectory a .mp4 or .avi video, or else a folder of PNG frames.
  std::string output;
  std::optional<double> fps;  ///< default: the rate of the trajectory
  bool ground_auto = true, ground_off = false;
  double ground = 0.0;  ///< [m], with ground_auto false
  /// Video only: called after each frame written with the frames done and their total.
  std::function<void(long done, long total)> frame_progress;

  /// True when `output` names a video or image sequence rather than a .png.
  bool video() const;
};

/// What RenderScene() or PlotTableFile() wrote.
struct SceneResult {
  std::string written;  ///< the file (or video description) written
  std::string line;     ///< one line for the user, e.g. "out.png 800x600 PNG"
};

/// Draws `model` (a still picture of one configuration, or every trajectory row to a video) with
/// one camera and ground for all frames. Throws motid::Error for a bad camera and
/// ComputationError when the kinematics are not finite.
SceneResult RenderScene(const Model& model, const SceneOptions& options);

/// Plots every column of `table` over time to the .png `output`, titled `title`.
SceneResult PlotTableColumns(const TimeTable& table, const std::string& title, int width,
                             int height, const std::string& output);

}  // namespace motid
