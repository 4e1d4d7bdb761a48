// Writes a synthesised motion-capture session of the bundled gait2354 skeleton: a static trial
// and a walking-on-the-spot trial as OpenSim-style TRC files (y-up lab, mm), from a subject whose
// segments differ from the generic model's (known scale factors) and whose markers sit off their
// nominal places, with 1 mm noise and gaps. data/examples/synthetic_mocap/ holds its output; the
// demo calibrates it when the real subject01 data are absent.
//   motid_synthesize_mocap MODEL.urdf MARKERS.yaml OUT_DIR
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "motid/calib/skeleton.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/io/marker_set.h"
#include "motid/io/trc.h"
#include "motid/model/urdf.h"

namespace motid {
namespace {

/// The subject's segment scales relative to the generic model (uniform per link).
constexpr std::pair<const char*, double> kScales[] = {
    {"pelvis", 1.04},  {"femur_r", 1.07}, {"femur_l", 1.06},
    {"tibia_r", 1.05}, {"tibia_l", 1.05}, {"torso", 0.97},
};

VectorX Pose(const Model& model, double t, double amplitude) {
  VectorX q = VectorX::Zero(model.nv());
  const auto v = [&](const char* joint) { return model.link(model.FindJoint(joint)).idx_v; };
  q[v("ground_pelvis")] = 0.3 * t;   // forward, along the lab's x
  q[v("ground_pelvis") + 1] = 0.97;  // pelvis height (the lab's y)
  q[v("hip_r") + 2] = amplitude * std::sin(5.0 * t);
  q[v("hip_l") + 2] = -amplitude * std::sin(5.0 * t);
  q[v("hip_r")] = 0.2 * amplitude * std::cos(5.0 * t);
  q[v("hip_l")] = -0.2 * amplitude * std::cos(5.0 * t);
  q[v("knee_angle_r")] = -amplitude * (1.0 + std::sin(5.0 * t + 1.0));
  q[v("knee_angle_l")] = -amplitude * (1.0 - std::sin(5.0 * t + 1.0));
  q[v("ankle_angle_r")] = 0.4 * amplitude * std::sin(5.0 * t + 2.0);
  q[v("ankle_angle_l")] = -0.4 * amplitude * std::sin(5.0 * t + 2.0);
  q[v("back") + 2] = 0.15 * amplitude * std::sin(2.5 * t);
  return q;
}

void WriteTrial(const Model& model, const MarkerSet& markers, const std::filesystem::path& path,
                int frames, double amplitude, bool gaps, std::mt19937_64* rng) {
  std::normal_distribution<double> noise(0.0, 0.001);
  MarkerTrajectories trc;
  for (const Marker& m : markers.markers) trc.labels.push_back(m.name);
  trc.rate = 60.0;
  trc.source_units = LengthUnit::kMillimetre;
  trc.time.resize(frames);
  trc.frame_numbers.resize(frames);
  trc.positions.resize(frames, 3 * markers.size());
  Data data(model);
  for (int f = 0; f < frames; ++f) {
    trc.time[f] = f / trc.rate;
    trc.frame_numbers[f] = f + 1;
    ComputeForwardKinematics(model, Pose(model, trc.time[f], amplitude), &data);
    for (int m = 0; m < markers.size(); ++m) {
      const Transform& A = data.pose[model.FindLink(markers.markers[m].link)];
      const Vector3 w = A.p + A.R * markers.markers[m].offset;
      // The model's world (z up) to the lab (y up): the inverse of (x, y, z) -> (x, -z, y).
      Vector3 lab(w.x(), w.z(), -w.y());
      for (int k = 0; k < 3; ++k) lab[k] += noise(*rng);
      trc.positions.block<1, 3>(f, 3 * m) = lab.transpose();
      if (gaps && (f + 7 * m) % 23 == 0) trc.positions.block<1, 3>(f, 3 * m).setConstant(NAN);
    }
  }
  TrcWriteOptions options;
  options.significant_digits = 7;  // 1 um at 1 m, below the noise
  options.missing_as_empty = true;
  WriteTrc(path, trc, options);
}

int Main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: motid_synthesize_mocap MODEL.urdf MARKERS.yaml OUT_DIR\n";
    return 2;
  }
  const Model generic = ReadUrdf(argv[1]);
  const MarkerSet generic_markers = ReadMarkerSet(argv[2]);
  const Skeleton skeleton(generic, generic_markers);
  SkeletonGeometry subject = SkeletonGeometry::Nominal(generic.num_links(), generic_markers.size());
  for (const auto& [link, s] : kScales) subject.scale[generic.FindLink(link)].setConstant(s);
  // Markers of technical clusters sit up to 1 cm away from where the generic set puts them.
  std::mt19937_64 rng(2354);
  std::uniform_real_distribution<double> shift(-0.01, 0.01);
  for (int m = 0; m < generic_markers.size(); ++m)
    subject.marker_offset[m] = Vector3(shift(rng), shift(rng), shift(rng));
  const Model model = skeleton.ScaledModel(subject);
  const MarkerSet markers = skeleton.ScaledMarkers(subject);
  const std::filesystem::path out(argv[3]);
  std::filesystem::create_directories(out);
  WriteTrial(model, markers, out / "static.trc", 30, 0.0, false, &rng);
  WriteTrial(model, markers, out / "walk.trc", 90, 0.45, true, &rng);
  std::cerr << "wrote " << (out / "static.trc").string() << " and " << (out / "walk.trc").string()
            << '\n';
  return 0;
}

}  // namespace
}  // namespace motid

int main(int argc, char** argv) {
  try {
    return motid::Main(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "motid_synthesize_mocap: error: " << e.what() << '\n';
    return 1;
  }
}
