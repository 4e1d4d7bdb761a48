// Reading URDF: the sample arm against a model built by hand, joint types and limits, the tree
// order, world-rooted and floating-base files, the spherical-joint convention, and link geometry
// with mesh lookup (relative, file://, package:// through options and ROS_PACKAGE_PATH).
#include <atomic>
#include <cstdlib>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "model_test_util.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/model/mass_properties.h"
#include "motid/model/urdf.h"
#include "motid/spatial/so3.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

using testing::DataDir;
using testing::ExpectSameModel;
using testing::TempDir;

const double kInf = std::numeric_limits<double>::infinity();

std::string Arm6Path() { return (DataDir() / "models/arm6.urdf").string(); }

Matrix3 Rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Vector3::UnitZ()) * Eigen::AngleAxisd(p, Vector3::UnitY()) *
          Eigen::AngleAxisd(r, Vector3::UnitX()))
      .toRotationMatrix();
}

Transform At(double x, double y, double z, const Matrix3& R = Matrix3::Identity()) {
  return Transform(R, Vector3(x, y, z));
}

// The URDF inertial (frame origin c, rotation R, tensor I in that frame) in the link frame.
SpatialInertia Inertial(double m, const Vector3& c, const Matrix3& R, const Matrix3& I) {
  return SpatialInertia(m, c, R * I * R.transpose());
}

Matrix3 Tensor(double ixx, double ixy, double ixz, double iyy, double iyz, double izz) {
  Matrix3 I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return I;
}

// data/models/arm6.urdf written out with ModelBuilder.
Model HandBuiltArm6() {
  ModelBuilder b("arm6");
  const Matrix3 E = Matrix3::Identity();
  const Vector3 Y = Vector3::UnitY(), Z = Vector3::UnitZ();
  auto revolute = [&](const char* link, int parent, const Vector3& axis, const Transform& origin,
                      const SpatialInertia& I, const char* joint, JointLimits limits) {
    const int i = b.AddLink(link, parent, RevoluteJoint{axis}, origin, I, joint);
    b.SetLimits(i, limits);
    return i;
  };
  int p = b.AddLink("base_link", -1, FixedJoint{}, Transform(),
                    Inertial(4, Vector3(0, 0, 0.03), E, Tensor(0.00693, 0, 0, 0.00693, 0, 0.0072)),
                    "root_joint");
  p = revolute("link1", p, Z, At(0, 0, 0.1),
               Inertial(3, Vector3(0, 0, 0.08), E, Tensor(0.012, 0, 0, 0.012, 0, 0.006)), "joint1",
               {-2.9671, 2.9671, 2, 150});
  p = revolute(
      "link2", p, Y, At(0, 0, 0.15),
      Inertial(5, Vector3(0, 0, 0.2), Rpy(0.1, 0, 0), Tensor(0.07, 0.0005, 0, 0.07, 0, 0.008)),
      "joint2", {-2, 2, 2, 150});
  p = revolute("link3", p, Y, At(0, 0, 0.4),
               Inertial(3.5, Vector3(0.01, 0, 0.15), Rpy(0, std::numbers::pi / 2, 0),
                        Tensor(0.004, 0, 0, 0.03, 0, 0.03)),
               "joint3", {-2.5, 2.5, 2.5, 100});
  p = revolute("link4", p, Z, At(0, 0, 0.35),
               Inertial(1.5, Vector3(0, 0, 0.05), E, Tensor(0.003, 0, -0.0002, 0.003, 0, 0.002)),
               "joint4", {-3, 3, 3.5, 30});
  p = revolute(
      "link5", p, Y, At(0, 0, 0.1),
      Inertial(1, Vector3(0, 0, 0.04), Rpy(0.2, -0.3, 0.4), Tensor(0.0015, 0, 0, 0.0012, 0, 0.001)),
      "joint5", {-2.1, 2.1, 3.5, 30});
  p = revolute("link6", p, Z, At(0, 0, 0.08),
               Inertial(0.4, Vector3(0, 0, 0.02), E, Tensor(0.0003, 0, 0, 0.0003, 0, 0.0004)),
               "joint6", {-kInf, kInf, 5, 20});
  b.AddLink("tool0", p, FixedJoint{}, At(0, 0, 0.05, Rpy(0, 0, std::numbers::pi / 2)),
            SpatialInertia(), "tool_joint");
  return b.Finalize();
}

TEST(ReadUrdf, Arm6MatchesHandBuiltModel) {
  const Model read = ReadUrdf(Arm6Path());
  const Model hand = HandBuiltArm6();
  ExpectSameModel(read, hand, {.tol = 1e-15});
  EXPECT_EQ(read.nv(), 6);
  // The inertial frame of link3 is pitched by pi/2: its long x axis lies along the link's z.
  EXPECT_LT(
      (read.link(3).inertia.inertia_com() - Vector3(0.03, 0.03, 0.004).asDiagonal().toDenseMatrix())
          .norm(),
      1e-15);
  // The same torques at random states (also checks the inertia conversion as a whole).
  Data dr(read), dh(hand);
  for (int seed = 0; seed < 5; ++seed) {
    const testing::State s = testing::RandomState(read, seed);
    const VectorX tr = ComputeInverseDynamics(read, s.q, s.qd, s.qdd, &dr);
    const VectorX th = ComputeInverseDynamics(hand, s.q, s.qd, s.qdd, &dh);
    EXPECT_LT((tr - th).norm(), 1e-12);
  }
}

TEST(ReadUrdf, Arm6Geometry) {
  UrdfOptions options;
  options.load_meshes = true;
  const UrdfModel um = ReadUrdfModel(Arm6Path(), options);
  ASSERT_EQ(um.visuals.size(), 5u);
  ASSERT_EQ(um.collisions.size(), 1u);
  const LinkGeometry& base = um.visuals[0];
  EXPECT_EQ(base.link, 0);
  EXPECT_EQ(base.name, "base_shell");
  EXPECT_EQ(base.material, "grey");
  ASSERT_TRUE(base.color.has_value());
  EXPECT_LT((*base.color - Eigen::Vector4d(0.6, 0.6, 0.6, 1)).norm(), 1e-7);
  const auto& mesh = std::get<MeshGeometry>(base.geometry);
  EXPECT_EQ(mesh.filename, "meshes/arm6_base.stl");
  EXPECT_TRUE(std::filesystem::path(mesh.path).is_absolute());
  EXPECT_TRUE(std::filesystem::equivalent(mesh.path, DataDir() / "models/meshes/arm6_base.stl"));
  ASSERT_NE(mesh.mesh, nullptr);
  EXPECT_EQ(mesh.mesh->triangles.size(), 48u);
  EXPECT_GT(ComputeMassProperties(*mesh.mesh, 1.0).volume, 0.0);

  const LinkGeometry& cylinder = um.visuals[1];
  EXPECT_EQ(cylinder.link, 1);
  EXPECT_LT((cylinder.origin.p - Vector3(0, 0, 0.075)).norm(), 1e-15);
  EXPECT_EQ(std::get<CylinderGeometry>(cylinder.geometry).radius, 0.05);
  EXPECT_EQ(std::get<CylinderGeometry>(cylinder.geometry).length, 0.15);
  EXPECT_EQ(std::get<BoxGeometry>(um.visuals[2].geometry).size, Vector3(0.08, 0.08, 0.4));
  EXPECT_EQ(um.visuals[2].material, "orange");
  EXPECT_LT((*um.visuals[3].color - Eigen::Vector4d(1, 0.5, 0.1, 1)).norm(), 1e-7);
  EXPECT_EQ(std::get<SphereGeometry>(um.visuals[4].geometry).radius, 0.045);
  EXPECT_EQ(um.visuals[4].link, 4);
  EXPECT_EQ(um.collisions[0].link, 0);
  EXPECT_FALSE(um.collisions[0].color.has_value());

  // Without geometry nothing is read (or looked up).
  options.read_geometry = false;
  const UrdfModel bare = ReadUrdfModel(Arm6Path(), options);
  EXPECT_TRUE(bare.visuals.empty());
  EXPECT_TRUE(bare.collisions.empty());
}

// Links come depth-first with children in the document order of their joints (urdfdom itself
// keeps joints sorted by name).
TEST(ReadUrdf, DepthFirstInDocumentOrder) {
  const std::string xml = R"(<robot name="tree">
    <link name="root"/> <link name="b"/> <link name="a"/> <link name="b1"/> <link name="a1"/>
    <link name="b2"/>
    <joint name="z_to_b" type="continuous"><parent link="root"/><child link="b"/></joint>
    <joint name="y_to_a" type="continuous"><parent link="root"/><child link="a"/></joint>
    <joint name="m_to_b2" type="fixed"><parent link="b"/><child link="b2"/></joint>
    <joint name="c_to_a1" type="continuous"><parent link="a"/><child link="a1"/></joint>
    <joint name="k_to_b1" type="continuous"><parent link="b"/><child link="b1"/></joint>
  </robot>)";
  const Model m = ParseUrdf(xml, "tree.urdf");
  std::vector<std::string> names;
  for (const Link& l : m.links()) names.push_back(l.name);
  EXPECT_EQ(names, (std::vector<std::string>{"root", "b", "b2", "b1", "a", "a1"}));
  for (int i = 1; i < m.num_links(); ++i) EXPECT_LT(m.parent(i), i);
  EXPECT_EQ(m.link(1).joint_name, "z_to_b");
  // A continuous joint without <axis> turns about x, without any limit.
  EXPECT_EQ(std::get<RevoluteJoint>(m.link(1).joint).axis, Vector3::UnitX());
  EXPECT_EQ(m.link(1).limits.lower, -kInf);
  EXPECT_EQ(m.link(1).limits.velocity, kInf);
  // Links without <inertial> are massless.
  EXPECT_EQ(m.link(0).inertia.mass(), 0.0);
  EXPECT_TRUE(m.link(0).inertia.inertia_origin().isZero(0.0));
}

const char* kPrismaticAndFloating = R"(<robot name="pf">
  <link name="base"><inertial><mass value="2"/>
    <inertia ixx="0.1" iyy="0.2" izz="0.25" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="slider"><inertial><origin xyz="0.1 0 0"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="object"><inertial><mass value="0.5"/>
    <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="massless"><inertial><mass value="0"/>
    <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="slide" type="prismatic">
    <origin xyz="0 0 0.5" rpy="0 0 0.5"/><parent link="base"/><child link="slider"/>
    <axis xyz="0 0 2"/><limit lower="-0.1" upper="0.3" effort="500" velocity="0.5"/></joint>
  <joint name="free" type="floating">
    <origin xyz="1 2 3"/><parent link="slider"/><child link="object"/></joint>
  <joint name="weld" type="fixed"><parent link="object"/><child link="massless"/></joint>
</robot>)";

TEST(ReadUrdf, PrismaticFloatingFixed) {
  const Model m = ParseUrdf(kPrismaticAndFloating, "pf.urdf");
  ASSERT_EQ(m.num_links(), 4);
  EXPECT_EQ(m.nv(), 7);
  EXPECT_TRUE(std::holds_alternative<FixedJoint>(m.link(0).joint));
  EXPECT_EQ(m.link(0).joint_name, "root_joint");
  const auto& slide = std::get<PrismaticJoint>(m.link(1).joint);
  EXPECT_EQ(slide.axis, Vector3::UnitZ());  // normalised
  EXPECT_LT((m.link(1).placement.R - Rpy(0, 0, 0.5)).norm(), 1e-15);
  EXPECT_EQ(m.link(1).limits.lower, -0.1);
  EXPECT_EQ(m.link(1).limits.upper, 0.3);
  EXPECT_EQ(m.link(1).limits.effort, 500);
  EXPECT_EQ(m.link(1).limits.velocity, 0.5);
  EXPECT_TRUE(std::holds_alternative<FreeJoint>(m.link(2).joint));
  EXPECT_EQ(m.link(2).placement.p, Vector3(1, 2, 3));
  EXPECT_EQ(m.link(2).limits.lower, -kInf);
  EXPECT_TRUE(std::holds_alternative<FixedJoint>(m.link(3).joint));
  EXPECT_EQ(m.link(3).inertia.mass(), 0.0);
}

TEST(ReadUrdf, FloatingBaseOnRequest) {
  UrdfOptions options;
  options.floating_base = true;
  const Model m = ParseUrdf(kPrismaticAndFloating, "pf.urdf", options);
  EXPECT_TRUE(std::holds_alternative<FreeJoint>(m.link(0).joint));
  EXPECT_EQ(m.nv(), 13);
  options.root_joint_name = "base_free";
  EXPECT_EQ(ParseUrdf(kPrismaticAndFloating, "pf.urdf", options).link(0).joint_name, "base_free");
  // The default root joint name gives way to a URDF joint of that name.
  const std::string xml = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="root_joint" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)";
  const Model r = ParseUrdf(xml, "r.urdf");
  EXPECT_EQ(r.link(0).joint_name, "root_joint_1");
  EXPECT_EQ(r.link(1).joint_name, "root_joint");
}

const char* kWorldRooted = R"(<robot name="w">
  <link name="world"/>
  <link name="pelvis"><inertial><mass value="10"/>
    <inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="table"/>
  <joint name="pelvis_free" type="floating"><origin xyz="0 0 1"/>
    <parent link="world"/><child link="pelvis"/></joint>
  <joint name="table_fix" type="fixed"><origin xyz="2 0 0" rpy="0 0 1"/>
    <parent link="world"/><child link="table"/></joint>
</robot>)";

TEST(ReadUrdf, WorldRootIsDropped) {
  const Model m = ParseUrdf(kWorldRooted, "w.urdf");
  ASSERT_EQ(m.num_links(), 2);
  EXPECT_EQ(m.link(0).name, "pelvis");
  EXPECT_EQ(m.link(0).parent, -1);
  EXPECT_EQ(m.link(0).joint_name, "pelvis_free");
  EXPECT_TRUE(std::holds_alternative<FreeJoint>(m.link(0).joint));
  EXPECT_EQ(m.link(0).placement.p, Vector3(0, 0, 1));
  EXPECT_EQ(m.link(1).parent, -1);
  EXPECT_TRUE(std::holds_alternative<FixedJoint>(m.link(1).joint));
  EXPECT_LT((m.link(1).placement.R - Rpy(0, 0, 1)).norm(), 1e-15);
  // floating_base frees the fixed joint from the world, keeping its origin.
  UrdfOptions options;
  options.floating_base = true;
  const Model f = ParseUrdf(kWorldRooted, "w.urdf", options);
  EXPECT_TRUE(std::holds_alternative<FreeJoint>(f.link(1).joint));
  EXPECT_EQ(f.link(1).placement.p, Vector3(2, 0, 0));
  EXPECT_EQ(f.nv(), 12);
}

// A ball hip as three joints (x, y, z through one point) with the motid marker.
std::string HipUrdf(bool marker, const char* axes[3] = nullptr) {
  const char* default_axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
  if (axes == nullptr) axes = default_axes;
  std::string xml = R"(<robot name="leg">
  <link name="pelvis"><inertial><mass value="8"/>
    <inertia ixx="0.1" iyy="0.08" izz="0.06" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hip_a" type="continuous"><origin xyz="0 -0.1 -0.05" rpy="0.1 0.2 0.3"/>
    <parent link="pelvis"/><child link="hip_a_link"/><axis xyz=")" +
                    std::string(axes[0]) + R"("/></joint>
  <link name="hip_a_link"/>
  <joint name="hip_b" type="revolute"><parent link="hip_a_link"/><child link="hip_b_link"/>
    <axis xyz=")" + std::string(axes[1]) +
                    R"("/><limit lower="-1" upper="1" effort="100" velocity="5"/></joint>
  <link name="hip_b_link"><inertial><mass value="0"/>
    <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="hip_c" type="continuous"><parent link="hip_b_link"/><child link="thigh"/>
    <axis xyz=")" + std::string(axes[2]) +
                    R"("/></joint>
  <link name="thigh"><inertial><origin xyz="0 0 -0.2"/><mass value="7"/>
    <inertia ixx="0.1" iyy="0.1" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="knee" type="revolute"><origin xyz="0 0 -0.4"/><parent link="thigh"/>
    <child link="shin"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="2.5" effort="200" velocity="8"/></joint>
  <link name="shin"><inertial><origin xyz="0 0 -0.2"/><mass value="3.5"/>
    <inertia ixx="0.05" iyy="0.05" izz="0.006" ixy="0" ixz="0" iyz="0"/></inertial></link>
)";
  if (marker) xml += R"(  <motid_spherical name="hip" joints="hip_a hip_b hip_c"/>)";
  return xml + "\n</robot>\n";
}

TEST(ReadUrdf, SphericalTripleCollapses) {
  const Model s = ParseUrdf(HipUrdf(true), "leg.urdf");
  ASSERT_EQ(s.num_links(), 3);
  EXPECT_EQ(s.nv(), 4);
  const Link& thigh = s.link(1);
  EXPECT_EQ(thigh.name, "thigh");
  EXPECT_EQ(thigh.joint_name, "hip");
  EXPECT_EQ(thigh.parent, 0);
  EXPECT_TRUE(std::holds_alternative<SphericalJoint>(thigh.joint));
  EXPECT_LT((thigh.placement.R - Rpy(0.1, 0.2, 0.3)).norm(), 1e-15);
  EXPECT_EQ(thigh.placement.p, Vector3(0, -0.1, -0.05));
  EXPECT_EQ(thigh.limits.lower, -kInf);  // the triple's limits do not carry over
  EXPECT_EQ(s.link(2).name, "shin");
  EXPECT_EQ(s.link(2).parent, 1);

  // Without the marker: three revolute joints; the same poses when the rotations agree.
  const Model r = ParseUrdf(HipUrdf(false), "leg.urdf");
  ASSERT_EQ(r.num_links(), 5);
  EXPECT_EQ(r.nv(), 4);
  Data ds(s), dr(r);
  for (int seed = 0; seed < 5; ++seed) {
    const testing::State st = testing::RandomState(s, seed);
    // exp([q x]) = Rx(a) Ry(b) Rz(c)
    const Vector3 abc = ExpSO3(st.q.head<3>()).eulerAngles(0, 1, 2);
    VectorX qr(4);
    qr << abc, st.q[3];
    ComputeForwardKinematics(s, st.q, &ds);
    ComputeForwardKinematics(r, qr, &dr);
    for (const char* name : {"thigh", "shin"}) {
      const Transform& a = ds.pose[s.FindLink(name)];
      const Transform& b = dr.pose[r.FindLink(name)];
      EXPECT_LT((a.R - b.R).norm(), 1e-12) << name;
      EXPECT_LT((a.p - b.p).norm(), 1e-12) << name;
    }
  }
}

// Any mutually orthogonal axes qualify, in any order and sign.
TEST(ReadUrdf, SphericalTripleWithOtherAxes) {
  const char* axes[3] = {"0 0 -1", "1 0 0", "0 2 0"};
  const Model s = ParseUrdf(HipUrdf(true, axes), "leg.urdf");
  EXPECT_TRUE(std::holds_alternative<SphericalJoint>(s.link(1).joint));
}

const char* kPackageMesh = R"(<robot name="pkg">
  <link name="a"><visual><geometry>
    <mesh filename="package://models/meshes/arm6_base.stl" scale="0.001 0.001 0.001"/>
  </geometry></visual></link>
</robot>)";

TEST(ReadUrdf, PackageMeshes) {
  UrdfOptions options;
  options.use_ros_package_path = false;
  options.package_paths = {"/nonexistent", DataDir().string()};
  const std::filesystem::path expected = DataDir() / "models/meshes/arm6_base.stl";
  UrdfModel um = ParseUrdfModel(kPackageMesh, "pkg.urdf", options);
  ASSERT_EQ(um.visuals.size(), 1u);
  const auto& mesh = std::get<MeshGeometry>(um.visuals[0].geometry);
  EXPECT_EQ(mesh.filename, "package://models/meshes/arm6_base.stl");
  EXPECT_TRUE(std::filesystem::equivalent(mesh.path, expected));
  EXPECT_EQ(mesh.scale, Vector3::Constant(0.001));
  // A search folder that is the package itself.
  options.package_paths = {(DataDir() / "models").string()};
  um = ParseUrdfModel(kPackageMesh, "pkg.urdf", options);
  EXPECT_TRUE(
      std::filesystem::equivalent(std::get<MeshGeometry>(um.visuals[0].geometry).path, expected));
  // Through ROS_PACKAGE_PATH.
  options.package_paths.clear();
  EXPECT_THROW(ParseUrdfModel(kPackageMesh, "pkg.urdf", options), Error);
  const char* saved = std::getenv("ROS_PACKAGE_PATH");
  const std::string previous = saved == nullptr ? "" : saved;
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent::" + DataDir().string()).c_str(), 1);
  options.use_ros_package_path = true;
  um = ParseUrdfModel(kPackageMesh, "pkg.urdf", options);
  EXPECT_TRUE(
      std::filesystem::equivalent(std::get<MeshGeometry>(um.visuals[0].geometry).path, expected));
  options.load_meshes = true;
  um = ParseUrdfModel(kPackageMesh, "pkg.urdf", options);
  const auto& loaded = std::get<MeshGeometry>(um.visuals[0].geometry);
  ASSERT_NE(loaded.mesh, nullptr);
  double max_coordinate = 0.0;
  for (const Vector3& v : loaded.mesh->vertices)
    max_coordinate = std::max(max_coordinate, v.norm());
  EXPECT_LT(max_coordinate, 1e-4);  // scaled by 0.001
  if (saved == nullptr)
    ::unsetenv("ROS_PACKAGE_PATH");
  else
    ::setenv("ROS_PACKAGE_PATH", previous.c_str(), 1);
}

TEST(ReadUrdf, RelativeAndFileMeshes) {
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "parts");
  testing::WriteObj(testing::MakeBoxMesh(Vector3(0.1, 0.1, 0.1)), dir.File("parts/box.obj"));
  const std::string xml = R"(<robot name="rel">
    <link name="a"><visual><geometry><mesh filename="parts/box.obj"/></geometry></visual>
      <collision><geometry><mesh filename="file://)" +
                          dir.File("parts/box.obj") + R"("/></geometry></collision></link>
  </robot>)";
  // From a file: relative to its folder.
  testing::WriteText(dir.File("rel.urdf"), xml);
  UrdfModel um = ReadUrdfModel(dir.File("rel.urdf"));
  const std::string expected = dir.File("parts/box.obj");
  EXPECT_TRUE(
      std::filesystem::equivalent(std::get<MeshGeometry>(um.visuals[0].geometry).path, expected));
  EXPECT_TRUE(std::filesystem::equivalent(std::get<MeshGeometry>(um.collisions[0].geometry).path,
                                          expected));
  // From a string: relative to base_directory.
  UrdfOptions options;
  options.base_directory = dir.path().string();
  um = ParseUrdfModel(xml, "rel.urdf", options);
  EXPECT_TRUE(
      std::filesystem::equivalent(std::get<MeshGeometry>(um.visuals[0].geometry).path, expected));
  EXPECT_THROW(ParseUrdfModel(xml, "rel.urdf"), Error);  // not in the current folder
}

// urdfdom reports through a process-wide handler; concurrent reads must not mix their messages.
TEST(ReadUrdf, ConcurrentReads) {
  const Model expected = ReadUrdf(Arm6Path());
  const std::string bad = R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint></robot>)";
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 20; ++k) {
        if (t % 2 == 0) {
          if (ReadUrdf(Arm6Path()).nv() != expected.nv()) ++failures;
        } else {
          try {
            ParseUrdf(bad, "bad.urdf");
            ++failures;
          } catch (const Error& e) {
            if (std::string(e.what()).find("[j]") == std::string::npos) ++failures;
          }
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(failures.load(), 0);
}

}  // namespace
}  // namespace motid
