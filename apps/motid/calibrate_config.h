// The keys of `motid calibrate` (docs/calibration.md): the request read from the config and the
// command line.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common.h"
#include "motid/calib/calibration.h"
#include "motid/calib/inverse_kinematics.h"
#include "motid/io/marker_set.h"
#include "motid/model/model.h"

namespace motid::app {

struct CalibrateArgs {
  CommonOptions common;
  // Overrides of config keys as given (empty: not given), checked by the config layer.
  std::string max_frames;  ///< max_frames
  std::string threads;     ///< ik.threads
  bool no_video = false;
};

/// A marker trial named in the config.
struct TrialSpec {
  std::filesystem::path file;
  std::string where;            // config location, for messages
  std::optional<VectorX> time;  // [start, end]
  int calibration_frames = 0;   // frames sampled for the calibration
  VectorX weights;              // per marker of the skeleton
};

/// A validated `motid calibrate` request.
struct CalibrateRequest {
  Model model;
  MarkerSet markers;
  std::map<std::string, std::string> marker_map;
  char lab_up = 'z';
  std::optional<TrialSpec> static_trial;
  TrialSpec motion;
  std::vector<CoordinateTask> tasks;
  std::vector<GeometryParameter> parameters;
  double marker_noise = 0.01;
  double robust_loss = 0.0;
  IkOptions ik;
  int calibration_iterations = 100;
  std::set<std::string> upper_body;  // markers left out of the lower-body summary
  int max_frames = 0;                ///< only the first frames of the motion's time range; 0: all
  int video_every = 1;
  int video_width = 960, video_height = 720;
  double video_fps = 30.0;
  bool video = true;
};

/// Reads and checks the config named by `args` (motid::Error naming file, line and key path).
CalibrateRequest ReadCalibrateRequest(const CalibrateArgs& args);

}  // namespace motid::app
