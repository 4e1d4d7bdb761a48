// App tests of `motid optimize`.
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
#include "motid/io/number_format.h"
#include "motid/io/trc.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

/// A small optimization: a 2-joint arm moves rest to rest so that joint1 passes 0.6 rad at
/// t = 0.5 s, with a torque limit on joint1 reached by continuation and a tip-height bound.
constexpr const char* kOptimizeConfig = R"(model: serial2
trajectory:
  num_bases: 14
  spacing: 0.1
  free_end_position: true
grid: {step: 0.005, coarse_step: 0.02}
terms:
  - {name: via, quantity: joint_position, joint: joint1, target: 0.6, time: 0.5, weight: 100}
  - {name: tau1, quantity: joint_torque, joint: joint1, limit: 0.04, continuation: [4, 2, 1]}
  - {name: effort, quantity: joint_acceleration, joints: [joint1, joint2], weight: 0.001}
solver:
  target_tolerance: 0.001
  penalty_margin: 0.0005
  progress_every: 1
output: {snapshots: 4}
)";

TEST_F(AppTest, OptimizeWritesTrajectorySummaryAndPictures) {
  const fs::path config = WriteConfig("opt.yaml", kOptimizeConfig);
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"optimize", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("motid optimize: solve 1/4"), std::string::npos) << r.err;
  // progress_every: 1 gives a line per iteration, costs with 5 significant digits.
  const std::size_t line = r.err.find("iteration 1, solve 1/4 stage 1, cost ");
  ASSERT_NE(line, std::string::npos) << r.err;
  const std::size_t cost = r.err.find("cost ", line) + 5;
  const std::string digits = r.err.substr(cost, r.err.find('\n', cost) - cost);
  EXPECT_EQ(FormatDigits(std::stod(digits), 5), digits);
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  for (const char* key :
       {"target_errors_m", "max_abs_tau_over_limit", "min_link_distance_m", "boundary_max_abs_qd",
        "boundary_max_abs_qdd", "iterations", "wall_time_s", "terms", "solves"})
    EXPECT_TRUE(s[key]) << key;
  EXPECT_TRUE(s["success"].as<bool>());
  EXPECT_EQ(s["solves"].size(), 4u);
  EXPECT_TRUE(s["min_link_distance_m"].IsNull());  // no distance terms
  EXPECT_GT(s["iterations"].as<int>(), 0);
  EXPECT_LE(s["max_abs_tau_over_limit"].as<double>(), 1.0);
  EXPECT_GT(s["max_abs_tau_over_limit"].as<double>(), 0.9);  // the limit is active
  EXPECT_LT(s["boundary_max_abs_qd"].as<double>(), 1e-12);
  EXPECT_LT(s["boundary_max_abs_qdd"].as<double>(), 1e-9);

  // The trajectory file: q, qd, qdd, tau per sample; the torques are those of inverse dynamics.
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "time,q:joint1,q:joint2,qd:joint1,qd:joint2,qdd:joint1,qdd:joint2,tau:joint1,"
            "tau:joint2");
  const Model model = MakeSerialRevoluteChain(2);
  Data data(model);
  int rows = 0;
  double q_at_via = 0.0, max_tau_error = 0.0;
  for (std::string line; std::getline(csv, line); ++rows) {
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 9u) << line;
    const Eigen::Map<const VectorX> x(v.data() + 1, 8);
    ComputeInverseDynamics(model, x.segment(0, 2), x.segment(2, 2), x.segment(4, 2), &data);
    max_tau_error = std::max(max_tau_error, (data.tau - x.segment(6, 2)).cwiseAbs().maxCoeff());
    if (std::abs(v[0] - 0.5) < 1e-9) q_at_via = v[1];
  }
  EXPECT_EQ(rows, 201);  // 1 s at 5 ms
  EXPECT_LT(max_tau_error, 1e-9);
  EXPECT_NEAR(q_at_via, 0.6, 1e-3);
  EXPECT_EQ(s["target_errors_m"].size(), 0u);  // joint targets are not point targets
  // The last line names every file written.
  EXPECT_NE(r.err.find("wrote trajectory.csv, coefficients.csv, snapshots.png, torque_joint1.png, "
                       "torques.png and summary.json in "),
            std::string::npos)
      << r.err;
  for (const char* png : {"snapshots.png", "torques.png", "torque_joint1.png"}) {
    const std::string bytes = ReadFile(out / png);
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  EXPECT_TRUE(fs::exists(out / "coefficients.csv"));
}

TEST_F(AppTest, OptimizeFailsWithExitOneWhenItStopsShortAndSaysSo) {
  const fs::path config = WriteConfig("opt.yaml", kOptimizeConfig);
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"optimize", config.string(), "--out", out.string(), "--gradient",
                           "finite_difference", "--max-iterations", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("does not meet"), std::string::npos) << r.err;
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  EXPECT_FALSE(s["success"].as<bool>());
  EXPECT_EQ(s["gradient"].as<std::string>(), "finite_difference");
}

TEST_F(AppTest, OptimizeBadConfigsNameTheKeyPath) {
  const std::string name = (dir_ / "c.yaml").string();
  const auto run = [&](const std::string& text) {
    return Run({"optimize", WriteConfig("c.yaml", text).string()});
  };
  const std::string head = "model: serial2\ntrajectory: {num_bases: 14}\n";
  ExpectBadInput(run(head + "terms:\n  - {quantity: joint_torque, joint: joint1, limt: 2}\n"),
                 {name + ":4", "terms[0].limt", "unknown key"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: torque, joint: joint1}\n"),
                 {name + ":4", "terms[0].quantity", "joint_torque"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: point_position, link: hand}\n"),
                 {"terms[0]", "'hand'", "link1"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: joint_torque, joint: joint1, limit: -1}\n"),
                 {"terms[0].limit", "> 0"});
  ExpectBadInput(run(head + "terms:\n  - {quantity: joint_position, joint: joint1}\n"
                            "solver: {continuation_steps: {max_iterations: 1.5}}\n"),
                 {name + ":5", "solver.continuation_steps.max_iterations", "integer"});
  ExpectBadInput(run("model: serial2\ntrajectory: {degree: 4, num_bases: 3}\nterms: []\n"),
                 {name, "trajectory"});
  ExpectBadInput(run("model: serial2\ntrajectory: {spacing: 0.1}\n"), {name, "'terms'"});
  ExpectBadInput(Run({"optimize"}), {"CONFIG"});
}

}  // namespace
}  // namespace motid::testing
