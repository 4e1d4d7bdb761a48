// Writing URDF: read -> write -> read gives the same model (names, joint types, axes, placements,
// inertias, limits) and the same inverse dynamics, for the sample arm and for the built-in and
// random trees with every joint type; atomic files; geometry and materials; what cannot be written.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "model_test_util.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"
#include "motid/spatial/so3.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

using testing::DataDir;
using testing::ExpectSameModel;
using testing::TempDir;

const double kInf = std::numeric_limits<double>::infinity();

Model RoundTrip(const Model& model) { return ParseUrdf(UrdfString(model), model.name() + ".urdf"); }

// URDF carries no gravity: compare dynamics under the original model's. Links of `urdf` are
// matched to those of `a` by name, since reading orders them depth-first.
void ExpectSameDynamics(const Model& a, const Model& urdf) {
  const Model b = urdf.WithGravity(a.gravity());
  Data da(a), db(b);
  for (int seed = 0; seed < 5; ++seed) {
    const testing::State s = testing::RandomState(a, 100 + seed);
    const VectorX ta = ComputeInverseDynamics(a, s.q, s.qd, s.qdd, &da);
    const VectorX tb = ComputeInverseDynamics(b, testing::MapCoordinates(a, b, s.q),
                                              testing::MapCoordinates(a, b, s.qd),
                                              testing::MapCoordinates(a, b, s.qdd), &db);
    EXPECT_LT((testing::MapCoordinates(a, b, ta) - tb).lpNorm<Eigen::Infinity>(), 1e-10)
        << a.name() << " seed " << seed;
  }
}

// Whether the links of `m` are in the depth-first order that reading produces (children in
// index order).
bool IsDepthFirst(const Model& m) {
  std::vector<int> order, stack;
  for (int i = m.num_links() - 1; i >= 0; --i)
    if (m.parent(i) < 0) stack.push_back(i);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    order.push_back(i);
    const std::vector<int>& c = m.children(i);
    stack.insert(stack.end(), c.rbegin(), c.rend());
  }
  for (int i = 0; i < m.num_links(); ++i)
    if (order[i] != i) return false;
  return true;
}

// A single fixed root at the identity is written as the URDF root, without its joint name.
bool ImplicitRoot(const Model& m) {
  int roots = 0;
  for (const Link& l : m.links()) roots += l.parent < 0 ? 1 : 0;
  return roots == 1 && std::holds_alternative<FixedJoint>(m.link(0).joint) &&
         m.link(0).placement.R == Matrix3::Identity() && m.link(0).placement.p.isZero(0.0);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteUrdf, Arm6RoundTrip) {
  const Model arm = ReadUrdf((DataDir() / "models/arm6.urdf").string());
  const Model back = RoundTrip(arm);
  ExpectSameModel(arm, back);
  ExpectSameDynamics(arm, back);
  // Writing is deterministic and reading the output again changes nothing.
  EXPECT_EQ(UrdfString(arm), UrdfString(arm));
  ExpectSameModel(back, RoundTrip(back));
}

TEST(WriteUrdf, BuiltInAndRandomTreesRoundTrip) {
  std::vector<Model> models = {MakeSerialRevoluteChain(7, 3), MakeSerialRevoluteChain(4),
                               MakeSpherical5Arm(), MakeHumanoid()};
  for (int seed = 1; seed <= 12; ++seed) {
    models.push_back(MakeRandomTree(10, seed, {.free_base = seed % 2 == 0, .allow_fixed = true}));
  }
  int branched = 0;
  for (const Model& m : models) {
    SCOPED_TRACE(m.name());
    const Model back = RoundTrip(m);
    const bool depth_first = IsDepthFirst(m);
    branched += depth_first ? 0 : 1;
    ExpectSameModel(m, back, {.root_joint_name = !ImplicitRoot(m), .same_order = depth_first});
    ExpectSameDynamics(m, back);
    // Once read, the order is depth-first and further round trips keep it exactly.
    EXPECT_TRUE(IsDepthFirst(back));
    ExpectSameModel(back, RoundTrip(back));
  }
  EXPECT_GE(branched, 3) << "the random trees should exercise reordering";
}

// Placements whose rpy angles are ill-conditioned still come back to rounding.
TEST(WriteUrdf, RotationsNearGimbalLock) {
  const double h = std::numbers::pi / 2;
  const std::vector<Matrix3> rotations = {
      Eigen::AngleAxisd(h, Vector3::UnitY()).toRotationMatrix(),
      Eigen::AngleAxisd(-h, Vector3::UnitY()).toRotationMatrix(),
      Eigen::AngleAxisd(h - 1e-9, Vector3::UnitY()).toRotationMatrix(),
      Eigen::AngleAxisd(h + 1e-6, Vector3::UnitY()).toRotationMatrix(),
      (Eigen::AngleAxisd(0.7, Vector3::UnitZ()) * Eigen::AngleAxisd(h, Vector3::UnitY()) *
       Eigen::AngleAxisd(-0.4, Vector3::UnitX()))
          .toRotationMatrix(),
      Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()).toRotationMatrix(),
      Eigen::AngleAxisd(std::numbers::pi, Vector3(1, 1, 0).normalized()).toRotationMatrix(),
      ExpSO3(Vector3(2.0, -1.0, 0.5)),
  };
  ModelBuilder b("gimbal");
  int parent = -1;
  for (size_t k = 0; k < rotations.size(); ++k) {
    const std::string index = std::to_string(k);
    parent =
        b.AddLink(std::string("l").append(index), parent, RevoluteJoint{Vector3(0.3, -0.2, 0.9)},
                  Transform(rotations[k], Vector3(0.1, 0.0, -0.2)),
                  SpatialInertia(1.0, Vector3(0.01, 0.02, 0.03),
                                 rotations[k] * Vector3(0.01, 0.02, 0.025).asDiagonal() *
                                     rotations[k].transpose()),
                  std::string("j").append(index));
  }
  const Model m = b.Finalize();
  ExpectSameModel(m, RoundTrip(m));
}

TEST(WriteUrdf, Limits) {
  ModelBuilder b("limits");
  const SpatialInertia I(1.0, Vector3::Zero(), Matrix3::Identity() * 0.01);
  b.AddLink("free_rate", -1, RevoluteJoint{}, Transform(), I, "continuous_rated");
  b.SetLimits(0, {-kInf, kInf, 2.0, kInf});
  b.AddLink("half", 0, RevoluteJoint{}, Transform(), I, "half_limited");
  b.SetLimits(1, {-1.0, kInf, kInf, 3.0});
  b.AddLink("slider", 1, PrismaticJoint{}, Transform(), I, "unlimited_slider");
  b.AddLink("spin", 2, RevoluteJoint{}, Transform(), I, "unlimited_spin");
  const Model m = b.Finalize();
  const std::string urdf = UrdfString(m);
  EXPECT_NE(urdf.find("name=\"continuous_rated\" type=\"continuous\""), std::string::npos);
  EXPECT_NE(urdf.find("name=\"half_limited\" type=\"revolute\""), std::string::npos);
  EXPECT_NE(urdf.find("1.7976931348623157e+308"), std::string::npos);
  const Model back = RoundTrip(m);
  ExpectSameModel(m, back);
  EXPECT_EQ(back.link(0).limits.velocity, 2.0);
  EXPECT_EQ(back.link(1).limits.upper, kInf);
  EXPECT_EQ(back.link(2).limits.lower, -kInf);
}

// Generated names for the spherical expansion avoid names already in use.
TEST(WriteUrdf, SphericalNamesAvoidClashes) {
  ModelBuilder b("clash");
  const SpatialInertia I(1.0, Vector3(0, 0, 0.1), Matrix3::Identity() * 0.01);
  b.AddLink("base", -1, FixedJoint{}, Transform(), I, "fix");
  b.AddLink("ball", 0, SphericalJoint{}, Transform(Matrix3::Identity(), Vector3(0, 0, 0.3)), I,
            "s");
  b.AddLink("s_x_link", 1, RevoluteJoint{}, Transform(), I, "s_x");
  b.AddLink("s_y_link_1", 2, SphericalJoint{}, Transform(), I, "s_y");
  const Model m = b.Finalize();
  const std::string urdf = UrdfString(m);
  EXPECT_NE(urdf.find("<motid_spherical name=\"s\" joints=\"s_x_1 s_y_1 s_z\"/>"),
            std::string::npos)
      << urdf;
  const Model back = RoundTrip(m);
  ExpectSameModel(m, back, {.root_joint_name = false});
  ExpectSameDynamics(m, back);
}

TEST(WriteUrdf, AtomicFile) {
  TempDir dir;
  const std::string path = dir.File("arm.urdf");
  const Model first = MakeSerialRevoluteChain(3);
  WriteUrdf(first, path);
  EXPECT_EQ(ReadText(path), UrdfString(first));
  const Model second = MakeHumanoid();
  WriteUrdf(second, path);  // replaces the file
  EXPECT_EQ(ReadText(path), UrdfString(second));
  ExpectSameModel(second, ReadUrdf(path));
  // No temporary file stays behind.
  const auto entries = std::distance(std::filesystem::directory_iterator(dir.path()),
                                     std::filesystem::directory_iterator());
  EXPECT_EQ(entries, 1);
  const std::string bad = dir.File("no/such/folder/arm.urdf");
  try {
    WriteUrdf(first, bad);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST(WriteUrdf, WhatUrdfCannotHold) {
  const SpatialInertia I(1.0, Vector3::Zero(), Matrix3::Identity() * 0.01);
  ModelBuilder w("w");
  w.AddLink("world", -1, FixedJoint{}, Transform(), I);
  EXPECT_THROW(UrdfString(w.Finalize()), Error);
  ModelBuilder g("g");
  g.AddLink("ghost", -1, RevoluteJoint{}, Transform(),
            SpatialInertia::FromStandard(0.0, Vector3::Zero(), Matrix3::Identity() * 0.01));
  const Model ghost = g.Finalize();
  try {
    WriteUrdf(ghost, "/tmp/ghost.urdf");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/ghost.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("link 'ghost'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/ghost.urdf"));
  // A spherical joint whose name holds a line break (read from a URDF marker's name) cannot
  // be listed in the marker's blank-separated joints attribute (found by fuzzing).
  ModelBuilder s("s");
  s.AddLink("base", -1, FixedJoint{}, Transform(), I);
  s.AddLink("b", 0, SphericalJoint{}, Transform(), I, "ball\nx");
  try {
    UrdfString(s.Finalize());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("spherical joint 'ball"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("blanks"), std::string::npos) << e.what();
  }
}

void ExpectSameGeometry(const std::vector<LinkGeometry>& a, const std::vector<LinkGeometry>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    SCOPED_TRACE("geometry " + std::to_string(k));
    EXPECT_EQ(a[k].link, b[k].link);
    EXPECT_EQ(a[k].name, b[k].name);
    EXPECT_LT((a[k].origin.R - b[k].origin.R).norm(), 1e-12);
    EXPECT_LT((a[k].origin.p - b[k].origin.p).norm(), 1e-12);
    ASSERT_EQ(a[k].geometry.index(), b[k].geometry.index());
    if (const auto* box = std::get_if<BoxGeometry>(&a[k].geometry)) {
      EXPECT_EQ(box->size, std::get<BoxGeometry>(b[k].geometry).size);
    } else if (const auto* c = std::get_if<CylinderGeometry>(&a[k].geometry)) {
      EXPECT_EQ(c->radius, std::get<CylinderGeometry>(b[k].geometry).radius);
      EXPECT_EQ(c->length, std::get<CylinderGeometry>(b[k].geometry).length);
    } else if (const auto* s = std::get_if<SphereGeometry>(&a[k].geometry)) {
      EXPECT_EQ(s->radius, std::get<SphereGeometry>(b[k].geometry).radius);
    } else {
      const auto& ma = std::get<MeshGeometry>(a[k].geometry);
      const auto& mb = std::get<MeshGeometry>(b[k].geometry);
      EXPECT_TRUE(std::filesystem::equivalent(ma.path, mb.path));
      EXPECT_EQ(ma.scale, mb.scale);
    }
    ASSERT_EQ(a[k].color.has_value(), b[k].color.has_value());
    if (a[k].color) {
      EXPECT_LT((*a[k].color - *b[k].color).norm(), 1e-7);
    }
  }
}

TEST(WriteUrdf, GeometryRoundTrip) {
  UrdfModel um = ReadUrdfModel((DataDir() / "models/arm6.urdf").string());
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "out");
  const std::string path = dir.File("out/arm6.urdf");
  WriteUrdf(um, path);
  // The mesh is referred to relative to the new file's folder.
  const std::string text = ReadText(path);
  EXPECT_NE(text.find("filename=\"../"), std::string::npos) << text;
  const UrdfModel back = ReadUrdfModel(path);
  ExpectSameModel(um.model, back.model);
  ExpectSameGeometry(um.visuals, back.visuals);
  ExpectSameGeometry(um.collisions, back.collisions);
  // Without a destination the absolute path is written.
  const std::string& mesh_path = std::get<MeshGeometry>(um.visuals[0].geometry).path;
  EXPECT_NE(UrdfString(um).find("filename=\"" + mesh_path + "\""), std::string::npos);

  // One material name with two colours: the second is renamed, both colours survive.
  um.visuals[1].material = "paint";
  um.visuals[1].color = Eigen::Vector4d(1, 0, 0, 1);
  um.visuals[2].material = "paint";
  um.visuals[2].color = Eigen::Vector4d(0, 0, 1, 1);
  const UrdfModel painted = ParseUrdfModel(UrdfString(um), "painted.urdf");
  ExpectSameGeometry(um.visuals, painted.visuals);
  EXPECT_EQ(painted.visuals[1].material, "paint");
  EXPECT_EQ(painted.visuals[2].material, "paint_1");
}

TEST(WriteUrdf, PackageUrisAreKept) {
  const std::string xml = R"(<robot name="pkg">
    <link name="a"><visual><origin xyz="0 0 1" rpy="0 0.5 0"/><geometry>
      <mesh filename="package://models/meshes/arm6_base.stl" scale="2 2 2"/>
    </geometry></visual></link>
  </robot>)";
  UrdfOptions options;
  options.use_ros_package_path = false;
  options.package_paths = {DataDir().string()};
  const UrdfModel um = ParseUrdfModel(xml, "pkg.urdf", options);
  const std::string text = UrdfString(um);
  EXPECT_NE(text.find("filename=\"package://models/meshes/arm6_base.stl\" scale=\"2 2 2\""),
            std::string::npos)
      << text;
  ExpectSameGeometry(um.visuals, ParseUrdfModel(text, "pkg2.urdf", options).visuals);
}

TEST(WriteUrdf, GeometryOnMissingLinkIsRejected) {
  UrdfModel um;
  um.model = MakeSerialRevoluteChain(2);
  LinkGeometry g;
  g.link = 5;
  g.geometry = SphereGeometry{0.1};
  um.visuals.push_back(g);
  EXPECT_THROW(UrdfString(um), Error);
}

}  // namespace
}  // namespace motid
