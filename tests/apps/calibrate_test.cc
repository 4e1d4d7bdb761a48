// App tests of `motid calibrate` on simulated motion capture and the shared subject01 trials.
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
#include "simulated_mocap.h"

namespace motid::testing {
namespace {

namespace fs = std::filesystem;

/// The bundled gait2354 skeleton walking on the spot: markers of the model at known poses, in
/// a y-up lab as OpenSim's TRC files, with gaps, written as static.trc and walk.trc.
struct SimulatedMocap {
  std::string root = std::getenv("MOTID_SOURCE_DIR") ? std::getenv("MOTID_SOURCE_DIR") : ".";
  std::string urdf = root + "/data/models/gait2354.urdf";
  std::string marker_yaml = root + "/data/models/gait2354_markers.yaml";
  Model model = ReadUrdf(urdf);
  MarkerSet markers = ReadMarkerSet(marker_yaml);
  int missing = 0;  ///< samples left out of walk.trc

  // Walking on the spot, faster than the example data of tools/synthesize_mocap; no noise.
  static GaitMotion Motion() {
    GaitMotion m;
    m.forward_speed = 0.6;
    m.pelvis_height = 0.93;
    m.frequency = 6.0;
    m.adduction_right = 0.3;
    m.adduction_left = 0.0;
    m.ankle = 0.5;
    m.back = 0.2;
    m.back_frequency = 3.0;
    return m;
  }

  void WriteTrial(const fs::path& path, int frames, double amplitude, bool gaps) {
    SimulatedTrialOptions options;
    options.frames = frames;
    options.amplitude = amplitude;
    options.gap_period = gaps ? 17 : 0;
    options.gap_marker_stride = 3;
    WriteTrc(path, SimulateMarkerTrial(model, markers, Motion(), options, nullptr, &missing));
  }

  std::string Config(const std::string& extra = "") const {
    return "model: " + urdf + "\nmarker_set: " + marker_yaml +
           "\nlab_up: y\n"
           "static: {file: static.trc, calibration_frames: 3}\n"
           "motion: {file: walk.trc, calibration_frames: 6}\n"
           "coordinate_tasks:\n"
           "  subtalar_angle_r: {value: 0, weight: 1000}\n"
           "  subtalar_angle_l: {value: 0, weight: 1000}\n"
           "  mtp_angle_r: {value: 0, weight: 1000}\n"
           "  mtp_angle_l: {value: 0, weight: 1000}\n"
           "geometry:\n"
           "  scale: {mode: uniform, links: [pelvis, femur_r, femur_l, tibia_r, tibia_l], "
           "sigma: 0.2}\n"
           "  marker_offsets: {markers: all, bound: 0.05, sigma: 0.02}\n"
           "video: {every: 10, width: 320, height: 240}\n" +
           extra;
  }
};

TEST_F(AppTest, CalibrateASimulatedTrialRecoversTheModel) {
  SimulatedMocap mocap;
  mocap.WriteTrial(dir_ / "static.trc", 10, 0.0, false);
  mocap.WriteTrial(dir_ / "walk.trc", 40, 0.5, true);
  const fs::path config = WriteConfig("calibrate.yaml", mocap.Config());
  const fs::path out = dir_ / "out";
  const RunResult r = Run({"calibrate", config.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("mean frame RMS"), std::string::npos) << r.out;

  const YAML::Node summary = YAML::LoadFile((out / "summary.json").string());
  EXPECT_EQ(summary["frames"].as<int>(), 40);
  // Exact markers of the model itself: the fit is exact to the TRC's rounding (12 digits in mm).
  EXPECT_LT(summary["mean_frame_rms_m"].as<double>(), 1e-5);
  EXPECT_LT(summary["mean_frame_max_m"].as<double>(), 1e-5);
  EXPECT_GT(summary["ik_frames_per_second"].as<double>(), 0.0);
  EXPECT_GE(summary["calibration_wall_time_s"].as<double>(), 0.0);
  for (const char* link : {"pelvis", "femur_r", "tibia_l"}) {
    ASSERT_TRUE(summary["scale"][link]) << link;
    EXPECT_NEAR(summary["scale"][link][0].as<double>(), 1.0, 1e-4) << link;
  }

  // One row per frame and marker, blank where the marker is missing.
  const std::string markers_csv = ReadFile(out / "markers.csv");
  EXPECT_EQ(CountLines(markers_csv), 1 + 40 * mocap.markers.size());
  int blank = 0;
  std::istringstream lines(markers_csv);
  for (std::string line; std::getline(lines, line);) blank += !line.empty() && line.back() == ',';
  EXPECT_EQ(blank, mocap.missing);
  EXPECT_EQ(CountLines(ReadFile(out / "frames.csv")), 41);
  for (const char* file : {"model.urdf", "markers.yaml", "angles.mot", "angles.csv", "geometry.csv",
                           "marker_summary.csv", "residuals.png"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  bool video = false;
  for (const auto& entry : fs::directory_iterator(out))
    video = video || entry.path().filename().string().rfind("skeleton", 0) == 0;
  EXPECT_TRUE(video);

  // The calibrated model reads back, with the marker set, as a model of the same tree.
  const Model calibrated = ReadUrdf((out / "model.urdf").string());
  EXPECT_EQ(calibrated.nv(), mocap.model.nv());
  EXPECT_EQ(ReadMarkerSet(out / "markers.yaml").size(), mocap.markers.size());
}

TEST_F(AppTest, CalibrateBadInputIsNamed) {
  SimulatedMocap mocap;
  mocap.WriteTrial(dir_ / "static.trc", 3, 0.0, false);
  mocap.WriteTrial(dir_ / "walk.trc", 3, 0.5, false);
  ExpectBadInput(Run({"calibrate", WriteConfig("a.yaml", mocap.Config("colour: red\n")).string()}),
                 {"colour"});
  std::string c = mocap.Config();
  c.replace(c.find("walk.trc"), 8, "absent.trc");
  ExpectBadInput(Run({"calibrate", WriteConfig("b.yaml", c).string()}),
                 {"motion.file", "absent.trc"});
  c = mocap.Config();
  c.replace(c.find("calibration_frames: 6}"), 22,
            "calibration_frames: 6, marker_weights: {No.Such.Marker: 2}}");
  ExpectBadInput(Run({"calibrate", WriteConfig("c.yaml", c).string()}), {"No.Such.Marker"});
  ExpectBadInput(
      Run({"calibrate",
           WriteConfig("d.yaml", mocap.Config("marker_map: {RASI: R.ASIZ}\n")).string()}),
      {"marker_map", "R.ASIZ"});
  c = mocap.Config();
  c.replace(c.find("links: [pelvis"), 14, "links: [pelvic");
  ExpectBadInput(Run({"calibrate", WriteConfig("f.yaml", c).string()}),
                 {"geometry.scale.links", "pelvic"});
  // A built-in model is a model (docs/calibration.md): the markers of gait2354 are not on its
  // links, and that is the error, named once.
  c = mocap.Config();
  c.replace(c.find("model: "), c.find('\n') - c.find("model: "), "model: humanoid");
  const RunResult h = Run({"calibrate", WriteConfig("h.yaml", c).string()});
  ExpectBadInput(h, {"humanoid"});
  EXPECT_EQ(h.err.find("no such file"), std::string::npos) << h.err;
  // An absent marker set is named once.
  c = mocap.Config();
  c.replace(c.find("marker_set: "), c.find('\n', c.find("marker_set: ")) - c.find("marker_set: "),
            "marker_set: absent.yaml");
  const RunResult m = Run({"calibrate", WriteConfig("m.yaml", c).string()});
  ExpectBadInput(m, {"marker_set", "absent.yaml"});
  EXPECT_EQ(m.err.find("marker_set: "), m.err.rfind("marker_set: ")) << m.err;
}

TEST_F(AppTest, CalibrateSubject01BeatsOpenSim) {
  MOTID_SHARED_DATA_OR_SKIP(data, "data/mocap/opensim-gait2354-subject01/subject01_walk1.trc");
  const fs::path out = dir_ / "subject01";
  // The first 12 frames of 0.4-1.6 s, calibrated on the static trial and those frames.
  const RunResult r =
      Run({"calibrate", (fs::path(SourceDir()) / "data/examples/calibrate_subject01.yaml").string(),
           "--out", out.string(), "--frames", "12", "--no-video"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const YAML::Node summary = YAML::LoadFile((out / "summary.json").string());
  EXPECT_EQ(summary["frames"].as<int>(), 12);
  // OpenSim's Scale + IK on these frames: frame RMS 2.15-2.27 cm, lower body 1.17-1.43 cm
  // (reference/ik_marker_errors_recomputed.csv).
  EXPECT_LT(summary["mean_frame_rms_m"].as<double>(), 0.0215);
  EXPECT_LT(summary["mean_lower_body_rms_m"].as<double>(), 0.0117);
  EXPECT_EQ(summary["underdetermined_frames"].as<int>(), 0);
}

}  // namespace
}  // namespace motid::testing
