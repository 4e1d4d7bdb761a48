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
  ExpectBadInput(
      Run({"dynamics", WriteConfig("a.yaml", "model: x.osim\n").string(), "--out", out.string()}),
      {"a.yaml", "coordinates"});
  ExpectBadInput(Run({"dynamics", WriteConfig("b.yaml", "modle: x.osim\n").string()}),
                 {"b.yaml", "modle"});
  const fs::path model = fs::path(testing::SourceDir()) / "data/models/gait2354.urdf";
  ExpectBadInput(Run({"dynamics", WriteConfig("c.yaml", "model: " + model.string() +
                                                            "\ncoordinates: missing.mot\n")
                                      .string()}),
                 {"c.yaml", "coordinates", "missing.mot"});
  ExpectBadInput(Run({"dynamics", WriteConfig("d.xml", "<OpenSimDocument/>\n").string()}),
                 {"d.xml", "InverseDynamicsTool"});
  ExpectBadInput(Run({"dynamics"}), {"config"});
  EXPECT_FALSE(fs::exists(out));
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

}  // namespace
}  // namespace motid
