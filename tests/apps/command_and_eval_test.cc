// App tests of The command itself (help, version, subcommands, config files) and `motid eval`.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "app_runner.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/trc.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

TEST_F(AppTest, HelpListsSubcommandsAndExitsZero) {
  const RunResult r = Run({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("eval"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  const RunResult sub = Run({"eval", "--help"});
  EXPECT_EQ(sub.exit_code, 0) << sub.err;
  EXPECT_NE(sub.out.find("--model"), std::string::npos) << sub.out;
  EXPECT_NE(sub.out.find("--out"), std::string::npos) << sub.out;
}

TEST_F(AppTest, VersionPrintsProjectVersion) {
  const RunResult r = Run({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("motid ") + MOTID_PROJECT_VERSION + "\n");
}

TEST_F(AppTest, MissingOrUnknownSubcommandIsBadInput) {
  ExpectBadInput(Run({}), {"subcommand"});
  ExpectBadInput(Run({"frobnicate"}), {"frobnicate"});
}

TEST_F(AppTest, EvalSpherical5PrintsSixLinksAndTorques) {
  const RunResult r = Run({"eval", "--model", "spherical5", "--q", Join(SampleState(15, 0.3, 0.0)),
                           "--qd", Join(SampleState(15, 1.0, 1.0))});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountLinesStartingWith(r.out, "link "), 6) << r.out;
  for (const char* name : {"link1", "link2", "link3", "link4", "link5", "tip"})
    EXPECT_NE(r.out.find("link " + std::string(name) + " "), std::string::npos) << name;
  for (const char* row :
       {"position", "rotation vector", "linear velocity", "angular velocity", "linear acceleration",
        "angular acceleration", "link force f_i", "joint force"})
    EXPECT_EQ(CountLinesStartingWith(r.out, "  " + std::string(row)), 6) << row;
  EXPECT_NE(r.out.find("joint torques tau"), std::string::npos) << r.out;
  EXPECT_EQ(CountLinesStartingWith(r.out, "  joint"), 6 + 5) << r.out;  // joint force + tau rows
  EXPECT_NE(r.err.find("spherical5"), std::string::npos) << "progress goes to stderr";
}

TEST_F(AppTest, WrongVectorSizeStatesExpectedSize) {
  ExpectBadInput(Run({"eval", "--model", "spherical5", "--q", "0.1,0.2"}),
                 {"--q", "expected 15", "got 2"});
  ExpectBadInput(Run({"eval", "--model", "serial7", "--qdd", "1,2,3,4,5,6,7,8"}),
                 {"--qdd", "expected 7", "got 8"});
}

TEST_F(AppTest, UnknownOptionIsBadInput) {
  ExpectBadInput(Run({"eval", "--model", "spherical5", "--frobnicate", "3"}), {"--frobnicate"});
}

TEST_F(AppTest, BadNumberIsBadInput) {
  ExpectBadInput(Run({"eval", "--model", "serial3", "--qd", "0.1,abc,0.3"}), {"--qd", "'abc'"});
  ExpectBadInput(Run({"eval", "--model", "serial3", "--q", "0.1,,0.3"}), {"--q", "item 2"});
  ExpectBadInput(Run({"eval", "--model", "serial3", "--q", "inf,0,0"}), {"--q", "finite"});
}

TEST_F(AppTest, UnknownModelOrFormatIsBadInput) {
  ExpectBadInput(Run({"eval", "--model", "octopus"}), {"--model", "octopus", "spherical5"});
  ExpectBadInput(Run({"eval", "--model", "serialx"}), {"--model", "serialx"});
  ExpectBadInput(Run({"eval", "--model", "random:5"}), {"--model", "random:N:SEED"});
  ExpectBadInput(Run({"eval"}), {"--model"});
  ExpectBadInput(Run({"eval", "--model", "serial2", "--format", "xml"}), {"--format", "xml"});
}

TEST_F(AppTest, NonFiniteResultsFailTheComputation) {
  // Finite inputs whose squares overflow: the velocity products of the dynamics become infinite.
  const RunResult r = Run({"eval", "--model", "serial2", "--qd", "1e200,1e200"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("error: the dynamics produced non-finite values"), std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(AppTest, JsonTorquesMatchLibrary) {
  for (const std::string spec : {"spherical5", "serial7", "humanoid", "random:9:4"}) {
    SCOPED_TRACE(spec);
    const Model model = spec == "spherical5" ? MakeSpherical5Arm()
                        : spec == "serial7"  ? MakeSerialRevoluteChain(7)
                        : spec == "humanoid" ? MakeHumanoid()
                                             : MakeRandomTree(9, 4);
    const VectorX q = SampleState(model.nv(), 0.4, 0.3);
    const VectorX qd = SampleState(model.nv(), 1.2, 2.0);
    const VectorX qdd = SampleState(model.nv(), 2.5, 4.0);
    const RunResult r = Run({"eval", "--model", spec, "--q", Join(q), "--qd", Join(qd), "--qdd",
                             Join(qdd), "--format", "json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const YAML::Node json = YAML::Load(r.out);
    ASSERT_TRUE(json.IsMap());
    EXPECT_EQ(json["model"]["nv"].as<int>(), model.nv());
    ASSERT_EQ(json["links"].size(), static_cast<std::size_t>(model.num_links()));

    Data data(model);
    const VectorX tau = ComputeInverseDynamics(model, q, qd, qdd, &data);
    const VectorX tau_app = ToVector(json["tau"]);
    ASSERT_EQ(tau_app.size(), tau.size());
    EXPECT_LE((tau_app - tau).lpNorm<Eigen::Infinity>(), 1e-12 * (1.0 + tau.norm()));

    // Per-joint torques, link forces and world motion agree with the library too.
    for (const YAML::Node& joint : json["joints"]) {
      const int link = model.FindJoint(joint["name"].as<std::string>());
      ASSERT_GE(link, 0);
      const VectorX expected = tau.segment(model.link(link).idx_v, model.link(link).nv);
      EXPECT_LE((ToVector(joint["tau"]) - expected).norm(), 1e-12 * (1.0 + expected.norm()));
    }
    Data kinematics(model);
    ComputeForwardKinematics(model, q, qd, qdd, &kinematics);
    for (int i = 0; i < model.num_links(); ++i) {
      const YAML::Node link = json["links"][i];
      EXPECT_EQ(link["name"].as<std::string>(), model.link(i).name);
      const WorldMotion w = GetWorldMotion(kinematics, i);
      EXPECT_LE((ToVector(link["position"]) - w.position).norm(), 1e-12);
      EXPECT_LE((ToVector(link["linear_velocity"]) - w.linear_velocity).norm(), 1e-10);
      EXPECT_LE((ToVector(link["angular_acceleration"]) - w.angular_acceleration).norm(), 1e-10);
      EXPECT_LE((ToVector(link["force"]) - data.f[i]).norm(), 1e-10 * (1.0 + data.f[i].norm()));
      EXPECT_LE((ToVector(link["joint_force"]) - data.f_joint[i]).norm(),
                1e-10 * (1.0 + data.f_joint[i].norm()));
    }
  }
}

TEST_F(AppTest, ZeroStateOfSpherical5ReachesStraightUp) {
  const RunResult r = Run({"eval", "--model", "spherical5", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node json = YAML::Load(r.out);
  const YAML::Node tip = json["links"][5];
  EXPECT_EQ(tip["name"].as<std::string>(), "tip");
  EXPECT_LE((ToVector(tip["position"]) - Vector3(0, 0, 1)).norm(), 1e-12);
  EXPECT_LE(ToVector(json["tau"]).norm(), 1e-12);  // at rest and without gravity
}

TEST_F(AppTest, OutWritesEvalJsonAtomically) {
  const fs::path out = dir_ / "results" / "nested";
  const RunResult r =
      Run({"eval", "--model", "serial4", "--q", "0.1,0.2,0.3,0.4", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "eval.json"));
  EXPECT_NE(r.err.find("eval.json"), std::string::npos) << r.err;
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out)) ++files;
  EXPECT_EQ(files, 1) << "no temporary files are left behind";
  const YAML::Node json = YAML::LoadFile((out / "eval.json").string());
  EXPECT_EQ(json["model"]["name"].as<std::string>(), "serial4");
  EXPECT_EQ(ToVector(json["state"]["q"]), Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));

  // The file holds the same report as --format json.
  const RunResult j = Run({"eval", "--model", "serial4", "--q", "0.1,0.2,0.3,0.4", "--format",
                           "json", "--out", out.string()});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(j.out, ReadFile(out / "eval.json"));

  const fs::path file = WriteConfig("not_a_folder", "x");
  ExpectBadInput(Run({"eval", "--model", "serial4", "--out", file.string()}), {"--out"});
}

TEST_F(AppTest, ConfigFileWithCommandLineOverrides) {
  const fs::path config = WriteConfig("eval.yaml",
                                      "model: serial3\n"
                                      "q: [0.1, 0.2, 0.3]\n"
                                      "qd: [1, -2, 3]\n"
                                      "qdd: [0, 0, 1]\n"
                                      "format: json\n");
  const RunResult r = Run({"eval", config.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node json = YAML::Load(r.out);
  EXPECT_EQ(ToVector(json["state"]["qd"]), Eigen::Vector3d(1, -2, 3));

  const Model model = MakeSerialRevoluteChain(3);
  Data data(model);
  const VectorX tau =
      ComputeInverseDynamics(model, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1, -2, 3),
                             Eigen::Vector3d(0, 0, 1), &data);
  EXPECT_LE((ToVector(json["tau"]) - tau).norm(), 1e-12 * (1.0 + tau.norm()));

  const RunResult o = Run({"eval", config.string(), "--qd", "0,0,0", "--format", "json"});
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(ToVector(YAML::Load(o.out)["state"]["qd"]), Eigen::Vector3d::Zero());
  EXPECT_EQ(ToVector(YAML::Load(o.out)["state"]["q"]), Eigen::Vector3d(0.1, 0.2, 0.3));

  const RunResult t = Run({"eval", config.string(), "--format", "table"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(CountLinesStartingWith(t.out, "link "), 3) << t.out;
}

TEST_F(AppTest, BadConfigFilesAreBadInput) {
  const std::string name = (dir_ / "c.yaml").string();
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nqq: [1, 2, 3]\n").string()}),
                 {name, "qq", "unknown key"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nq: [0.1, 0.2\n").string()}),
                 {name, "malformed YAML"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nq: [1, x, 3]\n").string()}),
                 {name, "q[1]", "'x'"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: serial3\nq: [1, 2]\n").string()}),
                 {name, "q", "expected 3"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "model: squid\n").string()}),
                 {name, "model", "squid"});
  ExpectBadInput(Run({"eval", WriteConfig("c.yaml", "- serial3\n").string()}), {name, "mapping"});
  ExpectBadInput(Run({"eval", (dir_ / "missing.yaml").string()}), {"missing.yaml"});
}

}  // namespace
}  // namespace motid::testing

namespace motid::testing {
namespace {

// A two-link arm whose second link has a mass with an all-zero inertia tensor (a point mass, as
// FIGAROH writes the TX40's link_6) and a mesh in a ROS package that is not installed.
constexpr const char* kPointMassArmUrdf = R"(<robot name="pm_arm">
  <link name="base"/>
  <link name="l1">
    <inertial><mass value="1"/><origin xyz="0 0 0.1"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://absent_description/meshes/l1.stl"/></geometry></visual>
  </link>
  <link name="l2">
    <inertial><mass value="0.2"/><origin xyz="0 0 0.05"/>
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="3"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="3"/></joint>
</robot>
)";

// No subcommand needs meshes, and a point mass is a valid body for kinematics and dynamics: the
// model loads with a warning per mesh skipped and per point mass (docs/urdf.md). The torque of j2
// at q = 0 with qdd2 = 1 is the point mass's m r^2 = 0.2 * 0.05^2 (gravity along the joint axis
// gives no torque when the arm is upright).
TEST_F(AppTest, MissingMeshesAndPointMassesLoadWithWarnings) {
  const std::filesystem::path urdf = WriteConfig("pm_arm.urdf", kPointMassArmUrdf);
  const RunResult r = Run({"eval", "--model", urdf.string(), "--qdd", "0,1", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("absent_description"), std::string::npos) << r.err;
  const YAML::Node json = YAML::Load(r.out);
  EXPECT_NEAR(json["tau"][1].as<double>(), 0.2 * 0.05 * 0.05, 1e-12);
}

}  // namespace
}  // namespace motid::testing
