// Writes a synthesised motion-capture session of the bundled gait2354 skeleton: a static trial
// and a walking-on-the-spot trial as OpenSim-style TRC files (y-up lab, mm), from a subject whose
// segments differ from the generic model's (known scale factors) and whose markers sit off their
// nominal places, with 1 mm noise and gaps. data/examples/synthetic_mocap/ holds its output; the
// demo calibrates it when the real subject01 data are absent.
//   motid_synthesize_mocap MODEL.urdf MARKERS.yaml OUT_DIR
#include <exception>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "motid/calib/skeleton.h"
#include "motid/io/marker_set.h"
#include "motid/io/trc.h"
#include "motid/model/urdf.h"
#include "simulated_mocap.h"

namespace motid {
namespace {

/// The subject's segment scales relative to the generic model (uniform per link).
constexpr std::pair<const char*, double> kScales[] = {
    {"pelvis", 1.04},  {"femur_r", 1.07}, {"femur_l", 1.06},
    {"tibia_r", 1.05}, {"tibia_l", 1.05}, {"torso", 0.97},
};

void WriteTrial(const Model& model, const MarkerSet& markers, const std::filesystem::path& path,
                int frames, double amplitude, bool gaps, std::mt19937_64* rng) {
  testing::SimulatedTrialOptions options;
  options.frames = frames;
  options.amplitude = amplitude;
  options.noise = 0.001;
  options.gap_period = gaps ? 23 : 0;
  options.gap_marker_stride = 7;
  MarkerTrajectories trc =
      testing::SimulateMarkerTrial(model, markers, testing::GaitMotion{}, options, rng);
  trc.source_units = LengthUnit::kMillimetre;
  TrcWriteOptions write;
  write.significant_digits = 7;  // 1 um at 1 m, below the noise
  write.missing_as_empty = true;
  WriteTrc(path, trc, write);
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
