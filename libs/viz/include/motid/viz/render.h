// Stick-figure drawings of a Model in a posture, with markers, paths and snapshots of motions.
#pragma once

#include <string>
#include <vector>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"
#include "motid/viz/camera.h"
#include "motid/viz/color.h"
#include "motid/viz/image.h"

namespace motid {

enum class MarkerShape { kDot, kCross, kRing };

/// Extra points, e.g. target points of a trajectory optimization. Non-finite points are skipped.
struct PointSet {
  std::vector<Vector3> points;  ///< world frame [m]
  Color color{200, 40, 40};
  double size = 6.0;  ///< radius of a dot or ring, half-width of a cross [px]
  MarkerShape shape = MarkerShape::kCross;
};

/// An extra polyline, e.g. an end-effector path. A non-finite point breaks the line.
struct Path {
  std::vector<Vector3> points;  ///< world frame [m]
  Color color{232, 118, 0};
  double width = 2.0;  ///< [px]
  bool dashed = false;
};

/// What RenderModel() draws and how. Sizes in pixels scale with perspective: they hold at the
/// distance of the camera target, grow nearer and shrink farther (within a factor 0.6 - 1.6).
struct RenderOptions {
  Color background = kColorWhite;

  bool draw_segments = true;  ///< a segment from each joint to the joints of its child links
  Color segment_color{80, 110, 150};
  double segment_width = 6.0;  ///< [px]

  bool draw_joints = true;  ///< a ball at every moving joint, a smaller one at fixed leaf links
  Color joint_color{235, 150, 40};
  double joint_radius = 7.0;  ///< [px]

  bool draw_frames = false;         ///< short x (red), y (green), z (blue) axes of every link frame
  double frame_axis_length = 0.08;  ///< [m]
  double frame_width = 2.0;         ///< [px]

  Color model_marker_color{30, 100, 200};    ///< model markers: filled dots
  Color measured_marker_color{210, 40, 40};  ///< measured markers: crosses
  double marker_size = 4.5;                  ///< [px]
  bool draw_marker_residuals = true;         ///< a line from model marker k to measured marker k
  Color residual_color{120, 120, 120};

  bool draw_ground = true;      ///< a grid on the plane z = ground_height under the scene
  double ground_height = 0.0;   ///< [m]
  double ground_spacing = 0.0;  ///< grid spacing [m]; <= 0 picks a round value from the scene size
  Color ground_color{220, 220, 220};

  /// Colours fade towards the background with depth by up to this fraction (0: no depth cue).
  double depth_fade = 0.3;

  std::vector<Path> paths;           ///< depth-sorted with the model
  std::vector<PointSet> point_sets;  ///< drawn on top of the model and the paths

  std::string text;   ///< overlay at the top left (e.g. "t = 1.25 s"); '\n' starts a new line
  std::string title;  ///< centred at the top; may be empty

  /// With markers: a legend at the bottom left telling the model markers (dots) from the
  /// measured ones (crosses).
  bool draw_legend = true;
  /// World x, y, z axes (red, green, blue, labelled) at the world origin, and a scale bar with
  /// its length in metres at the bottom right. Off for stills; RenderMotionSnapshots() has its
  /// own switches, on by default.
  bool draw_axes = false;
  bool draw_scale = false;

  int supersample = 2;  ///< drawing resolution factor for anti-aliasing, 1 - 4

  /// False, with the reason in `why` (if not null), for a supersample factor outside 1 - 4 or
  /// negative or non-finite sizes.
  bool IsValid(std::string* why) const;
};

/// Draws `model` in the posture held by `data` (after ComputeForwardKinematics()) as a stick figure
/// with perspective, shapes sorted far to near (painter's order), anti-aliased: the ground grid,
/// then segments, joints, frames, markers and paths, then the point sets, then the text, the
/// title, the axes and scale bar if asked, and the marker legend (with draw_legend, when markers
/// are drawn).
/// @param model_markers_world     model markers [m], world frame, drawn as filled dots
/// @param measured_markers_world  measured markers [m], world frame, drawn as crosses; with
///        draw_marker_residuals, a line joins each to the model marker of the same index, so the
///        lists must then be of equal length (unless one is empty). Non-finite markers (gaps in
///        a recording) are skipped.
/// @param[out] out  camera.width x camera.height.
/// Throws motid::Error for an invalid camera or options, data of another model, or unpaired
/// marker lists.
void RenderModel(const Model& model, const Data& data,
                 const std::vector<Vector3>& model_markers_world,
                 const std::vector<Vector3>& measured_markers_world, const Camera& camera,
                 const RenderOptions& options, Image* out);

/// RenderModel() without markers.
void RenderModel(const Model& model, const Data& data, const Camera& camera,
                 const RenderOptions& options, Image* out);

struct SnapshotOptions {
  /// Styling of each snapshot; its paths and point sets are drawn on top of all snapshots, its
  /// text as the overlay.
  RenderOptions render;
  /// Colour intensity of the first snapshot: its colours are blended with the background by
  /// 1 - first_intensity. It grows linearly to 1 (full colour) for the last snapshot.
  double first_intensity = 0.25;
  Color path_color{232, 118, 0};    ///< the end-effector path
  double path_width = 2.5;          ///< [px]
  Color target_color{200, 40, 40};  ///< target points, drawn as rings with a centre dot
  double target_size = 7.0;         ///< [px]
  /// Time of each snapshot [s]: each is labelled "t = 0.5 s" above its highest link origin.
  /// Empty: no labels; otherwise one per snapshot.
  std::vector<double> times;
  bool draw_axes = true;   ///< world x, y, z axes at the origin, labelled
  bool draw_scale = true;  ///< a scale bar with its length in metres
};

/// Several instants of a motion in one picture (as in the paper's Fig. 3): the model at each
/// configuration of `q_snapshots` (each of size model.nq()) in time order, earlier ones faded,
/// then `end_effector_path` and options.render.paths, then `targets` (world frame [m]) and
/// options.render.point_sets on top, then the world axes, the scale bar, the time labels and
/// options.render.title.
/// @param[out] out  camera.width x camera.height.
/// Throws motid::Error for an invalid camera or options, a configuration of the wrong size, or
/// times that are not one finite value per snapshot.
void RenderMotionSnapshots(const Model& model, const std::vector<VectorX>& q_snapshots,
                           const std::vector<Vector3>& end_effector_path,
                           const std::vector<Vector3>& targets, const Camera& camera,
                           const SnapshotOptions& options, Image* out);

/// The world position of the origin of `link` at each configuration of `q` (forward kinematics),
/// e.g. the end-effector path for RenderMotionSnapshots(). Throws motid::Error for a bad link
/// index or configuration size.
std::vector<Vector3> LinkOriginPath(const Model& model, const std::vector<VectorX>& q, int link);

}  // namespace motid
