#include "simulated_mocap.h"

#include <cmath>
#include <limits>

#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"

namespace motid::testing {

VectorX GaitPose(const Model& model, const GaitMotion& m, double t, double amplitude) {
  VectorX q = VectorX::Zero(model.nv());
  const auto v = [&](const char* joint) { return model.link(model.FindJoint(joint)).idx_v; };
  const double w = m.frequency;
  q[v("ground_pelvis")] = m.forward_speed * t;
  q[v("ground_pelvis") + 1] = m.pelvis_height;
  q[v("hip_r") + 2] = amplitude * std::sin(w * t);  // flexion about z
  q[v("hip_l") + 2] = -amplitude * std::sin(w * t);
  q[v("hip_r")] = m.adduction_right * amplitude * std::cos(5.0 * t);  // adduction about x
  if (m.adduction_left != 0.0) q[v("hip_l")] = m.adduction_left * amplitude * std::cos(5.0 * t);
  q[v("knee_angle_r")] = -amplitude * (1.0 + std::sin(w * t + 1.0));
  q[v("knee_angle_l")] = -amplitude * (1.0 - std::sin(w * t + 1.0));
  q[v("ankle_angle_r")] = m.ankle * amplitude * std::sin(w * t + 2.0);
  q[v("ankle_angle_l")] = -m.ankle * amplitude * std::sin(w * t + 2.0);
  q[v("back") + 2] = m.back * amplitude * std::sin(m.back_frequency * t);
  return q;
}

MarkerTrajectories SimulateMarkerTrial(const Model& model, const MarkerSet& markers,
                                       const GaitMotion& motion,
                                       const SimulatedTrialOptions& options, std::mt19937_64* rng,
                                       int* missing) {
  std::normal_distribution<double> noise(0.0, options.noise > 0.0 ? options.noise : 1.0);
  MarkerTrajectories trc;
  for (const Marker& m : markers.markers) trc.labels.push_back(m.name);
  trc.rate = options.rate;
  trc.time.resize(options.frames);
  trc.frame_numbers.resize(options.frames);
  trc.positions.resize(options.frames, 3 * markers.size());
  Data data(model);
  for (int f = 0; f < options.frames; ++f) {
    trc.time[f] = f / trc.rate;
    trc.frame_numbers[f] = f + 1;
    ComputeForwardKinematics(model, GaitPose(model, motion, trc.time[f], options.amplitude), &data);
    for (int m = 0; m < markers.size(); ++m) {
      const Transform& A = data.pose[model.FindLink(markers.markers[m].link)];
      const Vector3 w = A.p + A.R * markers.markers[m].offset;
      // The model's world (z up) to the lab (y up): the inverse of (x, y, z) -> (x, -z, y).
      Vector3 lab(w.x(), w.z(), -w.y());
      if (options.noise > 0.0)
        for (int k = 0; k < 3; ++k) lab[k] += noise(*rng);
      trc.positions.block<1, 3>(f, 3 * m) = lab.transpose();
      if (options.gap_period > 0 && (f + options.gap_marker_stride * m) % options.gap_period == 0) {
        trc.positions.block<1, 3>(f, 3 * m).setConstant(std::numeric_limits<double>::quiet_NaN());
        if (missing) ++*missing;
      }
    }
  }
  return trc;
}

}  // namespace motid::testing
