// App tests of `motid identify` on simulated and shared logged runs.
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

/// A logged run of a 3-joint arm with viscous and Coulomb friction, simulated by inverse dynamics
/// with torque noise, written as arm.urdf and run.csv (time, q:, qd:, tau: columns).
struct SimulatedIdentifyRun {
  Model model = MakeSerialRevoluteChain(3, 5);
  VectorX fv = Eigen::Vector3d(0.8, 0.5, 0.3);
  VectorX fc = Eigen::Vector3d(0.4, 0.3, 0.2);
  std::string header;
  std::vector<std::string> rows;

  SimulatedIdentifyRun(int samples, double amplitude, double noise) {
    const int nv = model.nv();
    std::string q_cols, qd_cols, tau_cols;
    for (int j = 0; j < nv; ++j) {
      const std::string& name = model.link(j).joint_name;
      q_cols += ",q:" + name;
      qd_cols += ",qd:" + name;
      tau_cols += ",tau:" + name;
    }
    header = "time" + q_cols + qd_cols + tau_cols;
    Data d(model);
    std::mt19937_64 rng(12);
    std::normal_distribution<double> n(0.0, noise);
    VectorX q(nv), qd(nv), qdd(nv);
    for (int k = 0; k < samples; ++k) {
      const double t = 0.01 * k;
      q.setZero();
      qd.setZero();
      qdd.setZero();
      for (int j = 0; j < nv; ++j)
        for (int l = 1; l <= 3; ++l) {
          const double w = 0.7 * l + 0.2 * j, a = amplitude / l, ph = 0.9 * j + 0.4 * l;
          q[j] += a * std::sin(w * t + ph);
          qd[j] += a * w * std::cos(w * t + ph);
          qdd[j] -= a * w * w * std::sin(w * t + ph);
        }
      VectorX tau = ComputeInverseDynamics(model, q, qd, qdd, &d);
      for (int j = 0; j < nv; ++j)
        tau[j] += fv[j] * qd[j] + fc[j] * std::tanh(qd[j] / 0.01) + n(rng);
      std::ostringstream row;
      row.precision(17);
      row << t;
      for (const VectorX* v : {&q, &qd, &tau})
        for (int j = 0; j < nv; ++j) row << ',' << (*v)[j];
      rows.push_back(row.str());
    }
  }

  void Write(const fs::path& dir) const {
    WriteUrdf(model, (dir / "arm.urdf").string());
    std::ofstream out(dir / "run.csv");
    out << header << '\n';
    for (const std::string& r : rows) out << r << '\n';
  }
};

constexpr const char* kIdentifyConfig =
    "model: arm.urdf\n"
    "data: {layout: csv, file: run.csv}\n"
    "parameters: {friction: [viscous, coulomb], coulomb_velocity: 0.01}\n"
    "method: ols\n"
    "validation_fraction: 0.2\n";

TEST_F(AppTest, IdentifyRecoversFrictionAndTorquesOfASimulatedRun) {
  const SimulatedIdentifyRun run(1500, 0.8, 0.01);
  run.Write(dir_);
  const fs::path config = WriteConfig("identify.yaml", kIdentifyConfig);
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"identify", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  EXPECT_EQ(report["command"].as<std::string>(), "identify");
  EXPECT_LT(report["relative_error"].as<double>(), 0.01);
  EXPECT_GT(report["condition_number"].as<double>(), 1.0);
  ASSERT_EQ(report["validation_rms_per_joint"].size(), 3u);
  EXPECT_EQ(report["training_samples"].as<int>() + report["validation_samples"].as<int>(), 1500);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(report["rms_residual_per_joint"][j].as<double>(), 0.02) << j;
    EXPECT_LT(report["validation_rms_per_joint"][j].as<double>(), 0.03) << j;
  }
  // The friction coefficients are base parameters of their own: they come back within 3 sigma.
  int found = 0;
  for (const YAML::Node& b : report["base_parameters"]) {
    const std::string e = b["expression"].as<std::string>();
    for (int j = 0; j < 3; ++j) {
      const std::string joint = run.model.link(j).joint_name;
      for (const auto& [suffix, truth] : {std::pair{".fv", run.fv[j]}, std::pair{".fc", run.fc[j]}})
        if (e == joint + suffix) {
          ++found;
          EXPECT_NEAR(b["value"].as<double>(), truth, 3.0 * b["std_dev"].as<double>() + 1e-3) << e;
          EXPECT_LT(b["relative_std_percent"].as<double>(), 5.0) << e;
        }
    }
  }
  EXPECT_EQ(found, 6);
  for (const char* f : {"base_parameters.csv", "standard_parameters.csv", "identified.urdf",
                        "report.json", "torques.png", "validation_torques.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_EQ(ReadFile(out / "torques.png").substr(1, 3), "PNG");
  // The identified URDF reads back: the same tree with physically consistent inertias.
  const Model identified = ReadUrdf((out / "identified.urdf").string());
  EXPECT_EQ(identified.nv(), 3);
  EXPECT_NE(ReadFile(out / "base_parameters.csv").find("relative_std_percent"), std::string::npos);

  // The physically consistent estimate fits almost as well.
  const RunResult c =
      Run({"identify", config.string(), "--method", "consistent", "--out", out.string()});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_LT(YAML::LoadFile((out / "report.json").string())["relative_error"].as<double>(), 0.02);
}

TEST_F(AppTest, IdentifyBadDataIsBadInput) {
  const SimulatedIdentifyRun run(400, 0.8, 0.01);
  run.Write(dir_);
  const fs::path config = WriteConfig("identify.yaml", kIdentifyConfig);
  const std::string csv = (dir_ / "run.csv").string();
  const auto write_csv = [&](const std::string& header, const std::vector<std::string>& rows) {
    std::ofstream out(csv);
    out << header << '\n';
    for (const std::string& row : rows) out << row << '\n';
  };

  std::vector<std::string> rows = run.rows;
  rows[7] = rows[7].substr(0, rows[7].rfind(',')) + ",nan";
  write_csv(run.header, rows);
  ExpectBadInput(Run({"identify", config.string()}), {"run.csv", "row 8", "NaN"});

  std::vector<std::string> extra = run.rows;
  for (std::string& row : extra) row += ",1";
  write_csv(run.header + ",foo", extra);
  ExpectBadInput(Run({"identify", config.string()}), {"run.csv", "unknown column 'foo'"});
}

TEST_F(AppTest, IdentifyShortOrStillDataIsBadInput) {
  const SimulatedIdentifyRun run(400, 0.8, 0.01);
  run.Write(dir_);
  const fs::path config = WriteConfig("identify.yaml", kIdentifyConfig);
  const std::string csv = (dir_ / "run.csv").string();
  const auto write_csv = [&](const std::string& header, const std::vector<std::string>& rows) {
    std::ofstream out(csv);
    out << header << '\n';
    for (const std::string& row : rows) out << row << '\n';
  };
  write_csv(run.header, std::vector<std::string>(run.rows.begin(), run.rows.begin() + 6));
  ExpectBadInput(Run({"identify", config.string()}), {"too short"});

  // Standing still: no velocity, so the friction columns are zero.
  const SimulatedIdentifyRun still(400, 0.0, 0.01);
  write_csv(still.header, still.rows);
  ExpectBadInput(Run({"identify", config.string()}), {"do not excite", "rank"});
}

TEST_F(AppTest, IdentifyBadConfigsAreBadInput) {
  const SimulatedIdentifyRun run(400, 0.8, 0.01);
  run.Write(dir_);

  // One file per quantity with different lengths.
  {
    std::ofstream q(dir_ / "q.txt"), tau(dir_ / "tau.txt");
    for (int k = 0; k < 50; ++k) q << "0.1 0.2 0.3\n";
    for (int k = 0; k < 49; ++k) tau << "1 2 3\n";
  }
  const fs::path tables =
      WriteConfig("tables.yaml",
                  "model: arm.urdf\ndata: {layout: tables, q: q.txt, tau: tau.txt, rate: 100}\n");
  ExpectBadInput(Run({"identify", tables.string()}), {"tau.txt", "49 samples", "50"});
  ExpectBadInput(Run({"identify",
                      WriteConfig("k.yaml", std::string(kIdentifyConfig) + "methd: x\n").string()}),
                 {"k.yaml", "methd", "unknown key"});
  ExpectBadInput(Run({"identify", WriteConfig("m.yaml", "model: nowhere.urdf\n").string()}),
                 {"m.yaml", "model", "no such file"});
}

TEST_F(AppTest, IdentifyWarnsOfPoorExcitationWithTheNumber) {
  SimulatedIdentifyRun(400, 0.8, 0.01).Write(dir_);
  const fs::path warn =
      WriteConfig("warn.yaml", std::string(kIdentifyConfig) + "condition_warning: 2\n");
  const RunResult w = Run({"identify", warn.string()});
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.err.find("warning: poor excitation: the condition number"), std::string::npos)
      << w.err;
}

TEST_F(AppTest, IdentifyTheStaubliTx40Run) {
  MOTID_SHARED_DATA_OR_SKIP(data, "data/ident/staubli_tx40_figaroh/curr_data.csv");
  const fs::path out = dir_ / "tx40";
  const RunResult r =
      Run({"identify", (fs::path(SourceDir()) / "data/examples/identify_tx40.yaml").string(),
           "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  // 7.5 s at 5 kHz, 20 samples trimmed at each end, every 20th kept.
  EXPECT_EQ(report["training_samples"].as<int>() + report["validation_samples"].as<int>(), 1874);
  EXPECT_LT(report["relative_error"].as<double>(), 0.1);
  EXPECT_LT(report["validation_relative_error"].as<double>(), 0.15);
  EXPECT_LT(report["condition_number"].as<double>(), 2000.0);
  // Viscous and Coulomb friction of joints 1-4 within 20 % of the values shipped with the data.
  const double fv[] = {8.05, 5.53, 1.97, 1.11}, fc[] = {7.14, 8.26, 6.34, 2.48};
  int found = 0;
  for (const YAML::Node& b : report["base_parameters"]) {
    const std::string e = b["expression"].as<std::string>();
    for (int j = 0; j < 4; ++j) {
      const std::string joint = "joint_" + std::to_string(j + 1);
      if (e == joint + ".fv") {
        EXPECT_NEAR(b["value"].as<double>(), fv[j], 0.2 * fv[j]) << e;
      }
      if (e == joint + ".fc") {
        EXPECT_NEAR(b["value"].as<double>(), fc[j], 0.2 * fc[j]) << e;
      }
      found += e == joint + ".fv" || e == joint + ".fc";
    }
  }
  EXPECT_EQ(found, 8);
}

TEST_F(AppTest, IdentifyTheFrankaPandaRun) {
  MOTID_SHARED_DATA_OR_SKIP(data, "data/ident/panda_gaz2019_GPL3/exciting_traj_torques.txt");
  const fs::path out = dir_ / "panda";
  const RunResult r =
      Run({"identify", (fs::path(SourceDir()) / "data/examples/identify_panda.yaml").string(),
           "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  // 43 dynamic coefficients and 21 friction parameters, as in the paper.
  EXPECT_EQ(report["num_base_parameters"].as<int>(), 64);
  // The paper reports a condition number of 121.88 and a relative error of 1.41 %.
  EXPECT_GT(report["condition_number"].as<double>(), 50.0);
  EXPECT_LT(report["condition_number"].as<double>(), 250.0);
  EXPECT_LT(report["relative_error"].as<double>(), 0.03);
  ASSERT_EQ(report["validation_rms_per_joint"].size(), 7u);
  for (int j = 0; j < 7; ++j) EXPECT_LT(report["validation_rms_per_joint"][j].as<double>(), 1.0);
}

}  // namespace
}  // namespace motid::testing
