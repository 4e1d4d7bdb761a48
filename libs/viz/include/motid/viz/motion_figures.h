// The figures of an optimized motion (the paper's Figs. 3 and 4): snapshots of the model with the
// end-effector path and the point targets, and the joint torques with their limits.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "motid/model/model.h"
#include "motid/viz/camera.h"

namespace motid {

/// Choices for WriteMotionFigures().
struct MotionFigureOptions {
  int num_snapshots = 9;                          ///< >= 2, evenly spaced over the motion
  int end_effector_link = -1;                     ///< whose path is drawn; -1: the last link
  Vector3 end_effector_offset = Vector3::Zero();  ///< in the link frame [m]
  std::vector<Vector3> targets;                   ///< world points drawn as targets [m]
  VectorX torque_limits;  ///< nv, |tau| limits drawn as lines; 0 (or empty): none
  FramingOptions framing;
  std::vector<int> torque_plot_joints;  ///< links with a torque_<joint>.png; empty: the first
};

/// Writes snapshots.png, torques.png (every moving joint) and torque_<joint>.png (the chosen
/// joints) into `dir`, for the motion q (K x nv) with torques tau (K x nv) at `times` (K). The
/// snapshots carry a title and the time of each. Returns the names of the torque_<joint>.png
/// files it wrote.
std::vector<std::string> WriteMotionFigures(const std::filesystem::path& dir, const Model& model,
                                            const VectorX& times, const MatrixX& q,
                                            const MatrixX& tau, const MotionFigureOptions& options);

}  // namespace motid
