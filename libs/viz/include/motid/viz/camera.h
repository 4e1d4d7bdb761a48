// A pinhole camera for drawing models, and framing of a scene's bounding box.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// A perspective camera at `eye` looking at `target`, with `up` pointing up in the image. The image
/// x axis points right, y down; pixel (0, 0) is the top-left corner, so `target` projects to
/// (width / 2, height / 2). All positions in the world frame [m].
struct Camera {
  Vector3 eye = Vector3(2.0, -1.5, 1.2);
  Vector3 target = Vector3::Zero();
  Vector3 up = Vector3::UnitZ();  ///< need not be orthogonal to the view direction
  double fov_deg = 35.0;          ///< vertical field of view [deg], in (0, 180)
  int width = 800;                ///< image width [px]
  int height = 600;               ///< image height [px]
  double near = 1e-3;             ///< points nearer than this along the view axis are culled [m]

  static Camera LookAt(const Vector3& eye, const Vector3& target,
                       const Vector3& up = Vector3::UnitZ(), double fov_deg = 35.0, int width = 800,
                       int height = 600);

  /// False, with the reason in `why` (if not null), for non-finite vectors, eye == target, `up`
  /// parallel to the view direction, a field of view outside (0, 180), sizes outside
  /// [1, 16384] or near <= 0.
  bool IsValid(std::string* why) const;
};

/// A point projected by a Camera.
struct ProjectedPoint {
  Eigen::Vector2d pixel;  ///< image coordinates [px]
  double depth = 0.0;     ///< distance along the view axis [m], >= Camera::near
};

/// Perspective projection of `p_world` [m]; nullopt if it lies nearer than camera.near (e.g. at or
/// behind the eye). The camera must be valid (Camera::IsValid).
std::optional<ProjectedPoint> Project(const Camera& camera, const Vector3& p_world);

/// An axis-aligned box in the world frame [m]; empty until a finite point is added.
struct BoundingBox {
  Vector3 min = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 max = Vector3::Constant(-std::numeric_limits<double>::infinity());

  /// Grows the box to contain `p`; non-finite points are ignored.
  void Extend(const Vector3& p);
  void Extend(const std::vector<Vector3>& points);
  bool empty() const { return !(min.array() <= max.array()).all(); }
  Vector3 center() const { return 0.5 * (min + max); }
  /// Half the diagonal [m].
  double radius() const { return empty() ? 0.0 : 0.5 * (max - min).norm(); }
};

/// The box of all link origins data.pose[i].p after forward kinematics.
BoundingBox LinkOriginsBox(const Data& data);
/// The box of all link origins over the configurations `q` (each of size model.nq()).
BoundingBox LinkOriginsBox(const Model& model, const std::vector<VectorX>& q);

struct FramingOptions {
  /// Direction from the target towards the eye (any length); the default looks from the front
  /// (+x), right (-y) and above.
  Vector3 view_direction = Vector3(1.0, -0.75, 0.45);
  Vector3 up = Vector3::UnitZ();
  double fov_deg = 35.0;
  int width = 800;
  int height = 600;
  double margin = 0.08;  ///< fraction of the half-width and half-height left free at the borders
};

/// A camera looking at the centre of `box` along options.view_direction, at the smallest distance
/// at which all eight corners project inside the image with the margin. A box smaller than 1 mm
/// is grown to 0.5 m around its centre. Throws motid::Error if `box` is empty or the options are
/// invalid.
Camera FrameBox(const BoundingBox& box, const FramingOptions& options = {});

}  // namespace motid
