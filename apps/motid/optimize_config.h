// The config of `motid optimize` (docs/apps.md): the request it resolves to, and its parser, which
// names the file, line and key path of every bad value.
#pragma once

#include <string>
#include <vector>

#include "common.h"
#include "motid/bspline/bspline_trajectory.h"
#include "motid/motion/solver.h"
#include "motid/viz/camera.h"

namespace motid::app {

struct Waypoint {
  double time = 0.0;
  VectorX q;
};

struct OutputSettings {
  int num_snapshots = 9;
  int end_effector_link = -1;  ///< -1: the link of the first timed point target
  Vector3 end_effector_offset = Vector3::Zero();
  FramingOptions framing;
  std::vector<int> torque_plot_joints;  ///< link indices; empty: the first moving joint
};

struct OptimizeRequest {
  std::string config_path;
  std::string model_spec;
  Model model;
  BSplineOptions spline;
  bool free_start = false, free_end = false;
  std::vector<Waypoint> guess;
  double step = 0.001, coarse_step = 0.0;
  std::vector<Term> terms;
  std::vector<std::vector<double>> bound_scales;
  MotionProblemOptions problem_options;
  MotionSolverOptions step_solver, final_solver;
  int progress_every = 0;  ///< 0: throttled progress lines; N: a line every N iterations
  OutputSettings output;
  std::string out_dir;
};

/// The command line of `motid optimize`; its options override the config.
struct OptimizeArgs {
  CommonOptions common;
  std::string gradient;
  int max_iterations = -1;
  int threads = -1;  ///< >= 0: overrides solver.threads (0: all cores)
};

/// Reads and checks the config named by `args` (motid::Error naming file, line and key path).
OptimizeRequest ResolveOptimizeRequest(const OptimizeArgs& args);

/// "joint1" for a 1-DOF joint, "joint1[2]" for coordinate 2 of a multi-DOF one.
std::string CoordinateName(const Model& model, int coordinate);

}  // namespace motid::app
