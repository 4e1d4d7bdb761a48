#include "calibrate_command.h"

#include "calibrate_config.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/calib/calibrate_subject.h"
#include "motid/calib/calibrate_summary.h"
#include "motid/calib/calibration.h"
#include "motid/calib/inverse_kinematics.h"
#include "motid/calib/skeleton.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/json_writer.h"
#include "motid/core/progress.h"
#include "motid/io/c3d.h"
#include "motid/io/csv.h"
#include "motid/io/marker_file.h"
#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/number_format.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trajectory_file.h"
#include "motid/io/trc.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/urdf.h"
#include "motid/viz/camera.h"
#include "motid/viz/image.h"
#include "motid/viz/plot.h"
#include "motid/viz/render.h"
#include "motid/viz/video.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kName = "calibrate";
constexpr double kInf = std::numeric_limits<double>::infinity();

MarkerTrial LoadTrial(const TrialSpec& spec, const Skeleton& skeleton,
                      const std::map<std::string, std::string>& marker_map, char lab_up) {
  if (!IsMarkerFile(spec.file))
    throw Error(spec.where + ": " + spec.file.string() + ": expected a .trc or .c3d file");
  return MatchMarkerTrial(ReadMarkerFile(spec.file), skeleton,
                          {.marker_map = marker_map,
                           .lab_up = lab_up,
                           .time = spec.time,
                           .where = spec.where + ": " + spec.file.string()});
}

// ---- results ----

std::string Cell(double x) { return std::isfinite(x) ? FormatShortest(x) : std::string(); }

void WriteVideo(const CalibrateRequest& r, const Model& model, const Skeleton& skeleton,
                const SkeletonGeometry& geometry, const MarkerTrial& trial, const IkResult& ik,
                const fs::path& out) {
  Data data(model);
  SkeletonWorkspace ws(skeleton);
  // The camera follows the subject: a box of fixed size about the model's pelvis in each frame,
  // as tall as the markers over the whole trial.
  double z_min = kInf, z_max = -kInf;
  for (int f = 0; f < trial.measured.rows(); ++f)
    for (int m = 0; m < skeleton.num_markers(); ++m) {
      const double z = trial.measured(f, 3 * m + 2);
      if (std::isfinite(z)) {
        z_min = std::min(z_min, z);
        z_max = std::max(z_max, z);
      }
    }
  if (!(z_min <= z_max)) {
    z_min = -1.0;
    z_max = 1.0;
  }
  FramingOptions framing;
  framing.width = r.video_width;
  framing.height = r.video_height;
  framing.view_direction = Vector3(0.45, -1.0, 0.3);
  const auto camera_at = [&](const Vector3& centre) {
    BoundingBox box;
    box.Extend(Vector3(centre.x() - 0.8, centre.y() - 0.8, z_min));
    box.Extend(Vector3(centre.x() + 0.8, centre.y() + 0.8, z_max));
    return FrameBox(box, framing);
  };
  const Camera first = camera_at(Vector3::Zero());
  RenderOptions options;
  options.ground_height = z_min;
  VideoOptions video;
  video.fps = r.video_fps;
  VideoWriter writer((out / "skeleton").string(), first.width, first.height, video);
  Image image;
  for (int f = 0; f < ik.q.rows(); f += r.video_every) {
    const VectorX q = ik.q.row(f).transpose();
    ComputeForwardKinematics(model, q, &data);
    ws.Compute(geometry, q.data());
    const Camera camera = camera_at(data.pose[0].p);
    std::vector<Vector3> model_markers, measured;
    for (int m = 0; m < skeleton.num_markers(); ++m) {
      if (!std::isfinite(ik.marker_error(f, m))) continue;
      model_markers.push_back(ws.marker(m));
      measured.push_back(trial.measured.block<1, 3>(f, 3 * m).transpose());
    }
    std::ostringstream text;
    text << "t = " << std::fixed << std::setprecision(3) << trial.time[f] << " s";
    options.text = text.str();
    RenderModel(model, data, model_markers, measured, camera, options, &image);
    writer.Write(image);
    // A still of the middle of the motion.
    if (f / r.video_every == (ik.q.rows() - 1) / r.video_every / 2)
      WritePng((out / "skeleton.png").string(), image);
  }
  writer.Close();
  Progress(kName, "wrote " + writer.Describe());
}

}  // namespace

CalibrateOutcome RunCalibration(const CalibrateRequest& r, int max_frames,
                                const std::function<void(const std::string&)>& progress,
                                ProgressReporter* reporter) {
  CalibrateOutcome o{Skeleton(r.model, r.markers), {}, {}, {}, {}};
  const Skeleton& skeleton = o.skeleton;
  const int M = skeleton.num_markers();
  std::optional<MarkerTrial> static_trial;
  if (r.static_trial) static_trial = LoadTrial(*r.static_trial, skeleton, r.marker_map, r.lab_up);
  MarkerTrial& motion = o.motion;
  motion = LoadTrial(r.motion, skeleton, r.marker_map, r.lab_up);
  if (max_frames > 0 && motion.time.size() > max_frames) {
    motion.time.conservativeResize(max_frames);
    motion.measured.conservativeResize(max_frames, Eigen::NoChange);
  }
  if (progress)
    progress(std::to_string(motion.time.size()) + " motion frames, " +
             std::to_string(motion.matched) + " of " + std::to_string(M) + " markers in " +
             r.motion.file.filename().string());

  CalibrateSubjectOptions& options = o.options;
  options.tasks = r.tasks;
  options.parameters = r.parameters;
  options.marker_noise = r.marker_noise;
  options.robust_loss = r.robust_loss;
  options.ik = r.ik;
  options.calibration_iterations = r.calibration_iterations;
  if (r.static_trial) {
    options.static_frames = r.static_trial->calibration_frames;
    options.static_weights = r.static_trial->weights;
  }
  options.motion_frames = r.motion.calibration_frames;
  options.motion_weights = r.motion.weights;
  options.progress = progress;
  if (reporter != nullptr) {
    options.ik.progress = [reporter](int done, int total) {
      reporter->Update(done, total, "frames");
    };
    options.calibration_progress = [reporter](int iteration, int max, double cost) {
      reporter->Update(iteration, max, "iterations", "cost " + FormatDigits(cost, 5));
    };
  }
  o.result = CalibrateSubject(skeleton, static_trial, motion, options);
  std::vector<bool> lower(M);
  for (int m = 0; m < M; ++m) lower[m] = r.upper_body.count(r.markers.markers[m].name) == 0;
  o.residuals = ComputeMarkerResiduals(o.result.ik, lower);
  return o;
}

namespace {

int Run(const CalibrateArgs& args) {
  CalibrateRequest r = ReadCalibrateRequest(args);
  if (!args.common.out_dir.empty()) PrepareOutputDirectory(args.common.out_dir, "--out");
  ProgressReporter reporter(&std::cerr, StderrProgressOptions(std::string("motid ").append(kName)));
  const CalibrateOutcome o = RunCalibration(
      r, args.max_frames, [&reporter](const std::string& line) { reporter.Message(line); },
      &reporter);
  reporter.Finish();
  const Skeleton& skeleton = o.skeleton;
  const MarkerTrial& motion = o.motion;
  const int M = skeleton.num_markers();
  const CalibrateSubjectResult& result = o.result;
  const SkeletonGeometry& geometry = result.geometry;
  const IkResult& ik = result.ik;
  const double calibration_time = result.calibration_seconds, ik_time = result.ik_seconds;
  const VectorX& motion_weights = o.options.motion_weights;
  const int F = static_cast<int>(motion.time.size());
  const double fps = F / std::max(ik_time, 1e-9);

  // Statistics.
  const MarkerResiduals& res = o.residuals;
  const std::vector<double>&rms = res.rms, &max = res.max, &lower_rms = res.lower_rms,
        &lower_max = res.lower_max;
  const int underdetermined_frames = res.underdetermined_frames;
  const Model calibrated_model = skeleton.ScaledModel(geometry);
  const MarkerSet calibrated_markers = skeleton.ScaledMarkers(geometry);

  std::ostringstream report;
  report << std::setprecision(4) << "motion frames " << F << ", mean frame RMS "
         << 100.0 * MeanOfFinite(rms) << " cm, mean frame max " << 100.0 * MeanOfFinite(max)
         << " cm, lower-body RMS " << 100.0 * MeanOfFinite(lower_rms) << " cm, lower-body max "
         << 100.0 * MeanOfFinite(lower_max) << " cm\n"
         << "calibration " << calibration_time << " s, IK " << ik_time << " s (" << fps
         << " frames/s, " << (r.ik.threads == 1 ? 1 : r.ik.threads) << " thread(s))\n";
  if (underdetermined_frames > 0)
    report << underdetermined_frames << " frame(s) with too few markers on a body (frames.csv)\n";
  std::cout << report.str();

  if (args.common.out_dir.empty()) return kExitSuccess;
  const fs::path out = args.common.out_dir;
  WriteUrdf(calibrated_model, (out / "model.urdf").string());
  WriteMarkerSet(out / "markers.yaml", calibrated_markers);
  {
    std::ostringstream s;
    s << "parameter,value,nominal\n";
    const VectorX g = Skeleton::ExtractParameters(r.parameters, geometry);
    for (std::size_t k = 0; k < r.parameters.size(); ++k)
      s << r.parameters[k].name << "," << FormatShortest(g[k]) << ","
        << FormatShortest(r.parameters[k].nominal()) << "\n";
    WriteFileAtomically(out / "geometry.csv", s.str());
  }
  TimeTable angles;
  angles.name = "motid calibrate: joint coordinates";
  angles.labels = CoordinateNames(r.model);
  angles.time = motion.time;
  angles.values = ik.q;
  angles.in_degrees = false;
  WriteOpenSimTable(out / "angles.mot", angles);
  SampledTrajectory trajectory;
  trajectory.names = angles.labels;
  trajectory.time = angles.time;
  trajectory.q = angles.values;
  WriteTrajectory(out / "angles.csv", trajectory);
  {
    std::ostringstream s;
    s << "time,rms_m,max_m,worst_marker,lower_body_rms_m,lower_body_max_m,observed_markers,cost,"
         "iterations,underdetermined_bodies\n";
    for (int f = 0; f < F; ++f) {
      std::string bodies;
      for (const std::string& b : ik.underdetermined_bodies[f])
        bodies += (bodies.empty() ? "" : " ") + b;
      s << FormatShortest(motion.time[f]) << "," << Cell(rms[f]) << "," << Cell(max[f]) << ","
        << (res.worst[f] >= 0 ? r.markers.markers[res.worst[f]].name : "") << ","
        << Cell(lower_rms[f]) << "," << Cell(lower_max[f]) << "," << res.observed[f] << ","
        << FormatShortest(ik.cost[f]) << "," << ik.iterations[f] << "," << bodies << "\n";
    }
    WriteFileAtomically(out / "frames.csv", s.str());
  }
  {
    std::ostringstream s;
    s << "time,marker,error_m\n";
    for (int f = 0; f < F; ++f)
      for (int m = 0; m < M; ++m)
        if (motion_weights[m] > 0.0)
          s << FormatShortest(motion.time[f]) << "," << r.markers.markers[m].name << ","
            << Cell(ik.marker_error(f, m)) << "\n";
    WriteFileAtomically(out / "markers.csv", s.str());
    std::ostringstream t;
    t << "marker,rms_m,max_m,frames\n";
    for (int m = 0; m < M; ++m)
      if (motion_weights[m] > 0.0)
        t << r.markers.markers[m].name << "," << Cell(res.marker_rms[m]) << ","
          << Cell(res.marker_max[m]) << "," << res.marker_frames[m] << "\n";
    WriteFileAtomically(out / "marker_summary.csv", t.str());
  }
  {
    std::ostringstream s;
    JsonWriter json(&s);
    json.BeginObject();
    WriteCalibrateSummary(skeleton, o.options, result, res, &json);
    json.EndObject();
    s << "\n";
    WriteFileAtomically(out / "summary.json", s.str());
  }
  {
    std::vector<PlotSeries> series(3);
    series[0].label = "frame RMS";
    series[1].label = "frame max";
    series[2].label = "lower-body RMS";
    for (int f = 0; f < F; ++f) {
      for (auto& s : series) s.x.push_back(motion.time[f]);
      series[0].y.push_back(100.0 * rms[f]);
      series[1].y.push_back(100.0 * max[f]);
      series[2].y.push_back(100.0 * lower_rms[f]);
    }
    PlotOptions o;
    o.title = "marker residuals after calibration";
    o.x_label = "time [s]";
    o.y_label = "marker error [cm]";
    WritePlot((out / "residuals.png").string(), series, o);
  }
  if (r.video) WriteVideo(r, calibrated_model, skeleton, geometry, motion, ik, out);
  Progress(kName, "wrote " + out.string());
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddCalibrateCommand(CLI::App* command) {
  auto args = std::make_shared<CalibrateArgs>();
  AddCommonOptions(command, &args->common);
  command->add_option("--frames", args->max_frames,
                      "use only the first N frames of the motion's time range (0: all)");
  command->add_option("--threads", args->threads,
                      "worker threads of the inverse kinematics (overrides ik.threads)");
  command->add_flag("--no-video", args->no_video, "skip the skeleton video");
  return [args] { return Run(*args); };
}

}  // namespace motid::app
