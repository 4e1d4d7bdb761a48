// Mass properties of closed meshes against closed forms: boxes (exact) and finely tessellated
// cylinders (converging at the rate of the polygon's area error).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "model_test_util.h"
#include "motid/core/error.h"
#include "motid/model/mass_properties.h"
#include "motid/spatial/so3.h"

namespace motid {
namespace {

using testing::MakeBoxMesh;
using testing::MakeCylinderMesh;

Matrix3 BoxInertia(double m, const Vector3& s) {
  return Vector3(m * (s.y() * s.y() + s.z() * s.z()) / 12.0,
                 m * (s.x() * s.x() + s.z() * s.z()) / 12.0,
                 m * (s.x() * s.x() + s.y() * s.y()) / 12.0)
      .asDiagonal();
}

TriangleMesh Transformed(const TriangleMesh& mesh, const Matrix3& R, const Vector3& p) {
  TriangleMesh out = mesh;
  for (Vector3& v : out.vertices) v = R * v + p;
  return out;
}

TEST(MassProperties, BoxMatchesClosedForm) {
  const Vector3 size(0.3, 0.5, 0.7);
  const double density = 2700.0;
  const MassProperties mp = ComputeMassProperties(MakeBoxMesh(size), density);
  const double volume = size.prod();
  EXPECT_NEAR(mp.volume, volume, 1e-15);
  EXPECT_NEAR(mp.mass, density * volume, 1e-11);
  EXPECT_LT(mp.com.norm(), 1e-15);
  EXPECT_LT((mp.inertia_com - BoxInertia(density * volume, size)).norm(), 1e-12);
}

// Moving the solid moves its centre of mass and rotates its inertia: Ic' = R Ic R^T.
TEST(MassProperties, RotatedAndTranslatedBox) {
  const Vector3 size(0.2, 0.1, 0.4);
  const Matrix3 R = ExpSO3(Vector3(0.3, -1.1, 0.7));
  const Vector3 p(1.5, -2.0, 0.25);
  const MassProperties mp =
      ComputeMassProperties(Transformed(MakeBoxMesh(size), R, p), /*density=*/1000.0);
  const double m = 1000.0 * size.prod();
  EXPECT_NEAR(mp.mass, m, 1e-12);
  EXPECT_LT((mp.com - p).norm(), 1e-14);
  EXPECT_LT((mp.inertia_com - R * BoxInertia(m, size) * R.transpose()).norm(), 1e-13);
  const SpatialInertia I = mp.ToSpatialInertia();
  EXPECT_NEAR(I.mass(), m, 1e-12);
  EXPECT_LT((I.com() - p).norm(), 1e-14);
}

// Inward-facing triangles give the same solid.
TEST(MassProperties, IndependentOfOrientation) {
  TriangleMesh mesh = MakeBoxMesh(Vector3(0.4, 0.3, 0.2), Vector3(0.1, 0.2, 0.3));
  const MassProperties outward = ComputeMassProperties(mesh, 500.0);
  for (Eigen::Vector3i& t : mesh.triangles) std::swap(t[1], t[2]);
  const MassProperties inward = ComputeMassProperties(mesh, 500.0);
  EXPECT_NEAR(inward.volume, outward.volume, 1e-15);
  EXPECT_LT((inward.com - outward.com).norm(), 1e-15);
  EXPECT_LT((inward.inertia_com - outward.inertia_com).norm(), 1e-14);
}

TEST(MassProperties, CylinderConvergesToClosedForm) {
  const double r = 0.05, L = 0.3, density = 7850.0;
  const double m = density * std::numbers::pi * r * r * L;
  const Matrix3 exact =
      Vector3(m * (3 * r * r + L * L) / 12.0, m * (3 * r * r + L * L) / 12.0, m * r * r / 2.0)
          .asDiagonal();
  double previous_error = 0.0;
  for (const int n : {90, 720}) {
    const TriangleMesh mesh = MakeCylinderMesh(r, L, n);
    ASSERT_TRUE(IsClosedMesh(mesh));
    const MassProperties mp = ComputeMassProperties(mesh, density);
    // The inscribed polygon's area is exact: n/2 r^2 sin(2 pi / n).
    const double polygon_volume = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n) * L;
    EXPECT_NEAR(mp.volume, polygon_volume, 1e-15);
    EXPECT_LT(mp.com.norm(), 1e-15);
    const double error = (mp.inertia_com - exact).norm() / exact.norm();
    // Second-order convergence in the angular step (2 pi / n)^2.
    EXPECT_LT(error, 2.0 * std::pow(2 * std::numbers::pi / n, 2));
    if (n == 720) {
      EXPECT_LT(error, 5e-5);
      EXPECT_GT(previous_error / error, 50.0);
    }
    previous_error = error;
  }
}

TEST(MassProperties, ClosedMeshCheck) {
  TriangleMesh box = MakeBoxMesh(Vector3::Ones());
  EXPECT_TRUE(IsClosedMesh(box));
  // A triangle soup (every triangle with its own vertices, as in STL) is judged by positions.
  TriangleMesh soup;
  for (const Eigen::Vector3i& t : box.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int c = 0; c < 3; ++c) soup.vertices.push_back(box.vertices[t[c]]);
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  EXPECT_TRUE(IsClosedMesh(soup));
  TriangleMesh open = box;
  open.triangles.pop_back();
  EXPECT_FALSE(IsClosedMesh(open));
  TriangleMesh flipped = box;  // one triangle facing the wrong way
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  EXPECT_FALSE(IsClosedMesh(flipped));
  TriangleMesh bad_index = box;
  bad_index.triangles[0][0] = 99;
  EXPECT_FALSE(IsClosedMesh(bad_index));
  EXPECT_FALSE(IsClosedMesh(TriangleMesh()));
}

TEST(MassProperties, RejectsBadInput) {
  const TriangleMesh box = MakeBoxMesh(Vector3::Ones());
  EXPECT_THROW(ComputeMassProperties(box, 0.0), Error);
  EXPECT_THROW(ComputeMassProperties(box, -1.0), Error);
  EXPECT_THROW(ComputeMassProperties(box, std::nan("")), Error);
  TriangleMesh open = box;
  open.triangles.pop_back();
  try {
    ComputeMassProperties(open, 1000.0);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a closed"), std::string::npos) << e.what();
  }
  // A closed but flat surface (a box of zero height) encloses nothing.
  EXPECT_THROW(ComputeMassProperties(MakeBoxMesh(Vector3(1, 1, 0)), 1000.0), Error);
}

}  // namespace
}  // namespace motid
