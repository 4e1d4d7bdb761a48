// App tests of `motid dynamics`: OpenSim's own ID tests run from their setup files and from a
// YAML config, the files and summary keys of the contract, and bad input.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "app_runner.h"
#include "motid/io/opensim_table.h"

namespace motid {
namespace {

namespace fs = std::filesystem;
using testing::AppTest;
using testing::ReadFile;
using testing::RunResult;

constexpr char kIdTests[] = "data/mocap/opensim-core-id-tests/";

// Worst difference of `result` to `standard` over the times both have, by column name.
double WorstDifference(const fs::path& result, const fs::path& standard, int* frames) {
  const TimeTable a = ReadOpenSimTable(result), b = ReadOpenSimTable(standard);
  double worst = 0.0;
  *frames = 0;
  for (int i = 0; i < a.num_rows(); ++i)
    for (int k = 0; k < b.num_rows(); ++k) {
      if (std::abs(a.time[i] - b.time[k]) > 1e-5) continue;
      ++*frames;
      for (int c = 0; c < a.num_columns(); ++c) {
        const int col = b.Find(a.labels[static_cast<std::size_t>(c)]);
        EXPECT_GE(col, 0) << a.labels[static_cast<std::size_t>(c)];
        if (col >= 0) worst = std::max(worst, std::abs(a.values(i, c) - b.values(k, col)));
      }
    }
  return worst;
}

class DynamicsAppTest : public AppTest {
 protected:
  void ExpectOutputs(const fs::path& out, int frames) {
    for (const char* f : {"inverse_dynamics.sto", "joint_powers.sto", "residuals.sto",
                          "moments.png", "residuals.png", "summary.json"})
      EXPECT_TRUE(fs::exists(out / f)) << f;
    const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
    EXPECT_EQ(s["frames"].as<int>(), frames);
    EXPECT_EQ(s["residual_force_rms_n"].size(), 3u);
    EXPECT_EQ(s["residual_moment_rms_nm"].size(), 3u);
    EXPECT_GT(s["wall_time_s"].as<double>(), 0.0);
  }
};

TEST_F(DynamicsAppTest, OpenSimGaitSetupWithinItsTolerance) {
  MOTID_SHARED_DATA_OR_SKIP(setup, std::string(kIdTests) + "subject01_Setup_InverseDynamics.xml");
  MOTID_SHARED_DATA_OR_SKIP(standard, std::string(kIdTests) + "std_subject01_InverseDynamics.sto");
  const RunResult r = Run({"dynamics", setup.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectOutputs(dir_ / "out", 67);
  int frames = 0;
  const double worst = WorstDifference(dir_ / "out/inverse_dynamics.sto", standard, &frames);
  EXPECT_EQ(frames, 67);
  EXPECT_LE(worst, 2.0);
  std::cout << "testGait through motid dynamics: worst column difference " << worst << "\n";
}

TEST_F(DynamicsAppTest, OpenSimArm26SetupWithinItsTolerance) {
  MOTID_SHARED_DATA_OR_SKIP(setup, std::string(kIdTests) + "arm26_Setup_InverseDynamics.xml");
  MOTID_SHARED_DATA_OR_SKIP(standard, std::string(kIdTests) + "std_arm26_InverseDynamics.sto");
  const RunResult r = Run({"dynamics", setup.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int frames = 0;
  EXPECT_LE(WorstDifference(dir_ / "out/inverse_dynamics.sto", standard, &frames), 0.01);
  EXPECT_EQ(frames, 121);
}

TEST_F(DynamicsAppTest, TheExampleConfigMatchesTheSetup) {
  MOTID_SHARED_DATA_OR_SKIP(setup, std::string(kIdTests) + "subject01_Setup_InverseDynamics.xml");
  const std::string config = testing::SourceDir() + "/data/examples/dynamics_subject01.yaml";
  const RunResult a = Run({"dynamics", config, "--out", (dir_ / "yaml").string()});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const RunResult b = Run({"dynamics", setup.string(), "--out", (dir_ / "xml").string()});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(ReadFile(dir_ / "yaml/inverse_dynamics.sto"),
            ReadFile(dir_ / "xml/inverse_dynamics.sto"));
}

TEST_F(DynamicsAppTest, BadInputIsNamedAndWritesNothing) {
  const fs::path out = dir_ / "out";
  const fs::path model = fs::path(testing::SourceDir()) / "data/models/gait2354.urdf";
  ExpectBadInput(Run({"dynamics", WriteConfig("a.yaml", "model: " + model.string() + "\n").string(),
                      "--out", out.string()}),
                 {"a.yaml", "coordinates"});
  ExpectBadInput(Run({"dynamics", WriteConfig("b.yaml", "modle: x.osim\n").string()}),
                 {"b.yaml", "modle"});
  ExpectBadInput(Run({"dynamics", WriteConfig("c.yaml", "model: " + model.string() +
                                                            "\ncoordinates: missing.mot\n")
                                      .string()}),
                 {"c.yaml", "coordinates", "missing.mot"});
  ExpectBadInput(Run({"dynamics", WriteConfig("d.xml", "<OpenSimDocument/>\n").string()}),
                 {"d.xml", "InverseDynamicsTool"});
  ExpectBadInput(Run({"dynamics"}), {"config"});
  EXPECT_FALSE(fs::exists(out));
}

// The residual-reduction example on subject01 walk1 (0.5-1.6 s): the bars of docs/dynamics.md.
TEST_F(DynamicsAppTest, ReduceResidualsExampleMeetsItsBars) {
  MOTID_SHARED_DATA_OR_SKIP(ik, std::string(kIdTests) + "subject01_walk1_ik.mot");
  const std::string config = testing::SourceDir() + "/data/examples/reduce_subject01.yaml";
  const fs::path out = dir_ / "reduce";
  const RunResult r = Run({"dynamics", config, "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectOutputs(out, 67);
  for (const char* f :
       {"residuals_reduced.png", "residuals_reduced.sto", "coordinates_reduced.sto"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  const YAML::Node before = s["reduce_residuals"]["before"];
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(s["residual_force_rms_n"][k].as<double>(), 5.0) << k;
    EXPECT_LE(s["residual_moment_rms_nm"][k].as<double>(), 7.0) << k;
    EXPECT_GT(before["residual_force_rms_n"][k].as<double>(), 10.0) << k;
  }
  EXPECT_TRUE(s["marker_rms_m"].IsNull());  // the dataset has no markers: coordinates tracked
  EXPECT_EQ(s["tracking"].as<std::string>(), "coordinates");
  EXPECT_LE(s["max_angle_change_deg"].as<double>(), 3.0);
  EXPECT_LT(s["wall_time_s"].as<double>(), 60.0);
  EXPECT_EQ(s["reduce_residuals"]["coordinate_changes"].size(), 23u);
  const YAML::Node v = s["segment_parameters"]["validation"];
  for (const char* key :
       {"fit_generic", "fit_identified", "held_out_generic", "held_out_identified"})
    EXPECT_EQ(v[key]["residual_force_rms_n"].size(), 3u) << key;
  EXPECT_EQ(s["segment_parameters"]["segments"].size(), 12u);
}

TEST_F(DynamicsAppTest, BadReductionKeysAreNamed) {
  const fs::path model = fs::path(testing::SourceDir()) / "data/models/gait2354.urdf";
  const fs::path coords =
      WriteConfig("x.mot",
                  "x\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tknee_angle_r\n"
                  "0\t0\n0.01\t0\n");
  const std::string head = "model: " + model.string() + "\ncoordinates: " + coords.string() + "\n";
  ExpectBadInput(
      Run({"dynamics", WriteConfig("a.yaml", head + "reduce_residuals:\n  knots: 3\n").string()}),
      {"a.yaml", "knots"});
  ExpectBadInput(
      Run({"dynamics",
           WriteConfig("b.yaml", head + "reduce_residuals:\n  force_scale_n: -1\n").string()}),
      {"b.yaml", "reduce_residuals.force_scale_n"});
  ExpectBadInput(
      Run({"dynamics",
           WriteConfig("c.yaml", head + "segment_parameters:\n  fit_fraction: 2\n").string()}),
      {"c.yaml", "fit_fraction"});
}

// A model the project ships, a motion made here, no loads: the root carries the weight.
TEST_F(DynamicsAppTest, SynthesizedMotionWithoutLoads) {
  const fs::path model = fs::path(testing::SourceDir()) / "data/models/gait2354.urdf";
  // One coordinate moving, the others at zero, 100 Hz for 1 s.
  std::string mot =
      "synthetic\nversion=1\nnRows=101\nnColumns=2\ninDegrees=no\nendheader\ntime\tknee_angle_r\n";
  for (int i = 0; i <= 100; ++i)
    mot += std::to_string(i * 0.01) + "\t" + std::to_string(-0.5 + 0.4 * std::sin(6.0 * i * 0.01)) +
           "\n";
  const fs::path coords = WriteConfig("walk.mot", mot);
  const fs::path config = WriteConfig(
      "dyn.yaml", "model: " + model.string() + "\ncoordinates: " + coords.string() + "\n");
  const RunResult r = Run({"dynamics", config.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("held at its default value"), std::string::npos) << r.err;
  ExpectOutputs(dir_ / "out", 101);
  const TimeTable t = ReadOpenSimTable(dir_ / "out/inverse_dynamics.sto");
  EXPECT_GE(t.Find("knee_angle_r_moment"), 0);
  EXPECT_GE(t.Find("ground_pelvis[2]_force"), 0);
  const YAML::Node s = YAML::LoadFile((dir_ / "out/summary.json").string());
  // No loads: the root residual's vertical force is about the weight (lab z up).
  EXPECT_GT(s["residual_force_rms_n"][2].as<double>(), 300.0);
}

// `motid convert --forces`: walking5's plates in the layout of OpenSim's exports, in the C3D's
// units (N, mm, N mm), against those exports.
TEST_F(DynamicsAppTest, ConvertForcesMatchesOpenSimsExports) {
  MOTID_SHARED_DATA_OR_SKIP(c3d, "data/mocap/opensim-c3d-walking5/walking5.c3d");
  for (const char* point : {"origin", "cop"}) {
    const std::string name =
        std::string(point) == "cop" ? "std_cop_walking5_grfs.sto" : "std_walking5_grfs.sto";
    MOTID_SHARED_DATA_OR_SKIP(reference, std::string("data/mocap/opensim-c3d-walking5/") + name);
    const fs::path out = dir_ / (std::string(point) + ".sto");
    const RunResult r = Run({"convert", c3d.string(), out.string(), "--forces", point});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const TimeTable ours = ReadOpenSimTable(out), ref = ReadOpenSimTable(reference);
    ASSERT_EQ(ours.num_columns(), 18);
    EXPECT_EQ(ours.labels[3], "p1_1");
    double worst = 0.0;
    for (int k = 0; k < ref.num_rows(); ++k) {
      const Eigen::Index row = std::llround(ref.time[k] * 2000.0);
      ASSERT_LT(row, ours.num_rows());
      for (int c = 0; c < ref.num_columns(); ++c) {
        const int col = ours.Find(ref.labels[static_cast<std::size_t>(c)]);
        ASSERT_GE(col, 0);
        const double want = ref.values(k, c);
        worst =
            std::max(worst, std::abs(ours.values(row, col) - want) / std::max(1.0, std::abs(want)));
      }
    }
    EXPECT_LE(worst, 1e-6) << point;
  }
  ExpectBadInput(Run({"convert", c3d.string(), (dir_ / "x.sto").string(), "--forces", "centre"}),
                 {"--forces", "centre", "origin, cop"});
  ExpectBadInput(Run({"convert", c3d.string(), (dir_ / "x.trc").string(), "--forces", "cop"}),
                 {"x.trc", "sto, mot or csv"});
}

// End to end without any OpenSim output: calibrate the bundled skeleton on walking5.c3d, then its
// joint moments with the two plates, each assigned to the foot that stands on it.
TEST_F(DynamicsAppTest, CalibrateThenDynamicsOnWalking5) {
  MOTID_SHARED_DATA_OR_SKIP(c3d, "data/mocap/opensim-c3d-walking5/walking5.c3d");
  const std::string root = testing::SourceDir();
  const fs::path cal = dir_ / "cal";
  const RunResult c = Run({"calibrate", root + "/data/examples/calibrate_walking5.yaml", "--out",
                           cal.string(), "--no-video"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  // The frames where every marker group was seen (frames.csv): the single support on plate 1
  // through the stance on plate 2.
  const fs::path config = WriteConfig(
      "walk5.yaml", "model: " + (cal / "model.urdf").string() +
                        "\ncoordinates: " + (cal / "angles.mot").string() +
                        "\ntime: [2.05, 2.85]\nforce_plates:\n  file: " + c3d.string() + "\n");
  const fs::path out = dir_ / "dyn";
  const RunResult d = Run({"dynamics", config.string(), "--out", out.string()});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  ASSERT_EQ(s["plate_bodies"].size(), 2u);
  EXPECT_EQ(s["plate_bodies"][0].as<std::string>(), "calcn_l");
  EXPECT_EQ(s["plate_bodies"][1].as<std::string>(), "calcn_r");
  // The plates carry the body: the vertical residual is a fraction of the weight (about 740 N
  // for the generic masses of the skeleton; the subject is lighter).
  EXPECT_LT(s["residual_force_rms_n"][2].as<double>(), 0.35 * 740.0);
  std::cout << "walking5 residual force RMS [N] " << s["residual_force_rms_n"][0].as<double>()
            << " " << s["residual_force_rms_n"][1].as<double>() << " "
            << s["residual_force_rms_n"][2].as<double>() << ", moment RMS [N m] "
            << s["residual_moment_rms_nm"][0].as<double>() << " "
            << s["residual_moment_rms_nm"][1].as<double>() << " "
            << s["residual_moment_rms_nm"][2].as<double>() << "\n";
  EXPECT_TRUE(fs::exists(out / "moments.png"));
}

}  // namespace
}  // namespace motid
