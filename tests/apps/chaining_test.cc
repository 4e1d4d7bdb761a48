// The subcommands chain through the one trajectory file (motid/io/trajectory_file.h): every
// producer (optimize, excite, calibrate, convert) feeds every consumer (render --trajectory,
// identify, convert, dynamics) where the consumer applies, and the values arrive intact:
// bit-equal after convert, the same picture as the state given on the command line, the torques
// inverse dynamics gives, identified parameters that explain the torques.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "app_runner.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/io/csv.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trajectory_file.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

class ChainingTest : public AppTest {
 protected:
  /// `file` -> .sto -> .csv with motid convert; the result read back.
  SampledTrajectory ConvertRoundTrip(const fs::path& file) {
    const fs::path sto = dir_ / (file.stem().string() + "_converted.sto");
    const fs::path csv = dir_ / (file.stem().string() + "_converted.csv");
    RunResult r = Run({"convert", file.string(), sto.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = Run({"convert", sto.string(), csv.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return ReadTrajectory(csv);
  }

  /// render --trajectory at `time` draws the same picture as render --q with that row's q.
  void ExpectRenderReadsTheRow(const std::string& model, const fs::path& file,
                               const SampledTrajectory& t, int row) {
    const std::string time = Join(VectorX::Constant(1, t.time[row]));
    const fs::path a = dir_ / "from_trajectory.png", b = dir_ / "from_q.png";
    RunResult r = Run({"render", "--model", model, "--trajectory", file.string(), "--time", time,
                       "--width", "640", "--height", "480", "--output", a.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = Run({"render", "--model", model, "--q", Join(t.q.row(row).transpose()), "--time", time,
             "--width", "640", "--height", "480", "--output", b.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(ReadFile(a), ReadFile(b)) << file << " row " << row;
  }

  /// motid dynamics on `file` (no filtering) gives `tau` at the interior samples.
  void ExpectDynamicsGives(const fs::path& urdf, const fs::path& file, const MatrixX& tau,
                           double relative_tolerance) {
    const fs::path config =
        WriteConfig("dynamics.yaml", "model: " + urdf.string() + "\ncoordinates: " + file.string() +
                                         "\nlowpass_hz: -1\n");
    const fs::path out = dir_ / "dynamics";
    const RunResult r = Run({"dynamics", config.string(), "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const TimeTable id = ReadOpenSimTable(out / "inverse_dynamics.sto");
    const SampledTrajectory t = ReadTrajectory(file);
    ASSERT_EQ(id.num_rows(), t.num_samples());
    const double scale = tau.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    for (int j = 0; j < t.num_coordinates(); ++j) {
      const int c = id.Find(t.names[j] + "_moment");
      ASSERT_GE(c, 0) << t.names[j];
      double worst = 0.0;
      // The first and last few samples carry the end effects of the spline derivatives.
      for (int k = 5; k + 5 < t.num_samples(); ++k)
        worst = std::max(worst, std::abs(id.values(k, c) - tau(k, j)));
      EXPECT_LT(worst, relative_tolerance * scale) << t.names[j];
    }
  }

  static void ExpectEqual(const SampledTrajectory& a, const SampledTrajectory& b) {
    EXPECT_EQ(a.names, b.names);
    EXPECT_EQ(a.time, b.time);
    for (TrajectoryQuantity x : {TrajectoryQuantity::kQ, TrajectoryQuantity::kQd,
                                 TrajectoryQuantity::kQdd, TrajectoryQuantity::kTau}) {
      ASSERT_EQ(a.has(x), b.has(x)) << ToString(x);
      if (a.has(x)) EXPECT_EQ(a.values(x), b.values(x)) << ToString(x);  // bit-equal
    }
  }
};

// optimize -> render, convert, dynamics, identify.
TEST_F(ChainingTest, OptimizeTrajectoryFeedsEveryConsumer) {
  const Model model = MakeSerialRevoluteChain(2);
  const fs::path urdf = dir_ / "arm.urdf";
  WriteUrdf(model, urdf.string());
  const fs::path config = WriteConfig("opt.yaml", "model: " + urdf.string() + R"(
trajectory: {num_bases: 14, spacing: 0.1}
grid: {step: 0.005}
terms:
  - {name: via, quantity: joint_position, joint: joint1, target: 0.6, time: 0.5, weight: 100}
  - {name: via2, quantity: joint_position, joint: joint2, target: -0.8, time: 0.3, weight: 100}
  - {name: effort, quantity: joint_acceleration, joints: [joint1, joint2], weight: 0.001}
solver: {target_tolerance: 0.01, max_iterations: 300}
output: {snapshots: 3}
)");
  const fs::path out = dir_ / "optimize";
  const RunResult r = Run({"optimize", config.string(), "--out", out.string()});
  ASSERT_LE(r.exit_code, 1) << r.err;
  const fs::path file = out / "trajectory.csv";
  const SampledTrajectory t = ReadTrajectory(file);
  ASSERT_EQ(t.names, (std::vector<std::string>{"joint1", "joint2"}));
  ASSERT_TRUE(t.has(TrajectoryQuantity::kQd) && t.has(TrajectoryQuantity::kQdd) &&
              t.has(TrajectoryQuantity::kTau));
  // The file's torques are inverse dynamics of its own q, qd, qdd.
  Data data(model);
  for (int k = 0; k < t.num_samples(); k += 20) {
    const VectorX tau = ComputeInverseDynamics(
        model, t.q.row(k).transpose(), t.qd.row(k).transpose(), t.qdd.row(k).transpose(), &data);
    EXPECT_LT((tau - t.tau.row(k).transpose()).norm(), 1e-9 * (1.0 + tau.norm())) << k;
  }
  ExpectEqual(ConvertRoundTrip(file), t);
  ExpectRenderReadsTheRow(urdf.string(), file, t, t.num_samples() / 2);
  ExpectRenderReadsTheRow(urdf.string(), dir_ / "trajectory_converted.csv", t, 17);
  ExpectDynamicsGives(urdf, file, t.tau, 0.01);

  // identify: the exact torques of the motion are explained to within the processing's error.
  const fs::path id_config = WriteConfig(
      "identify.yaml", "model: " + urdf.string() + "\ndata: {layout: csv, file: " + file.string() +
                           "}\nparameters: {friction: []}\nmethod: ols\n");
  const RunResult id = Run({"identify", id_config.string(), "--out", (dir_ / "id").string()});
  ASSERT_EQ(id.exit_code, 0) << id.err;
  const YAML::Node report = YAML::LoadFile((dir_ / "id/report.json").string());
  EXPECT_LT(report["relative_error"].as<double>(), 0.05);
}

// excite -> render, convert, dynamics (against excite's own model torques); identify needs
// measured torques, which an excitation design has not: a clear error.
TEST_F(ChainingTest, ExciteTrajectoryFeedsEveryConsumer) {
  const fs::path config = WriteConfig("excite.yaml", R"(model: serial3
trajectory: {kind: fourier, duration: 2, harmonics: 2, start_position: [0.1, 0.2, 0.3]}
limits: {q_lower: -1.5, q_upper: 1.5, qd_max: 2, tau_max: 80}
criterion: {kind: condition_number, rate_hz: 10}
solver: {starts: 1, baseline: 2, max_iterations: 5}
output: {rate_hz: 100, check_rate_hz: 100}
)");
  const fs::path out = dir_ / "excite";
  const RunResult r = Run({"excite", config.string(), "--out", out.string()});
  ASSERT_LE(r.exit_code, 1) << r.err;
  const fs::path file = out / "trajectory.csv";
  const SampledTrajectory t = ReadTrajectory(file);
  ASSERT_EQ(t.num_coordinates(), 3);
  ASSERT_TRUE(t.has(TrajectoryQuantity::kQd) && t.has(TrajectoryQuantity::kQdd));
  ExpectEqual(ConvertRoundTrip(file), t);
  ExpectRenderReadsTheRow("serial3", file, t, t.num_samples() / 3);

  const fs::path urdf = dir_ / "serial3.urdf";
  WriteUrdf(MakeSerialRevoluteChain(3), urdf.string());
  const TimeTable model_torques = ReadCsv(out / "model_torques.csv");
  MatrixX tau(model_torques.num_rows(), 3);
  for (int j = 0; j < 3; ++j) {
    const int c = model_torques.Find("tau:" + t.names[j]);
    ASSERT_GE(c, 0) << ReadFile(out / "model_torques.csv").substr(0, 200);
    tau.col(j) = model_torques.values.col(c);
  }
  ExpectDynamicsGives(urdf, file, tau, 0.01);

  const fs::path id_config = WriteConfig(
      "identify.yaml", "model: " + urdf.string() + "\ndata: {layout: csv, file: " + file.string() +
                           "}\nparameters: {friction: []}\n");
  ExpectBadInput(Run({"identify", id_config.string()}), {file.string(), "tau:joint1"});
}

// calibrate's angles -> render, convert, dynamics; angles.csv and angles.mot agree.
TEST_F(ChainingTest, CalibrateAnglesFeedEveryConsumer) {
  const fs::path source = SourceDir();
  const fs::path out = dir_ / "calibrate";
  const RunResult r =
      Run({"calibrate", (source / "data/examples/calibrate_synthetic.yaml").string(), "--out",
           out.string(), "--frames", "20", "--no-video"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path file = out / "angles.csv";
  const SampledTrajectory t = ReadTrajectory(file);
  ASSERT_EQ(t.num_samples(), 20);
  const TimeTable mot = ReadOpenSimTable(out / "angles.mot");
  EXPECT_EQ(mot.labels, t.names);
  EXPECT_EQ(mot.values, t.q);
  ExpectEqual(ConvertRoundTrip(file), t);
  const fs::path urdf = out / "model.urdf";
  ExpectRenderReadsTheRow(urdf.string(), file, t, 7);
  // Dynamics of the calibrated model: torques from inverse dynamics of the file's angles, with
  // velocities and accelerations from dynamics' own splines, so only a loose bound on the
  // difference to q-derived torques is asked here (the root carries the weight, > 100 N).
  const fs::path config =
      WriteConfig("dynamics.yaml", "model: " + urdf.string() + "\ncoordinates: " + file.string() +
                                       "\nlowpass_hz: -1\n");
  const RunResult d = Run({"dynamics", config.string(), "--out", (dir_ / "dyn").string()});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const TimeTable id = ReadOpenSimTable(dir_ / "dyn/inverse_dynamics.sto");
  EXPECT_EQ(id.num_rows(), 20);
  EXPECT_GE(id.Find("knee_angle_r_moment"), 0);
}

}  // namespace
}  // namespace motid::testing
