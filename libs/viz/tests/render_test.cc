// Stick figures, markers and snapshots of motions.
#include "motid/viz/render.h"

#include <gtest/gtest.h>

#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "test_util.h"

namespace motid {
namespace {

using viz_testing::CountPixels;
using viz_testing::Near;

// Side view of the upright arm: it spans z in [0, 1] at x = y = 0.
Camera SideCamera() {
  return Camera::LookAt({3.0, 0.0, 0.5}, {0.0, 0.0, 0.5}, Vector3::UnitZ(), 35.0, 400, 400);
}

RenderOptions Plain() {
  RenderOptions o;
  o.draw_ground = false;
  o.depth_fade = 0.0;
  return o;
}

TEST(Render, UprightArmIsAVerticalLineThroughTheCentre) {
  const Model arm = MakeSpherical5Arm();
  Data data(arm);
  ComputeForwardKinematics(arm, VectorX::Zero(arm.nq()), &data);
  const Camera camera = SideCamera();
  Image image;
  RenderModel(arm, data, camera, Plain(), &image);
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 400);

  const int base = static_cast<int>(Project(camera, Vector3::Zero())->pixel.y());
  const int tip = static_cast<int>(Project(camera, Vector3(0.0, 0.0, 1.0))->pixel.y());
  ASSERT_LT(tip, base - 200);
  for (int y = tip + 2; y <= base - 2; ++y) {
    EXPECT_FALSE(Near(image.pixel(200, y), kColorWhite, 30)) << "row " << y;
    EXPECT_TRUE(Near(image.pixel(170, y), kColorWhite, 0)) << "row " << y;
    EXPECT_TRUE(Near(image.pixel(230, y), kColorWhite, 0)) << "row " << y;
  }
  // Nothing above the tip or below the base.
  EXPECT_EQ(CountPixels(image, 0, 0, 400, tip - 15, kColorWhite, 0), 400 * (tip - 15));
  EXPECT_EQ(CountPixels(image, 0, base + 15, 400, 400, kColorWhite, 0), 400 * (400 - base - 15));
}

TEST(Render, MarkersAreDrawnWhereTheyProject) {
  const Model arm = MakeSpherical5Arm();
  Data data(arm);
  ComputeForwardKinematics(arm, VectorX::Zero(arm.nq()), &data);
  const Camera camera = SideCamera();
  RenderOptions o = Plain();
  o.model_marker_color = {30, 100, 200};
  o.measured_marker_color = {210, 40, 40};
  o.marker_size = 5.0;
  const std::vector<Vector3> model_markers = {{0.0, 0.3, 0.4}, {0.0, -0.3, 0.8}};
  const std::vector<Vector3> measured = {{0.0, 0.35, 0.45}, {0.0, -0.25, 0.75}};
  Image image;
  RenderModel(arm, data, model_markers, measured, camera, o, &image);
  for (std::size_t k = 0; k < 2; ++k) {
    const Eigen::Vector2d m = Project(camera, model_markers[k])->pixel;
    EXPECT_TRUE(Near(image.pixel(static_cast<int>(m.x()), static_cast<int>(m.y())),
                     o.model_marker_color, 40));
    const Eigen::Vector2d c = Project(camera, measured[k])->pixel;
    const int x = static_cast<int>(c.x()), y = static_cast<int>(c.y());
    EXPECT_GT(CountPixels(image, x - 2, y - 2, x + 3, y + 3, o.measured_marker_color, 60), 3);
  }
  EXPECT_THROW(RenderModel(arm, data, model_markers, {measured[0]}, camera, o, &image), Error);
  o.draw_marker_residuals = false;
  EXPECT_NO_THROW(RenderModel(arm, data, model_markers, {measured[0]}, camera, o, &image));
}

TEST(Render, RejectsDataOfAnotherModelAndBadOptions) {
  const Model arm = MakeSpherical5Arm();
  const Model chain = MakeSerialRevoluteChain(3);
  Data data(chain);
  ComputeForwardKinematics(chain, VectorX::Zero(chain.nq()), &data);
  Image image;
  EXPECT_THROW(RenderModel(arm, data, SideCamera(), Plain(), &image), Error);
  RenderOptions o = Plain();
  o.supersample = 0;
  EXPECT_THROW(RenderModel(chain, data, SideCamera(), o, &image), Error);
  Camera bad = SideCamera();
  bad.eye = bad.target;
  EXPECT_THROW(RenderModel(chain, data, bad, Plain(), &image), Error);
}

TEST(Render, HumanoidWithFramesGroundAndTextFillsTheFramedImage) {
  const Model humanoid = MakeHumanoid();
  Data data(humanoid);
  ComputeForwardKinematics(humanoid, VectorX::Zero(humanoid.nq()), &data);
  const Camera camera = FrameBox(LinkOriginsBox(data));
  RenderOptions o;
  o.draw_frames = true;
  o.text = "t = 0.00 s\nframe 0";
  Image image;
  RenderModel(humanoid, data, camera, o, &image);
  EXPECT_EQ(image.width, camera.width);
  const int drawn = camera.width * camera.height -
                    CountPixels(image, 0, 0, image.width, image.height, kColorWhite, 0);
  EXPECT_GT(drawn, 5000);
  // The frame axes of the links add pure-ish red, green and blue strokes.
  EXPECT_GT(CountPixels(image, 0, 0, image.width, image.height, {220, 50, 50}, 40), 20);
}

TEST(Render, SnapshotsShowFadedPosturesPathAndTargets) {
  const Model arm = MakeSpherical5Arm();
  std::vector<VectorX> q;
  for (int k = 0; k <= 40; ++k) {
    VectorX qk = VectorX::Zero(arm.nq());
    for (int j = 0; j < 5; ++j) qk(3 * j + 1) = 0.012 * k * (j + 1) / 3.0;
    q.push_back(qk);
  }
  const std::vector<Vector3> path = LinkOriginPath(arm, q, arm.num_links() - 1);
  ASSERT_EQ(path.size(), q.size());
  EXPECT_NEAR((path.front() - Vector3(0.0, 0.0, 1.0)).norm(), 0.0, 1e-12);
  const std::vector<Vector3> targets = {path[20], path.back()};
  const std::vector<VectorX> snapshots = {q[0], q[10], q[20], q[30], q[40]};
  FramingOptions framing;
  framing.view_direction = Vector3(0.0, -1.0, 0.15);
  const Camera camera = FrameBox(LinkOriginsBox(arm, q), framing);
  SnapshotOptions o;
  Image image;
  RenderMotionSnapshots(arm, snapshots, path, targets, camera, o, &image);
  EXPECT_EQ(image.width, camera.width);
  for (const Vector3& t : targets) {
    const Eigen::Vector2d p = Project(camera, t)->pixel;
    const int x = static_cast<int>(p.x()), y = static_cast<int>(p.y());
    EXPECT_GT(CountPixels(image, x - 2, y - 2, x + 3, y + 3, o.target_color, 50), 3);
  }
  // The first posture is faded: its middle is lighter than the last posture's middle.
  auto mid = [&](const VectorX& qk) {
    Data d(arm);
    ComputeForwardKinematics(arm, qk, &d);
    const Eigen::Vector2d a = Project(camera, d.pose[1].p)->pixel;
    const Eigen::Vector2d b = Project(camera, d.pose[2].p)->pixel;
    const Eigen::Vector2d m = 0.5 * (a + b);
    const Color c = image.pixel(static_cast<int>(m.x()), static_cast<int>(m.y()));
    return c.r + c.g + c.b;
  };
  EXPECT_GT(mid(snapshots.front()), mid(snapshots.back()) + 100);
  EXPECT_THROW(RenderMotionSnapshots(arm, {VectorX::Zero(2)}, path, targets, camera, o, &image),
               Error);
  EXPECT_THROW(LinkOriginPath(arm, q, arm.num_links()), Error);
}

}  // namespace

// Pixels of `image` in [x0, x1) x [y0, y1) that are not white.
int Inked(const Image& image, int x0, int y0, int x1, int y1) {
  return (x1 - x0) * (y1 - y0) - CountPixels(image, x0, y0, x1, y1, kColorWhite, 0);
}

TEST(Render, StillsWithMarkersHaveALegendOfTheSymbols) {
  const Model arm = MakeSpherical5Arm();
  Data data(arm);
  ComputeForwardKinematics(arm, VectorX::Zero(arm.nq()), &data);
  const Camera camera = SideCamera();
  const std::vector<Vector3> model_markers = {{0.0, 0.3, 0.4}};
  const std::vector<Vector3> measured = {{0.0, 0.35, 0.45}};
  RenderOptions o = Plain();
  Image with, without, none;
  RenderModel(arm, data, model_markers, measured, camera, o, &with);
  RenderModel(arm, data, camera, o, &none);  // no markers: no legend
  o.draw_legend = false;
  RenderModel(arm, data, model_markers, measured, camera, o, &without);
  // The legend sits at the bottom left, below the arm's base.
  const int x1 = 200, y0 = 330;
  EXPECT_EQ(Inked(without, 0, y0, x1, 400), 0);
  EXPECT_EQ(Inked(none, 0, y0, x1, 400), 0);
  EXPECT_GT(CountPixels(with, 0, y0, x1, 400, o.model_marker_color, 40), 10);
  EXPECT_GT(CountPixels(with, 0, y0, x1, 400, o.measured_marker_color, 60), 5);
  EXPECT_GT(Inked(with, 0, y0, x1, 400), 300);  // frame and the two words
}

TEST(Render, SnapshotsHaveAxesScaleTitleAndTimeLabels) {
  const Model arm = MakeSpherical5Arm();
  std::vector<VectorX> q;
  for (int k = 0; k <= 4; ++k) {
    VectorX qk = VectorX::Zero(arm.nq());
    for (int j = 0; j < 5; ++j) qk(3 * j + 1) = 0.1 * k * (j + 1) / 3.0;
    q.push_back(qk);
  }
  FramingOptions framing;
  framing.view_direction = Vector3(0.0, -1.0, 0.15);
  const Camera camera = FrameBox(LinkOriginsBox(arm, q), framing);
  const int w = camera.width, h = camera.height;
  SnapshotOptions bare;
  bare.render.draw_ground = false;
  bare.draw_axes = false;
  bare.draw_scale = false;
  SnapshotOptions full = bare;
  full.draw_axes = true;
  full.draw_scale = true;
  full.render.title = "Fig. 3: snapshots";
  full.times = {0.0, 0.25, 0.5, 0.75, 1.0};
  Image a, b;
  RenderMotionSnapshots(arm, q, {}, {}, camera, bare, &a);
  RenderMotionSnapshots(arm, q, {}, {}, camera, full, &b);
  // Title: the top rows.
  EXPECT_GT(Inked(b, 0, 0, w, 32), Inked(a, 0, 0, w, 32) + 100);
  // Scale bar with its length: the bottom right corner.
  EXPECT_GT(Inked(b, w - 260, h - 50, w, h), Inked(a, w - 260, h - 50, w, h) + 100);
  // World axes at the origin (the arm's base): red x and green y.
  EXPECT_GT(CountPixels(b, 0, 0, w, h, {220, 50, 50}, 40),
            CountPixels(a, 0, 0, w, h, {220, 50, 50}, 40) + 20);
  EXPECT_GT(CountPixels(b, 0, 0, w, h, {40, 160, 60}, 40), 0);
  // A time label above the last posture's highest point.
  Data d(arm);
  ComputeForwardKinematics(arm, q.back(), &d);
  Vector3 top = d.pose[0].p;
  for (int i = 1; i < arm.num_links(); ++i)
    if (d.pose[i].p.z() > top.z()) top = d.pose[i].p;
  const Eigen::Vector2d p = Project(camera, top)->pixel;
  const int x = static_cast<int>(p.x()), y = static_cast<int>(p.y());
  EXPECT_GT(Inked(b, x - 40, y - 30, x + 40, y - 8), Inked(a, x - 40, y - 30, x + 40, y - 8) + 30);
  full.times.pop_back();
  EXPECT_THROW(RenderMotionSnapshots(arm, q, {}, {}, camera, full, &b), Error);

  // Labels that would overlap are left out: five snapshots of one posture show only the first
  // time, so the picture is the same whatever the later times are.
  const std::vector<VectorX> still(5, q.back());
  full.times = {0.0, 0.25, 0.5, 0.75, 1.0};
  Image c, e;
  RenderMotionSnapshots(arm, still, {}, {}, camera, full, &c);
  full.times = {0.0, 9.0, 9.0, 9.0, 9.0};
  RenderMotionSnapshots(arm, still, {}, {}, camera, full, &e);
  EXPECT_EQ(c.rgb, e.rgb);
  // Postures far apart keep every label: more ink above the arm than with one label.
  full.times = {0.0, 0.25, 0.5, 0.75, 1.0};
  RenderMotionSnapshots(arm, q, {}, {}, camera, full, &c);
  full.times = {0.0, 0.0, 0.0, 0.0, 0.0};
  RenderMotionSnapshots(arm, q, {}, {}, camera, full, &e);
  EXPECT_NE(c.rgb, e.rgb);
}

}  // namespace motid
