// The camera frame of a Camera, computed once for many projections.
#pragma once

#include <Eigen/Core>

#include "motid/spatial/types.h"
#include "motid/viz/camera.h"

namespace motid::internal {

class View {
 public:
  /// Throws motid::Error for an invalid camera.
  explicit View(const Camera& camera);

  /// Camera coordinates [m]: x right, y up, z forward (depth).
  Vector3 ToCamera(const Vector3& p_world) const {
    const Vector3 d = p_world - eye_;
    return Vector3(right_.dot(d), up_.dot(d), forward_.dot(d));
  }
  /// Image coordinates [px] of a point in camera coordinates with z > 0.
  Eigen::Vector2d ToPixel(const Vector3& pc) const {
    return Eigen::Vector2d(cx_ + focal_ * pc.x() / pc.z(), cy_ - focal_ * pc.y() / pc.z());
  }
  double near() const { return near_; }
  /// Focal length [px]: a length L [m] at depth d [m] across the view spans focal() * L / d px.
  double focal() const { return focal_; }
  /// Depth of the camera target [m].
  double target_depth() const { return target_depth_; }

 private:
  Vector3 eye_, forward_, right_, up_;
  double focal_, cx_, cy_, near_, target_depth_;
};

}  // namespace motid::internal
