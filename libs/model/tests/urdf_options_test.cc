// URDF files as they arrive from elsewhere: package:// meshes found the way ROS finds packages,
// missing meshes, zero-inertia links, files that are not URDF, and trees that are not trees.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model_test_util.h"
#include "motid/core/error.h"
#include "motid/model/urdf.h"
#include "urdf_test_util.h"

#include "motid/testing/shared_data.h"

namespace motid {
namespace {

namespace fs = std::filesystem;

std::string ReadErrorOf(const std::string& path) {
  try {
    ReadUrdfModel(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void ExpectHas(const std::string& text, const std::vector<std::string>& parts) {
  ASSERT_FALSE(text.empty()) << "no error thrown";
  for (const std::string& p : parts)
    EXPECT_NE(text.find(p), std::string::npos) << "'" << p << "' missing in: " << text;
}

// A fresh folder removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("motid_urdf_options_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

// Sets an environment variable for the scope, restoring it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) saved_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (saved_)
      ::setenv(name_, saved_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> saved_;
};

void Touch(const fs::path& p, const std::string& text = "solid x\nendsolid x\n") {
  fs::create_directories(p.parent_path());
  testing::WriteText(p.string(), text);
}

std::string MeshRobot(const std::string& uri) {
  return "<robot name=\"r\">\n<link name=\"base\">\n<visual><geometry><mesh filename=\"" + uri +
         "\"/></geometry></visual>\n<collision><geometry><mesh filename=\"" + uri +
         "\"/></geometry></collision>\n</link>\n</robot>\n";
}

TEST(UrdfOptions, PackageUrisAreFoundAsRosFindsPackages) {
  TempDir tmp;
  // A catkin-style workspace: the package sits two levels down, its folder named otherwise than
  // the package (as a git checkout may be), found by its package.xml.
  const fs::path ws = tmp.path / "ws";
  Touch(ws / "src" / "robots" / "desc_checkout" / "package.xml",
        "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name>my_robot_description</name>\n"
        "</package>\n");
  Touch(ws / "src" / "robots" / "desc_checkout" / "meshes" / "base.stl");
  // Another package with its own package.xml is not entered.
  Touch(ws / "src" / "other" / "package.xml", "<package><name>other</name></package>");
  const std::string xml = MeshRobot("package://my_robot_description/meshes/base.stl");
  const fs::path expected = ws / "src" / "robots" / "desc_checkout" / "meshes" / "base.stl";

  UrdfOptions options;
  options.use_ros_package_path = false;
  options.package_paths = {(tmp.path / "nowhere").string(), ws.string()};
  UrdfModel m = ParseUrdfModel(xml, "r.urdf", options);
  ASSERT_EQ(m.visuals.size(), 1u);
  EXPECT_EQ(std::get<MeshGeometry>(m.visuals[0].geometry).path, expected.lexically_normal());
  EXPECT_TRUE(m.warnings.empty());

  // The same through each environment variable, with no option given.
  options.package_paths.clear();
  options.use_ros_package_path = true;
  for (const char* variable : {"MOTID_PACKAGE_PATH", "ROS_PACKAGE_PATH"}) {
    SCOPED_TRACE(variable);
    const ScopedEnv set(variable, (tmp.path / "nowhere").string() + ":" + ws.string());
    m = ParseUrdfModel(xml, "r.urdf", options);
    EXPECT_EQ(std::get<MeshGeometry>(m.collisions[0].geometry).path, expected.lexically_normal());
  }
  // An install prefix (ROS 2): <prefix>/share/<package>.
  const fs::path prefix = tmp.path / "install";
  Touch(prefix / "share" / "my_robot_description" / "meshes" / "base.stl");
  {
    const ScopedEnv set("AMENT_PREFIX_PATH", prefix.string());
    m = ParseUrdfModel(xml, "r.urdf", options);
    EXPECT_EQ(
        std::get<MeshGeometry>(m.visuals[0].geometry).path,
        (prefix / "share" / "my_robot_description" / "meshes" / "base.stl").lexically_normal());
  }
  // Not found: the message names the package, the folders searched and the variables.
  options.use_ros_package_path = false;
  options.package_paths = {(tmp.path / "nowhere").string()};
  ExpectHas(testing::UrdfErrorOf(MeshRobot("package://absent_pkg/m.stl"), options),
            {"bad.urdf:2:", "link 'base' visual", "package 'absent_pkg' not found", "nowhere",
             "MOTID_PACKAGE_PATH"});
  // The package is found but the file is not in it.
  options.package_paths = {ws.string()};
  ExpectHas(
      testing::UrdfErrorOf(MeshRobot("package://my_robot_description/meshes/none.stl"), options),
      {"meshes/none.stl", "not found", "desc_checkout"});
}

TEST(UrdfOptions, MissingMeshesCanBeSkippedWithAWarning) {
  const std::string xml = MeshRobot("package://absent_pkg/m.stl");
  UrdfOptions options;
  options.use_ros_package_path = false;
  options.missing_meshes = UrdfMissingMesh::kSkipWithWarning;
  const UrdfModel m = ParseUrdfModel(xml, "r.urdf", options);
  EXPECT_TRUE(m.visuals.empty());
  EXPECT_TRUE(m.collisions.empty());
  ASSERT_EQ(m.warnings.size(), 2u);
  ExpectHas(m.warnings[0], {"r.urdf:2:", "link 'base' visual", "absent_pkg", "skipped"});
  ExpectHas(m.warnings[1], {"collision", "skipped"});
  EXPECT_EQ(m.model.num_links(), 1);
}

std::string PointMassRobot() {
  return "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"tip\"><inertial><mass "
         "value=\"0.2\"/>"
         "<origin xyz=\"0 0 0.042\" rpy=\"0 0 -1.57\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" "
         "iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>\n<joint name=\"j\" type=\"revolute\">"
         "<parent link=\"a\"/><child link=\"tip\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" "
         "upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n</robot>\n";
}

TEST(UrdfOptions, ZeroInertiaIsRejectedOrReadAsAPointMass) {
  ExpectHas(testing::UrdfErrorOf(PointMassRobot()),
            {"bad.urdf:3:", "link 'tip'", "mass 0.2 kg", "all-zero inertia", "point_mass",
             "accept_zero"});
  UrdfOptions options;
  options.zero_inertia = UrdfZeroInertia::kPointMass;
  options.point_mass_inertia = 2e-9;
  UrdfModel m = ParseUrdfModel(PointMassRobot(), "r.urdf", options);
  const SpatialInertia& point = m.model.link(1).inertia;
  EXPECT_DOUBLE_EQ(point.mass(), 0.2);
  EXPECT_TRUE(point.com().isApprox(Vector3(0, 0, 0.042)));
  // (inertia_com() subtracts m c c^T from the stored tensor about the link origin: absolute error)
  EXPECT_LT((point.inertia_com() - Matrix3::Identity() * 2e-9).norm(), 1e-18);
  ASSERT_EQ(m.warnings.size(), 1u);
  ExpectHas(m.warnings[0], {"r.urdf:3:", "link 'tip'", "point mass", "2e-09"});

  options.zero_inertia = UrdfZeroInertia::kAcceptZero;
  m = ParseUrdfModel(PointMassRobot(), "r.urdf", options);
  EXPECT_DOUBLE_EQ(m.model.link(1).inertia.mass(), 0.2);
  EXPECT_TRUE(m.model.link(1).inertia.inertia_com().isZero(0.0));
  ASSERT_EQ(m.warnings.size(), 1u);

  options.zero_inertia = UrdfZeroInertia::kPointMass;
  options.point_mass_inertia = 0.0;
  ExpectHas(testing::UrdfErrorOf(PointMassRobot(), options), {"point_mass_inertia", "positive"});
}

TEST(UrdfOptions, Tx40LoadsWithAndWithoutItsMeshes) {
  MOTID_SHARED_FILE_OR_SKIP(tx40, "data/ident/staubli_tx40_figaroh/tx40_mdh_modified.urdf");
  UrdfOptions options;
  options.use_ros_package_path = false;
  // As published: package:// meshes that are not shipped and a zero-inertia last link.
  ExpectHas(ReadErrorOf(tx40.string()), {"tx40_mdh_modified.urdf", "staubli_tx40_description"});
  options.missing_meshes = UrdfMissingMesh::kSkipWithWarning;
  options.zero_inertia = UrdfZeroInertia::kPointMass;
  UrdfModel m = ReadUrdfModel(tx40.string(), options);
  EXPECT_EQ(m.model.nv(), 6);
  EXPECT_TRUE(m.visuals.empty());
  EXPECT_EQ(m.warnings.size(), 7u + 7u + 1u);  // 7 visuals, 7 collisions, link_6's inertia

  // With a package tree holding the meshes every mesh resolves.
  TempDir tmp;
  const fs::path package = tmp.path / "share" / "staubli_tx40_description";
  for (const char* name : {"base_link", "link_1", "link_2", "link_3", "link_4", "link_5", "link_6"})
    Touch(package / "meshes" / (std::string(name) + ".stl"));
  options.missing_meshes = UrdfMissingMesh::kReject;
  options.package_paths = {(tmp.path / "share").string()};
  m = ReadUrdfModel(tx40.string(), options);
  EXPECT_EQ(m.visuals.size(), 7u);
  EXPECT_EQ(m.collisions.size(), 7u);
  EXPECT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(std::get<MeshGeometry>(m.visuals[0].geometry).path,
            (package / "meshes" / "base_link.stl").lexically_normal());
}

TEST(UrdfOptions, TreesThatAreNotTreesAreNamedAsSuch) {
  const std::string links = "<link name=\"r\"/>\n<link name=\"a\"/>\n<link name=\"b\"/>\n";
  auto joint = [](const std::string& n, const std::string& p, const std::string& c) {
    return "<joint name=\"" + n + "\" type=\"fixed\"><parent link=\"" + p + "\"/><child link=\"" +
           c + "\"/></joint>\n";
  };
  ExpectHas(testing::UrdfErrorOf("<robot name=\"x\">\n" + links + joint("ja", "a", "b") +
                                 joint("jb", "b", "a") + "</robot>"),
            {"bad.urdf:6:", "joint 'jb'", "'jb', 'ja'", "form a cycle"});
  const std::string two_parents = "<robot name=\"x\">\n" + links + joint("ja", "r", "a") +
                                  joint("jb", "r", "b") + joint("jc", "a", "b") + "</robot>";
  ExpectHas(testing::UrdfErrorOf(two_parents),
            {"bad.urdf:7:", "joint 'jc'", "link 'b' is already the child of joint 'jb'", "line 6"});
  ExpectHas(
      testing::UrdfErrorOf("<robot name=\"x\">\n<link name=\"a\"/>\n<link name=\"a\"/>\n</robot>"),
      {"bad.urdf:3:", "link 'a' is defined twice", "line 2"});
  EXPECT_EQ(testing::UrdfErrorOf(two_parents).find("duplicate"), std::string::npos);
}

TEST(UrdfOptions, FoldersEmptyAndBinaryFilesAreNamedAsSuch) {
  TempDir tmp;
  ExpectHas(ReadErrorOf(tmp.path.string()), {tmp.path.string(), "is a folder"});
  Touch(tmp.path / "empty.urdf", "\n  \n");
  ExpectHas(ReadErrorOf((tmp.path / "empty.urdf").string()), {"empty.urdf", "document is empty"});
  Touch(tmp.path / "mesh.urdf", std::string("solid\0\x01\x02", 8));
  ExpectHas(ReadErrorOf((tmp.path / "mesh.urdf").string()),
            {"mesh.urdf", "not a text file", "byte 5"});
  ExpectHas(testing::UrdfErrorOf(""), {"bad.urdf", "document is empty"});
  // A UTF-8 sequence cut off at the end made TinyXML read past the buffer (found by fuzzing).
  ExpectHas(testing::UrdfErrorOf("<robot name=\"r\"><link name=\"a\"/><child link=\"\xe7<l\xe7"),
            {"bad.urdf", "not UTF-8 text", "byte 45"});
  ExpectHas(testing::UrdfErrorOf("<robot name=\"caf\xe9\"><link name=\"a\"/></robot>"),
            {"not UTF-8 text (byte 16)"});
  EXPECT_EQ(ParseUrdf("<robot name=\"caf\xc3\xa9\"><link name=\"\xe2\x82\xac\"/></robot>", "u.urdf")
                .link(0)
                .name,
            "\xe2\x82\xac");
  EXPECT_EQ(testing::UrdfErrorOf("").find(":0:0"), std::string::npos);
}

TEST(UrdfOptions, UrdfPathsAreRecognisedInAnyCase) {
  TempDir tmp;
  EXPECT_TRUE(IsUrdfPath("MODEL.URDF"));
  EXPECT_TRUE(IsUrdfPath("dir/arm.Urdf"));
  EXPECT_FALSE(IsUrdfPath("serial6"));
  EXPECT_FALSE(IsUrdfPath("arm.urdf.txt"));
  Touch(tmp.path / "model.xml",
        "<?xml version=\"1.0\"?>\n<!-- a <sdf> mention in a comment -->\n<robot name=\"r\">"
        "<link name=\"a\"/></robot>\n");
  Touch(tmp.path / "MODEL.XML", "<robot name=\"r\"/>");
  Touch(tmp.path / "world.xml", "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n");
  Touch(tmp.path / "robots.xml", "<robots/>");
  EXPECT_TRUE(IsUrdfPath((tmp.path / "model.xml").string()));
  EXPECT_TRUE(IsUrdfPath((tmp.path / "MODEL.XML").string()));
  EXPECT_FALSE(IsUrdfPath((tmp.path / "world.xml").string()));
  EXPECT_FALSE(IsUrdfPath((tmp.path / "robots.xml").string()));
  EXPECT_FALSE(IsUrdfPath((tmp.path / "absent.xml").string()));
  EXPECT_EQ(ReadUrdf((tmp.path / "model.xml").string()).num_links(), 1);
}

}  // namespace
}  // namespace motid
