// Faulty URDF documents: each throws motid::Error whose message names the file and the element
// (and the line, where the fault is found in the raw document).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model_test_util.h"
#include "motid/core/error.h"
#include "motid/model/urdf.h"
#include "urdf_test_util.h"

namespace motid {
namespace {

void ExpectMentions(const std::string& message, const std::vector<std::string>& parts) {
  ASSERT_FALSE(message.empty()) << "no error thrown";
  EXPECT_EQ(message.rfind("bad.urdf", 0), 0u) << "the file comes first: " << message;
  EXPECT_EQ(message.find("bad.urdf", 1), std::string::npos) << "the file once: " << message;
  for (const std::string& p : parts)
    EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' missing in: " << message;
}

std::string Robot(const std::string& body) {
  return "<robot name=\"r\">\n" + body + "\n</robot>\n";
}

std::string LinkWithInertia(const std::string& name, const std::string& mass,
                            const std::string& tensor) {
  return "<link name=\"" + name + "\"><inertial><mass value=\"" + mass + "\"/><inertia " + tensor +
         "/></inertial></link>";
}

TEST(UrdfErrors, MalformedXml) {
  ExpectMentions(testing::UrdfErrorOf("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n"),
                 {"bad.urdf:", "malformed XML"});
  ExpectMentions(testing::UrdfErrorOf("<model name=\"r\"><link name=\"a\"/></model>"),
                 {"bad.urdf", "no <robot> element"});
}

TEST(UrdfErrors, UnknownAndPlanarJointTypes) {
  const std::string links = "<link name=\"a\"/>\n<link name=\"b\"/>\n";
  ExpectMentions(
      testing::UrdfErrorOf(Robot(links + "<joint name=\"j1\" type=\"screw\"><parent link=\"a\"/>"
                                         "<child link=\"b\"/></joint>")),
      {"bad.urdf:4:", "joint 'j1'", "unknown joint type 'screw'"});
  ExpectMentions(
      testing::UrdfErrorOf(Robot(links + "<joint name=\"p\" type=\"planar\"><parent link=\"a\"/>"
                                         "<child link=\"b\"/></joint>")),
      {"bad.urdf:4:", "joint 'p'", "planar"});
  ExpectMentions(testing::UrdfErrorOf(Robot(links + "<joint name=\"t\"><parent link=\"a\"/>"
                                                    "<child link=\"b\"/></joint>")),
                 {"bad.urdf:4:", "joint 't'", "no type"});
}

TEST(UrdfErrors, MissingMesh) {
  const std::string xml = Robot(
      "<link name=\"body\"><visual><geometry><mesh filename=\"meshes/nowhere.stl\"/></geometry>"
      "</visual></link>");
  UrdfOptions options;
  options.base_directory = testing::DataDir().string();
  ExpectMentions(testing::UrdfErrorOf(xml, options),
                 {"bad.urdf:2:", "link 'body' visual", "nowhere.stl", "not found"});
  const std::string package = Robot(
      "<link name=\"body\"><collision><geometry><mesh filename=\"package://nopkg/x.dae\"/>"
      "</geometry></collision></link>");
  options.use_ros_package_path = false;
  options.package_paths = {"/tmp"};
  ExpectMentions(testing::UrdfErrorOf(package, options),
                 {"bad.urdf:2:", "link 'body' collision", "package://nopkg/x.dae", "/tmp"});
  // Not read, not checked.
  options.read_geometry = false;
  EXPECT_EQ(testing::UrdfErrorOf(xml, options), "");
  // A mesh file that exists but holds no mesh fails when meshes are loaded.
  testing::TempDir dir;
  testing::WriteText(dir.File("junk.stl"), "solid junk\nendsolid junk\n");
  options.read_geometry = true;
  options.load_meshes = true;
  options.base_directory = dir.path().string();
  ExpectMentions(testing::UrdfErrorOf(
                     Robot("<link name=\"body\"><visual><geometry><mesh filename=\"junk.stl\"/>"
                           "</geometry></visual></link>"),
                     options),
                 {"bad.urdf:2:", "link 'body' visual", "junk.stl"});
}

TEST(UrdfErrors, InvalidInertia) {
  const std::string zero_products = "ixy=\"0\" ixz=\"0\" iyz=\"0\"";
  // Negative principal moment.
  ExpectMentions(testing::UrdfErrorOf(Robot(LinkWithInertia(
                     "arm", "1", "ixx=\"-1\" iyy=\"1\" izz=\"1\" " + zero_products))),
                 {"bad.urdf:2:", "link 'arm'", "not positive definite"});
  // A zero moment is not positive definite either.
  ExpectMentions(testing::UrdfErrorOf(Robot(LinkWithInertia(
                     "rod", "1", "ixx=\"1\" iyy=\"1\" izz=\"0\" " + zero_products))),
                 {"link 'rod'", "not positive definite"});
  // Large products of inertia: an indefinite tensor with positive diagonal.
  ExpectMentions(testing::UrdfErrorOf(Robot(LinkWithInertia(
                     "skew", "1", "ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"2\" ixz=\"0\" iyz=\"0\""))),
                 {"link 'skew'", "not positive definite"});
  ExpectMentions(testing::UrdfErrorOf(Robot(LinkWithInertia(
                     "thin", "1", "ixx=\"1\" iyy=\"1\" izz=\"2.1\" " + zero_products))),
                 {"link 'thin'", "triangle inequality"});
  // A flat plate at the triangle-inequality boundary is accepted.
  EXPECT_EQ(testing::UrdfErrorOf(Robot(
                LinkWithInertia("plate", "1", "ixx=\"1\" iyy=\"1\" izz=\"2\" " + zero_products))),
            "");
  ExpectMentions(testing::UrdfErrorOf(Robot(LinkWithInertia(
                     "ghost", "0", "ixx=\"1\" iyy=\"1\" izz=\"1\" " + zero_products))),
                 {"link 'ghost'", "massless link with non-zero inertia"});
  ExpectMentions(testing::UrdfErrorOf(Robot(LinkWithInertia(
                     "neg", "-2", "ixx=\"1\" iyy=\"1\" izz=\"1\" " + zero_products))),
                 {"link 'neg'", "non-negative"});
  // urdfdom's own complaints (it would return a model without the inertial) become errors too.
  ExpectMentions(testing::UrdfErrorOf(Robot(LinkWithInertia(
                     "nan", "1", "ixx=\"abc\" iyy=\"1\" izz=\"1\" " + zero_products))),
                 {"bad.urdf", "Link [nan]"});
}

TEST(UrdfErrors, JointFaults) {
  const std::string links = "<link name=\"a\"/>\n<link name=\"b\"/>\n";
  ExpectMentions(
      testing::UrdfErrorOf(Robot(links + "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
                                         "<child link=\"b\"/></joint>")),
      {"bad.urdf", "[j]", "limits"});
  ExpectMentions(
      testing::UrdfErrorOf(Robot(links + "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
                                         "<child link=\"b\"/><limit lower=\"1\" upper=\"-1\" "
                                         "effort=\"1\" velocity=\"1\"/></joint>")),
      {"bad.urdf:4:", "joint 'j'", "lower limit"});
  ExpectMentions(testing::UrdfErrorOf(
                     Robot(links + "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
                                   "<child link=\"b\"/><axis xyz=\"0 0 0\"/></joint>")),
                 {"bad.urdf:4:", "joint 'j'", "axis"});
  ExpectMentions(
      testing::UrdfErrorOf(Robot(links + "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/>"
                                         "<child link=\"c\"/></joint>")),
      {"bad.urdf", "c"});
  // Every link needs a name.
  ExpectMentions(
      testing::UrdfErrorOf(Robot(links + "<joint name=\"j\" type=\"fixed\"><parent link=\"a\"/>"
                                         "<child link=\"b\"/></joint>\n<link/>")),
      {"bad.urdf:5:", "<link> without a name"});
}

TEST(UrdfErrors, FloatingBaseNeedsFixedWorldJoints) {
  UrdfOptions options;
  options.floating_base = true;
  ExpectMentions(
      testing::UrdfErrorOf(Robot("<link name=\"world\"/><link name=\"a\"/>\n"
                                 "<joint name=\"spin\" type=\"continuous\"><parent link=\"world\"/>"
                                 "<child link=\"a\"/></joint>"),
                           options),
      {"bad.urdf:3:", "joint 'spin'", "floating_base"});
}

// Three joints from the leg of urdf_test.cc, with one thing wrong at a time.
std::string Triple(const std::string& first_axis, const std::string& second_origin,
                   const std::string& middle_inertial, const std::string& marker) {
  return Robot(
      "<link name=\"p\"/>\n"
      "<joint name=\"a\" type=\"continuous\"><parent link=\"p\"/><child link=\"la\"/>"
      "<axis xyz=\"" +
      first_axis +
      "\"/></joint>\n"
      "<link name=\"la\">" +
      middle_inertial +
      "</link>\n"
      "<joint name=\"b\" type=\"continuous\">" +
      second_origin +
      "<parent link=\"la\"/><child link=\"lb\"/><axis xyz=\"0 1 0\"/></joint>\n"
      "<link name=\"lb\"/>\n"
      "<joint name=\"c\" type=\"continuous\"><parent link=\"lb\"/><child link=\"c\"/>"
      "<axis xyz=\"0 0 1\"/></joint>\n"
      "<link name=\"c\"/>\n"
      "<joint name=\"d\" type=\"prismatic\"><parent link=\"c\"/><child link=\"e\"/>"
      "<limit effort=\"1\" velocity=\"1\"/></joint>\n"
      "<link name=\"e\"/>\n" +
      marker);
}

TEST(UrdfErrors, SphericalConvention) {
  const std::string good_marker = "<motid_spherical name=\"ball\" joints=\"a b c\"/>";
  EXPECT_EQ(testing::UrdfErrorOf(Triple("1 0 0", "", "", good_marker)), "");
  ExpectMentions(testing::UrdfErrorOf(Triple("1 1 0", "", "", good_marker)),
                 {"bad.urdf:11:", "<motid_spherical> 'ball'", "orthogonal"});
  ExpectMentions(
      testing::UrdfErrorOf(Triple("1 0 0", "<origin xyz=\"0 0 0.1\"/>", "", good_marker)),
      {"<motid_spherical> 'ball'", "joint 'b'", "identity origin"});
  ExpectMentions(testing::UrdfErrorOf(
                     Triple("1 0 0", "",
                            "<inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" "
                            "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>",
                            good_marker)),
                 {"<motid_spherical> 'ball'", "intermediate link 'la'", "massless"});
  ExpectMentions(testing::UrdfErrorOf(
                     Triple("1 0 0", "", "", "<motid_spherical name=\"ball\" joints=\"a b zz\"/>")),
                 {"<motid_spherical> 'ball'", "joint 'zz' not found"});
  ExpectMentions(testing::UrdfErrorOf(
                     Triple("1 0 0", "", "", "<motid_spherical name=\"ball\" joints=\"a b\"/>")),
                 {"bad.urdf:11:", "<motid_spherical> 'ball'", "three joint names"});
  ExpectMentions(
      testing::UrdfErrorOf(Triple("1 0 0", "", "", "<motid_spherical joints=\"a b c\"/>")),
      {"bad.urdf:11:", "without a name"});
  ExpectMentions(testing::UrdfErrorOf(
                     Triple("1 0 0", "", "", "<motid_spherical name=\"ball\" joints=\"a c b\"/>")),
                 {"<motid_spherical> 'ball'", "must have the child of 'a'"});
  ExpectMentions(testing::UrdfErrorOf(
                     Triple("1 0 0", "", "", "<motid_spherical name=\"ball\" joints=\"b c d\"/>")),
                 {"<motid_spherical> 'ball'", "joint 'd'", "revolute or continuous"});
  ExpectMentions(
      testing::UrdfErrorOf(Triple(
          "1 0 0", "", "", good_marker + "<motid_spherical name=\"again\" joints=\"a b c\"/>")),
      {"<motid_spherical> 'again'", "used twice"});
  // The spherical joint's name must not clash with another joint.
  ExpectMentions(testing::UrdfErrorOf(
                     Triple("1 0 0", "", "", "<motid_spherical name=\"d\" joints=\"a b c\"/>")),
                 {"bad.urdf", "duplicate joint name 'd'"});
}

TEST(UrdfErrors, MissingFile) {
  try {
    ReadUrdf("/nonexistent/robot.urdf");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

}  // namespace
}  // namespace motid
