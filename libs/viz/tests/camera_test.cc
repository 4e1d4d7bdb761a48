// Perspective projection and framing.
#include "motid/viz/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"

namespace motid {
namespace {

TEST(Camera, TargetProjectsToTheImageCentre) {
  const Camera c =
      Camera::LookAt({2.0, -1.0, 1.5}, {0.1, 0.2, 0.3}, Vector3::UnitZ(), 40.0, 640, 480);
  const auto p = Project(c, c.target);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->pixel.x(), 320.0, 1e-9);
  EXPECT_NEAR(p->pixel.y(), 240.0, 1e-9);
  EXPECT_NEAR(p->depth, (c.target - c.eye).norm(), 1e-12);
}

TEST(Camera, PointsAtOrBehindTheEyeAreCulled) {
  const Camera c = Camera::LookAt({3.0, 0.0, 0.0}, Vector3::Zero());
  EXPECT_FALSE(Project(c, c.eye).has_value());
  EXPECT_FALSE(Project(c, Vector3(4.0, 0.0, 0.0)).has_value());
  EXPECT_TRUE(Project(c, Vector3(2.9, 0.0, 0.0)).has_value());
}

TEST(Camera, ImageAxesPointRightAndDown) {
  // Looking along -x with z up, the image x axis is the world +y = forward x up.
  const Camera c =
      Camera::LookAt({3.0, 0.0, 0.0}, Vector3::Zero(), Vector3::UnitZ(), 60.0, 400, 300);
  const Vector3 right = (c.target - c.eye).normalized().cross(c.up);
  const auto r = Project(c, 0.2 * right);
  const auto u = Project(c, Vector3(0.0, 0.0, 0.2));
  ASSERT_TRUE(r && u);
  EXPECT_GT(r->pixel.x(), 200.0);
  EXPECT_NEAR(r->pixel.y(), 150.0, 1e-9);
  EXPECT_LT(u->pixel.y(), 150.0);
  EXPECT_NEAR(u->pixel.x(), 200.0, 1e-9);
  // Vertical field of view: a point at half the angle lands on the top border.
  const double h = 3.0 * std::tan(std::numbers::pi / 6.0);
  EXPECT_NEAR(Project(c, Vector3(0.0, 0.0, h))->pixel.y(), 0.0, 1e-9);
}

TEST(Camera, InvalidCamerasAreRejected) {
  Camera c;
  std::string why;
  EXPECT_TRUE(c.IsValid(&why)) << why;
  c.target = c.eye;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("coincide"), std::string::npos);
  EXPECT_THROW(Project(c, Vector3::Zero()), Error);
  c = Camera::LookAt({0.0, 0.0, 3.0}, Vector3::Zero(), Vector3::UnitZ());
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("parallel"), std::string::npos);
  c = Camera();
  c.fov_deg = 180.0;
  EXPECT_FALSE(c.IsValid(nullptr));
  c = Camera();
  c.width = 0;
  EXPECT_FALSE(c.IsValid(nullptr));
}

TEST(Camera, FrameBoxKeepsAllCornersInsideTheImage) {
  const Model model = MakeHumanoid();
  Data data(model);
  ComputeForwardKinematics(model, VectorX::Zero(model.nq()), &data);
  const BoundingBox box = LinkOriginsBox(data);
  ASSERT_FALSE(box.empty());
  FramingOptions o;
  o.width = 640;
  o.height = 480;
  const Camera c = FrameBox(box, o);
  EXPECT_NEAR((c.target - box.center()).norm(), 0.0, 1e-12);
  double max_dy = 0.0, max_dx = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vector3 corner(k & 1 ? box.max.x() : box.min.x(), k & 2 ? box.max.y() : box.min.y(),
                         k & 4 ? box.max.z() : box.min.z());
    const auto p = Project(c, corner);
    ASSERT_TRUE(p.has_value());
    EXPECT_GE(p->pixel.x(), 0.0);
    EXPECT_LE(p->pixel.x(), 640.0);
    EXPECT_GE(p->pixel.y(), 0.0);
    EXPECT_LE(p->pixel.y(), 480.0);
    max_dx = std::max(max_dx, std::abs(p->pixel.x() - 320.0));
    max_dy = std::max(max_dy, std::abs(p->pixel.y() - 240.0));
  }
  // Tight: some corner touches the margin.
  EXPECT_NEAR(std::max(max_dx / 320.0, max_dy / 240.0), 1.0 - o.margin, 1e-6);
  EXPECT_THROW(FrameBox(BoundingBox{}), Error);
}

TEST(Camera, BoxOfAMotionCoversEveryConfiguration) {
  const Model arm = MakeSpherical5Arm();
  VectorX bent = VectorX::Zero(arm.nq());
  bent(1) = 1.2;  // joint 1 about y
  const BoundingBox box = LinkOriginsBox(arm, {VectorX::Zero(arm.nq()), bent});
  EXPECT_NEAR(box.max.z(), 1.0, 1e-12);
  EXPECT_GT(box.max.x(), 0.5);
  EXPECT_THROW(LinkOriginsBox(arm, {VectorX::Zero(3)}), Error);
}

}  // namespace
}  // namespace motid
