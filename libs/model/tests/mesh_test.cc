// Loading meshes through assimp: STL (binary and ASCII), OBJ and COLLADA written by the test,
// scaling, node transforms and units, and the sample mesh under data/.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "model_test_util.h"
#include "motid/core/error.h"
#include "motid/model/mass_properties.h"
#include "motid/model/mesh.h"

namespace motid {
namespace {

using testing::MakeBoxMesh;
using testing::TempDir;

// Single-precision files: positions agree to float rounding.
constexpr double kFloatTol = 1e-6;

void ExpectSameSolid(const TriangleMesh& loaded, const TriangleMesh& expected, double tol) {
  ASSERT_TRUE(IsClosedMesh(loaded));
  EXPECT_GT(testing::SixSignedVolume(loaded), 0.0) << "triangles must face outward";
  const MassProperties a = ComputeMassProperties(loaded, 1000.0);
  const MassProperties b = ComputeMassProperties(expected, 1000.0);
  EXPECT_NEAR(a.volume, b.volume, tol * b.volume);
  EXPECT_LT((a.com - b.com).norm(), tol);
  EXPECT_LT((a.inertia_com - b.inertia_com).norm(), tol * b.inertia_com.norm());
}

TEST(LoadMesh, BinaryAndAsciiStl) {
  TempDir dir;
  const TriangleMesh box = MakeBoxMesh(Vector3(0.1, 0.2, 0.3), Vector3(0.05, -0.1, 0.4));
  testing::WriteBinaryStl(box, dir.File("box.stl"));
  testing::WriteAsciiStl(box, dir.File("box_ascii.stl"));
  for (const char* name : {"box.stl", "box_ascii.stl"}) {
    const TriangleMesh m = LoadMesh(dir.File(name));
    EXPECT_EQ(m.triangles.size(), 12u) << name;
    EXPECT_EQ(m.vertices.size(), 8u) << name << ": identical vertices are merged";
    ExpectSameSolid(m, box, kFloatTol);
  }
}

TEST(LoadMesh, ObjWithQuadsIsTriangulated) {
  TempDir dir;
  const TriangleMesh box = MakeBoxMesh(Vector3(1.0, 2.0, 0.5));
  testing::WriteObj(box, dir.File("box.obj"), /*quads=*/true);
  const TriangleMesh m = LoadMesh(dir.File("box.obj"));
  EXPECT_EQ(m.triangles.size(), 12u);
  ExpectSameSolid(m, box, kFloatTol);
}

// A COLLADA file in millimetres whose mesh sits under a translated node: both apply, and the
// declared Z-up axis does not rotate the data.
TEST(LoadMesh, ColladaUnitsAndNodeTransform) {
  TempDir dir;
  const TriangleMesh cylinder = testing::MakeCylinderMesh(20.0, 100.0, 32);  // mm
  testing::WriteDae(cylinder, dir.File("part.dae"), /*meter=*/0.001, Vector3(10.0, 0.0, 50.0));
  const TriangleMesh m = LoadMesh(dir.File("part.dae"));
  TriangleMesh expected = cylinder;
  for (Vector3& v : expected.vertices) v = 0.001 * (v + Vector3(10.0, 0.0, 50.0));
  ExpectSameSolid(m, expected, kFloatTol);
  const MassProperties mp = ComputeMassProperties(m, 1000.0);
  EXPECT_NEAR(mp.com.x(), 0.01, 1e-7);
  EXPECT_NEAR(mp.com.z(), 0.05, 1e-7);
}

TEST(LoadMesh, ScaleAndMirror) {
  TempDir dir;
  const TriangleMesh box = MakeBoxMesh(Vector3(0.1, 0.2, 0.3), Vector3(0.1, 0.1, 0.1));
  testing::WriteObj(box, dir.File("box.obj"));
  const Vector3 scale(2.0, 1.0, -0.5);  // mirrors z
  const TriangleMesh m = LoadMesh(dir.File("box.obj"), scale);
  TriangleMesh expected = MakeBoxMesh(Vector3(0.2, 0.2, 0.15), Vector3(0.2, 0.1, -0.05));
  ExpectSameSolid(m, expected, kFloatTol);
}

TEST(LoadMesh, SampleMesh) {
  const TriangleMesh m = LoadMesh((testing::DataDir() / "models/meshes/arm6_base.stl").string());
  EXPECT_EQ(m.triangles.size(), 48u);
  EXPECT_EQ(m.vertices.size(), 26u);
  ASSERT_TRUE(IsClosedMesh(m));
  // A 12-sided prism of circumradius 0.06 m and height 0.05 m.
  const double volume = 0.5 * 12 * 0.06 * 0.06 * std::sin(2 * std::numbers::pi / 12) * 0.05;
  EXPECT_NEAR(ComputeMassProperties(m, 1.0).volume, volume, 1e-6 * volume);
}

TEST(LoadMesh, Errors) {
  TempDir dir;
  try {
    LoadMesh(dir.File("missing.stl"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.stl"), std::string::npos) << e.what();
  }
  testing::WriteText(dir.File("garbage.obj"), "this is not a mesh\n");
  EXPECT_THROW(LoadMesh(dir.File("garbage.obj")), Error);
  testing::WriteText(dir.File("empty.stl"), "solid empty\nendsolid empty\n");
  EXPECT_THROW(LoadMesh(dir.File("empty.stl")), Error);
  testing::WriteObj(MakeBoxMesh(Vector3::Ones()), dir.File("box.obj"));
  EXPECT_THROW(LoadMesh(dir.File("box.obj"), Vector3(1, 0, 1)), Error);
}

}  // namespace
}  // namespace motid
