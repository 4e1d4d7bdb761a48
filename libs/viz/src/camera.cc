#include "motid/viz/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "view.h"

namespace motid {

Camera Camera::LookAt(const Vector3& eye, const Vector3& target, const Vector3& up, double fov_deg,
                      int width, int height) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.fov_deg = fov_deg;
  c.width = width;
  c.height = height;
  return c;
}

bool Camera::IsValid(std::string* why) const {
  auto fail = [why](const std::string& reason) {
    if (why) *why = "camera: " + reason;
    return false;
  };
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite())
    return fail("eye, target and up must be finite");
  const Vector3 forward = target - eye;
  if (!(forward.norm() > 1e-12)) return fail("eye and target coincide");
  if (!(forward.normalized().cross(up).norm() > 1e-9 * up.norm()) || up.norm() == 0.0)
    return fail("up is zero or parallel to the view direction target - eye");
  if (!(fov_deg > 0.0 && fov_deg < 180.0)) {
    std::ostringstream s;
    s << "fov_deg = " << fov_deg << " is outside (0, 180)";
    return fail(s.str());
  }
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    return fail("the size " + std::to_string(width) + " x " + std::to_string(height) +
                " px is outside [1, 16384]");
  if (!(near > 0.0) || !std::isfinite(near)) return fail("near must be positive and finite");
  return true;
}

namespace internal {

View::View(const Camera& camera) {
  std::string why;
  if (!camera.IsValid(&why)) throw Error(why);
  eye_ = camera.eye;
  forward_ = (camera.target - camera.eye).normalized();
  right_ = forward_.cross(camera.up).normalized();
  up_ = right_.cross(forward_);
  focal_ = 0.5 * camera.height / std::tan(0.5 * camera.fov_deg * std::numbers::pi / 180.0);
  cx_ = 0.5 * camera.width;
  cy_ = 0.5 * camera.height;
  near_ = camera.near;
  target_depth_ = (camera.target - camera.eye).norm();
}

}  // namespace internal

std::optional<ProjectedPoint> Project(const Camera& camera, const Vector3& p_world) {
  const internal::View view(camera);
  const Vector3 pc = view.ToCamera(p_world);
  if (!(pc.z() >= view.near())) return std::nullopt;
  return ProjectedPoint{view.ToPixel(pc), pc.z()};
}

void BoundingBox::Extend(const Vector3& p) {
  if (!p.allFinite()) return;
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void BoundingBox::Extend(const std::vector<Vector3>& points) {
  for (const Vector3& p : points) Extend(p);
}

BoundingBox LinkOriginsBox(const Data& data) {
  BoundingBox box;
  for (const Transform& pose : data.pose) box.Extend(pose.p);
  return box;
}

BoundingBox LinkOriginsBox(const Model& model, const std::vector<VectorX>& q) {
  Data data(model);
  BoundingBox box;
  for (std::size_t k = 0; k < q.size(); ++k) {
    if (q[k].size() != model.nq())
      throw Error("LinkOriginsBox: configuration " + std::to_string(k) + " has " +
                  std::to_string(q[k].size()) + " coordinates, the model '" + model.name() +
                  "' has " + std::to_string(model.nq()));
    ComputeForwardKinematics(model, q[k], &data);
    for (const Transform& pose : data.pose) box.Extend(pose.p);
  }
  return box;
}

Camera FrameBox(const BoundingBox& box_in, const FramingOptions& o) {
  if (box_in.empty()) throw Error("FrameBox: the bounding box is empty");
  if (!o.view_direction.allFinite() || !(o.view_direction.norm() > 0.0))
    throw Error("FrameBox: view_direction must be finite and non-zero");
  if (!(o.margin >= 0.0 && o.margin < 0.5)) throw Error("FrameBox: margin must be in [0, 0.5)");
  BoundingBox box = box_in;
  if (box.radius() < 1e-3) {
    const Vector3 c = box.center();
    box.min = c - Vector3::Constant(0.5);
    box.max = c + Vector3::Constant(0.5);
  }
  const Vector3 centre = box.center();
  const Vector3 dir = o.view_direction.normalized();
  Camera camera = Camera::LookAt(centre + dir, centre, o.up, o.fov_deg, o.width, o.height);
  std::string why;
  if (!camera.IsValid(&why)) throw Error("FrameBox: " + why);

  std::array<Vector3, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[k] = Vector3(k & 1 ? box.max.x() : box.min.x(), k & 2 ? box.max.y() : box.min.y(),
                         k & 4 ? box.max.z() : box.min.z());
  const double half_w = 0.5 * o.width * (1.0 - o.margin);
  const double half_h = 0.5 * o.height * (1.0 - o.margin);
  auto fits = [&](double distance) {
    camera.eye = centre + distance * dir;
    const internal::View view(camera);
    for (const Vector3& corner : corners) {
      const Vector3 pc = view.ToCamera(corner);
      if (pc.z() < view.near()) return false;
      const Eigen::Vector2d px = view.ToPixel(pc);
      if (std::abs(px.x() - 0.5 * o.width) > half_w || std::abs(px.y() - 0.5 * o.height) > half_h)
        return false;
    }
    return true;
  };
  // The projected box shrinks monotonically as the eye backs away along `dir`.
  double lo = 0.0, hi = 4.0 * box.radius() + 1.0;
  while (!fits(hi)) hi *= 2.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? hi : lo) = mid;
  }
  camera.eye = centre + hi * dir;
  return camera;
}

}  // namespace motid
