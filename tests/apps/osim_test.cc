// App tests of OpenSim models (.osim) in the model subcommands: data/models/leg4.osim (a leg
// with a coupled knee, no ../shared needed) and OpenSim's gait2354 models from ../shared, and the
// IK-only `motid calibrate` against OpenSim's own IK result.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "app_runner.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trc.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/osim.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

std::string Leg4() { return SourceDir() + "/data/models/leg4.osim"; }

// A smooth motion of leg4's coordinates (pelvis_tilt, pelvis_tx, pelvis_ty, hip_flexion,
// knee_angle, ankle_angle) inside their ranges.
VectorX Leg4Pose(double t) {
  VectorX q(6);
  q << 0.1 * std::sin(2.0 * t), 0.6 * t, 0.95 + 0.02 * std::sin(6.0 * t), 0.5 * std::sin(3.0 * t),
      -0.7 - 0.5 * std::sin(3.0 * t + 0.5), 0.25 * std::sin(3.0 * t + 1.0);
  return q;
}

// leg4's markers along Leg4Pose at 100 Hz, written as a TRC (OpenSim's lab frame is the model's).
void WriteLeg4Trial(const fs::path& path, int frames, std::vector<VectorX>* poses) {
  const OsimModel m = ReadOsim(Leg4());
  Data d(m.model);
  MarkerTrajectories trc;
  for (const OsimMarker& mk : m.markers) trc.labels.push_back(mk.name);
  trc.rate = 100.0;
  trc.time.resize(frames);
  trc.positions.resize(frames, 3 * static_cast<int>(m.markers.size()));
  for (int f = 0; f < frames; ++f) {
    trc.time[f] = 0.01 * f;
    const VectorX q = Leg4Pose(trc.time[f]);
    poses->push_back(q);
    ComputeForwardKinematics(m.model, q, &d);
    for (std::size_t k = 0; k < m.markers.size(); ++k) {
      const Transform& A = d.pose[m.model.FindLink(m.markers[k].link)];
      trc.positions.block<1, 3>(f, 3 * static_cast<int>(k)) =
          (A.R * m.markers[k].location + A.p).transpose();
    }
  }
  WriteTrc(path, trc);
}

TEST_F(AppTest, OsimModelInEvalNamesOpenSimCoordinatesAndMatchesTheLibrary) {
  const OsimModel m = ReadOsim(Leg4());
  ASSERT_EQ(m.model.nv(), 6);
  const VectorX q = Leg4Pose(0.3), qd = SampleState(6, 0.7, 0.2), qdd = SampleState(6, 1.3, 0.9);
  const RunResult r = Run({"eval", "--model", Leg4(), "--q", Join(q), "--qd", Join(qd), "--qdd",
                           Join(qdd), "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node j = YAML::Load(r.out);
  Data d(m.model);
  const VectorX tau = ComputeInverseDynamics(m.model, q, qd, qdd, &d);
  const VectorX got = ToVector(j["tau"]);
  ASSERT_EQ(got.size(), 6);
  EXPECT_LT((got - tau).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + tau.norm()));
  // q's entries are OpenSim's coordinates.
  const std::vector<std::string> expected = {"pelvis_tilt", "pelvis_tx",  "pelvis_ty",
                                             "hip_flexion", "knee_angle", "ankle_angle"};
  EXPECT_EQ(j["model"]["coordinates"].as<std::vector<std::string>>(), expected);
  EXPECT_EQ(CoordinateNames(m.model), expected);
}

TEST_F(AppTest, OsimModelInJacobianAndRender) {
  const VectorX q = Leg4Pose(0.4);
  const RunResult r = Run({"jacobian", "--model", Leg4(), "--q", Join(q), "--of", "link-motion",
                           "--link", "foot", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("knee_angle"), std::string::npos) << r.out;
  const fs::path png = dir_ / "leg.png";
  const RunResult p = Run({"render", "--model", Leg4(), "--q", Join(q), "--output", png.string()});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_GT(fs::file_size(png), 1000u);
  ExpectBadInput(Run({"eval", "--model", (dir_ / "none.osim").string()}), {"--model", "none.osim"});
  const fs::path bad = WriteConfig("bad.osim", "<OpenSimDocument Version=\"40000\"><Model>\n");
  ExpectBadInput(Run({"eval", "--model", bad.string()}), {"--model", "bad.osim"});
}

// identify and excite on an .osim model: a simulated run of leg4 (inverse dynamics plus viscous
// friction) with columns named by OpenSim's coordinates is fitted; an exciting trajectory is
// designed in the model's coordinates.
TEST_F(AppTest, OsimModelInIdentifyAndExcite) {
  const OsimModel m = ReadOsim(Leg4());
  const int nv = m.model.nv();
  const std::vector<std::string> names = CoordinateNames(m.model);
  std::ofstream csv(dir_ / "run.csv");
  csv << "time";
  for (const char* prefix : {"q:", "qd:", "tau:"})
    for (const std::string& n : names) csv << "," << prefix << n;
  csv << "\n";
  csv.precision(17);
  Data d(m.model);
  for (int k = 0; k < 800; ++k) {
    const double t = 0.01 * k;
    const double h = 1e-4;  // the pose's time derivatives by central differences
    const VectorX q = Leg4Pose(t), qd = (Leg4Pose(t + h) - Leg4Pose(t - h)) / (2.0 * h),
                  qdd = (Leg4Pose(t + h) - 2.0 * q + Leg4Pose(t - h)) / (h * h);
    const VectorX tau = ComputeInverseDynamics(m.model, q, qd, qdd, &d) + 0.3 * qd;
    csv << t;
    for (const VectorX* v : {&q, &qd, &tau})
      for (int j = 0; j < nv; ++j) csv << "," << (*v)[j];
    csv << "\n";
  }
  csv.close();
  const fs::path config =
      WriteConfig("identify.yaml", "model: " + Leg4() +
                                       "\ndata: {layout: csv, file: run.csv}\n"
                                       "parameters: {friction: [viscous]}\n"
                                       "method: ols\nvalidation_fraction: 0.2\n");
  const fs::path out = dir_ / "id";
  const RunResult r = Run({"identify", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node report = YAML::LoadFile((out / "report.json").string());
  EXPECT_LT(report["relative_error"].as<double>(), 0.01);
  ASSERT_EQ(report["validation_rms_per_joint"].size(), static_cast<std::size_t>(nv));
  // The identified model keeps the coupled knee: written as .osim, with OpenSim's names.
  const OsimModel identified = ReadOsim(out / "identified.osim");
  EXPECT_EQ(CoordinateNames(identified.model), names);
  // excite designs 1-DOF joints: the three-coordinate pelvis is refused clearly; with the pelvis
  // welded to the ground (the frames of its joint kept) the leg's coupled knee is designed.
  const std::string excite =
      "\nparameters: {friction: [viscous]}\n"
      "trajectory: {kind: fourier, duration: 4, harmonics: 2, start_position: [0.2, -0.6, 0]}\n"
      "limits: {qd_max: 2}\n"
      "criterion: {kind: condition_number, rate_hz: 10}\n"
      "solver: {starts: 1, max_iterations: 5, initial_penalty: 1.0e+4}\n"
      "output: {rate_hz: 20, check_rate_hz: 40}\n";
  ExpectBadInput(Run({"excite", WriteConfig("a.yaml", "model: " + Leg4() + excite).string()}),
                 {"model", "ground_pelvis", "1-DOF"});
  std::string xml = ReadFile(Leg4());
  const std::size_t a = xml.find("<CustomJoint name=\"ground_pelvis\">");
  const std::size_t b = xml.find("</CustomJoint>", a) + std::string("</CustomJoint>").size();
  const std::size_t f0 = xml.find("<socket_parent_frame>", a), f1 = xml.find("</frames>", a) + 9;
  ASSERT_TRUE(a != std::string::npos && f0 < f1 && f1 < b);
  xml = xml.substr(0, a) + "<WeldJoint name=\"ground_pelvis\">" + xml.substr(f0, f1 - f0) +
        "</WeldJoint>" + xml.substr(b);
  const fs::path fixed = WriteConfig("leg3.osim", xml);
  const fs::path eo = dir_ / "excite";
  const RunResult e =
      Run({"excite", WriteConfig("b.yaml", "model: " + fixed.string() + excite).string(), "--out",
           eo.string()});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(ReadFile(eo / "trajectory.csv").find("knee_angle"), std::string::npos);
}

// Noise-free markers of a known motion: the IK-only calibrate recovers it and writes it as OpenSim
// does (degrees for angles, metres for translations, OpenSim's names).
TEST_F(AppTest, CalibrateIkOnlyOnAnOsimModelRecoversAKnownMotion) {
  std::vector<VectorX> poses;
  WriteLeg4Trial(dir_ / "walk.trc", 60, &poses);
  const fs::path config =
      WriteConfig("ik.yaml", "model: " + Leg4() +
                                 "\nmotion: {file: walk.trc, time: [0.1, 0.5]}\n"
                                 "motion_weights_note: x\n");
  ExpectBadInput(Run({"calibrate", config.string()}), {"motion_weights_note"});
  const fs::path good =
      WriteConfig("ik2.yaml", "model: " + Leg4() +
                                  "\nmotion:\n  file: walk.trc\n  time: [0.1, 0.5]\n"
                                  "  marker_weights: {default: 1, Heel: 10}\n");
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"calibrate", good.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames/s"), std::string::npos) << r.out;
  const TimeTable mot = ReadOpenSimTable(out / "angles.mot");
  EXPECT_TRUE(mot.in_degrees);
  ASSERT_EQ(mot.num_rows(), 41);
  const OsimModel m = ReadOsim(Leg4());
  const std::vector<bool> angular = AngularCoordinates(m.model);
  for (const OsimCoordinate& c : m.coordinates) {
    const int col = mot.Find(c.name);
    ASSERT_GE(col, 0) << c.name;
    const double scale = angular[c.index] ? 180.0 / std::numbers::pi : 1.0;
    for (int f = 0; f < mot.num_rows(); ++f) {
      const double truth = scale * poses[f + 10][c.index];
      EXPECT_NEAR(mot.values(f, col), truth, angular[c.index] ? 1e-4 : 1e-6)
          << c.name << " frame " << f;
    }
  }
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  EXPECT_EQ(s["mode"].as<std::string>(), "ik");
  EXPECT_EQ(s["frames"].as<int>(), 41);
  EXPECT_EQ(s["frame_rms_m"].size(), 41u);
  EXPECT_LT(s["max_frame_rms_m"].as<double>(), 1e-5);
  EXPECT_GT(s["ik_frames_per_second"].as<double>(), 0.0);
  EXPECT_EQ(s["markers"].size(), m.markers.size());
  // The model written back reads as the same model.
  const OsimModel back = ReadOsim(out / "model.osim");
  EXPECT_EQ(CoordinateNames(back.model), CoordinateNames(m.model));
  ASSERT_EQ(back.markers.size(), m.markers.size());
  // The angles feed motid dynamics on the same model (degrees read from the .mot header).
  const fs::path dyn = WriteConfig(
      "dyn.yaml", "model: " + Leg4() + "\ncoordinates: " + (out / "angles.mot").string() + "\n");
  const RunResult dr = Run({"dynamics", dyn.string(), "--out", (dir_ / "dyn").string()});
  ASSERT_EQ(dr.exit_code, 0) << dr.err;
  EXPECT_TRUE(fs::exists(dir_ / "dyn/inverse_dynamics.sto"));
  // The calibration keys have no place next to an .osim model; an IK setup needs one.
  ExpectBadInput(
      Run({"calibrate",
           WriteConfig("g.yaml", "model: " + Leg4() +
                                     "\nmotion: {file: walk.trc}\ngeometry: {marker_noise: 0.01}\n")
               .string()}),
      {"geometry", ".osim"});
  ExpectBadInput(
      Run({"calibrate", WriteConfig("t.yaml", "model: " + Leg4() +
                                                  "\nmotion: {file: walk.trc}\n"
                                                  "coordinate_tasks: {knee: {weight: 1}}\n")
                            .string()}),
      {"coordinate_tasks.knee", "no coordinate"});
  ExpectBadInput(Run({"calibrate", WriteConfig("u.yaml", "model: " + SourceDir() +
                                                             "/data/models/gait2354.urdf\n"
                                                             "ik_setup: setup.xml\n")
                                       .string()}),
                 {"ik_setup", ".osim"});
}

// ---- OpenSim's gait2354 models (../shared) ----

std::optional<fs::path> Subject01(const std::string& file) {
  return SharedDataFile("data/mocap/opensim-gait2354-subject01/" + file);
}

TEST_F(AppTest, Gait2354OsimModelsInEvalJacobianAndRender) {
  int found = 0;
  for (const char* file : {"reference/subject01_simbody.osim", "gait2354_simbody.osim"}) {
    const std::optional<fs::path> path = Subject01(file);
    if (!path) continue;
    ++found;
    const OsimModel m = ReadOsim(*path);
    const VectorX q = DefaultCoordinates(m) + SampleState(m.model.nv(), 0.2, 0.4);
    const RunResult e = Run({"eval", "--model", path->string(), "--q", Join(q), "--qd",
                             Join(SampleState(m.model.nv(), 0.5, 0.1)), "--format", "json"});
    ASSERT_EQ(e.exit_code, 0) << file << ": " << e.err;
    Data d(m.model);
    const VectorX tau = ComputeInverseDynamics(m.model, q, SampleState(m.model.nv(), 0.5, 0.1),
                                               VectorX::Zero(m.model.nv()), &d);
    const VectorX got = ToVector(YAML::Load(e.out)["tau"]);
    ASSERT_EQ(got.size(), tau.size());
    EXPECT_LT((got - tau).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + tau.norm())) << file;
    const RunResult j = Run({"jacobian", "--model", path->string(), "--q", Join(q), "--of",
                             "link-motion", "--link", "calcn_r", "--format", "json"});
    ASSERT_EQ(j.exit_code, 0) << file << ": " << j.err;
    EXPECT_NE(j.out.find("knee_angle_r"), std::string::npos);
    const fs::path png = dir_ / (std::to_string(found) + ".png");
    const RunResult p =
        Run({"render", "--model", path->string(), "--q", Join(q), "--output", png.string()});
    ASSERT_EQ(p.exit_code, 0) << file << ": " << p.err;
    EXPECT_GT(fs::file_size(png), 1000u);
  }
  if (found == 0) GTEST_SKIP() << "shared gait2354 models not found (set MOTID_SHARED)";
}

// The bars of IK on OpenSim's scaled subject01 (walk1, 0.4-1.6 s, subject01_Setup_IK.xml): per
// coordinate RMS difference to OpenSim's subject01_walk1_ik.mot <= 0.5 deg (1 mm for the pelvis
// translations), per-frame marker RMS within 0.5 mm of OpenSim's in every frame.
TEST_F(AppTest, CalibrateIkOnlySubject01MatchesOpenSim) {
  const std::optional<fs::path> ref_mot = Subject01("reference/subject01_walk1_ik.mot");
  const std::optional<fs::path> ref_err = Subject01("reference/ik_marker_errors_recomputed.csv");
  if (!ref_mot || !ref_err || !Subject01("reference/subject01_simbody.osim"))
    GTEST_SKIP() << "shared subject01 data not found (set MOTID_SHARED)";
  const fs::path out = dir_ / "ik";
  const RunResult r = Run(
      {"calibrate", SourceDir() + "/data/examples/ik_subject01_osim.yaml", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const TimeTable mot = ReadOpenSimTable(out / "angles.mot");
  const TimeTable ref = ReadOpenSimTable(*ref_mot);
  ASSERT_TRUE(mot.in_degrees);
  ASSERT_TRUE(ref.in_degrees);
  ASSERT_EQ(mot.num_rows(), ref.num_rows());
  const OsimModel model = ReadOsim(*Subject01("reference/subject01_simbody.osim"));
  const std::vector<bool> angular = AngularCoordinates(model.model);
  std::cout << "coordinate            RMS difference to OpenSim\n";
  for (const OsimCoordinate& c : model.coordinates) {
    const int a = mot.Find(c.name), b = ref.Find(c.name);
    ASSERT_GE(a, 0) << c.name;
    ASSERT_GE(b, 0) << c.name;
    double sum = 0.0;
    for (int f = 0; f < ref.num_rows(); ++f) {
      EXPECT_NEAR(mot.time[f], ref.time[f], 1e-3);
      sum += std::pow(mot.values(f, a) - ref.values(f, b), 2);
    }
    const double rms = std::sqrt(sum / ref.num_rows());
    std::cout << std::setw(20) << c.name << "  " << (angular[c.index] ? rms : 1e3 * rms)
              << (angular[c.index] ? " deg\n" : " mm\n");
    EXPECT_LE(rms, angular[c.index] ? 0.5 : 1e-3) << c.name;
  }
  // Per-frame marker RMS against the one recomputed from OpenSim's solution.
  const YAML::Node s = YAML::LoadFile((out / "summary.json").string());
  const VectorX rms = ToVector(s["frame_rms_m"]), time = ToVector(s["time_s"]);
  std::ifstream csv(*ref_err);
  std::string line;
  std::getline(csv, line);  // time_s, total_squared_error_m2, marker_error_RMS_m, ...
  int f = 0;
  double worst = 0.0;
  while (std::getline(csv, line) && f < rms.size()) {
    std::istringstream row(line);
    std::string t, total, e;
    std::getline(row, t, ',');
    std::getline(row, total, ',');
    std::getline(row, e, ',');
    EXPECT_NEAR(std::stod(t), time[f], 1e-3);
    worst = std::max(worst, std::abs(rms[f] - std::stod(e)));
    EXPECT_LE(std::abs(rms[f] - std::stod(e)), 5e-4) << "frame " << f;
    ++f;
  }
  EXPECT_EQ(f, rms.size());
  std::cout << "per-frame marker RMS within " << 1e3 * worst << " mm of OpenSim's; "
            << s["ik_frames_per_second"].as<double>() << " frames/s\n";
  EXPECT_GT(s["ik_frames_per_second"].as<double>(), 0.0);
  // The written model reads back with the same coordinates and markers.
  const OsimModel back = ReadOsim(out / "model.osim");
  EXPECT_EQ(CoordinateNames(back.model), CoordinateNames(model.model));
  EXPECT_EQ(back.markers.size(), model.markers.size());
}

}  // namespace
}  // namespace motid::testing
