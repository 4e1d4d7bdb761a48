#include "motid/viz/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/core/file_extension.h"
#include "motid/core/format.h"
#include "motid/io/csv.h"
#include "motid/io/opensim_table.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/osim.h"
#include "motid/viz/camera.h"
#include "motid/viz/image.h"
#include "motid/viz/plot.h"
#include "motid/viz/render.h"
#include "motid/viz/video.h"

namespace motid {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Scene {
  std::vector<Vector3> model_markers;     ///< model markers, then NaN for unmatched measured ones
  std::vector<Vector3> measured_markers;  ///< paired with model_markers by index
  std::vector<Path> sticks;               ///< link origin to each of its markers
};

Scene BuildScene(const SceneOptions& r, const Data& data, double time) {
  Scene s;
  for (int k = 0; k < r.markers.size(); ++k) {
    const Transform& X = data.pose[r.marker_links[k]];
    const Vector3 p = X.R * r.markers.markers[k].offset + X.p;
    s.model_markers.push_back(p);
    Path stick;
    stick.points = {X.p, p};
    stick.color = Color{170, 185, 205};
    stick.width = 1.5;
    s.sticks.push_back(stick);
  }
  if (!r.measured) return s;
  const MarkerTrajectories& m = *r.measured;
  const Vector3 missing = Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
  const int frame = NearestFrame(m, time);
  const auto position = [&](int marker) {
    return frame < 0 ? missing : Vector3(r.measured_to_world * m.Position(frame, marker));
  };
  s.measured_markers.assign(s.model_markers.size(), missing);
  std::vector<bool> used(m.num_markers(), false);
  for (int k = 0; k < r.markers.size(); ++k) {
    const int j = m.Find(r.markers.markers[k].name);
    if (j < 0) continue;
    s.measured_markers[k] = position(j);
    used[j] = true;
  }
  for (int j = 0; j < m.num_markers(); ++j) {
    if (used[j]) continue;
    s.model_markers.push_back(missing);
    s.measured_markers.push_back(position(j));
  }
  return s;
}

Camera MakeCamera(const SceneOptions& r, const BoundingBox& box) {
  const double az = r.azimuth * kDeg, el = r.elevation * kDeg;
  const Vector3 direction(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  if (r.eye) {
    const Vector3 target = r.target ? *r.target : box.center();
    Camera c = Camera::LookAt(*r.eye, target, Vector3::UnitZ(), r.fov, r.width, r.height);
    std::string why;
    if (!c.IsValid(&why)) throw Error("--eye: " + why);
    return c;
  }
  FramingOptions framing;
  framing.view_direction = direction;
  framing.fov_deg = r.fov;
  framing.width = r.width;
  framing.height = r.height;
  Camera c = FrameBox(box, framing);
  const double distance = r.distance ? *r.distance : (c.eye - c.target).norm();
  const Vector3 target = r.target ? *r.target : c.target;
  return Camera::LookAt(target + distance * direction, target, Vector3::UnitZ(), r.fov, r.width,
                        r.height);
}

RenderOptions Style(const SceneOptions& r, const BoundingBox& box, const Scene& scene) {
  RenderOptions o;
  o.draw_ground = !r.ground_off;
  o.ground_height = r.ground_auto ? box.min.z() : r.ground;
  o.paths = scene.sticks;
  return o;
}

std::string TimeText(const Model& model, const SceneOptions& r, double time) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "  t = %.3f s", time);
  return model.name() + (r.trajectory || r.time ? buffer : "");
}

}  // namespace

TimeTable ReadTableFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(what + ": '" + path + "': no such file");
  const std::string ext = LowerCaseExtension(path);
  if (ext == ".csv") {
    CsvOptions o;
    o.require_time_column = true;  // a first column not labelled as time is not read as time
    return ReadCsv(path, o);
  }
  if (ext == ".mot" || ext == ".sto") return ReadOpenSimTable(path);
  throw Error(what + ": '" + path + "': unknown table format '" + ext + "' (csv, mot, sto)");
}

std::vector<int> CoordinateColumns(const Model& model, const TimeTable& table,
                                   const std::string& what) {
  const std::vector<std::string> names = CoordinateNames(model);
  std::vector<int> columns(names.size(), -1);
  for (std::size_t v = 0; v < names.size(); ++v) {
    columns[v] = table.Find(names[v]);
    if (columns[v] < 0) columns[v] = table.Find("q:" + names[v]);
  }
  if (std::find(columns.begin(), columns.end(), -1) == columns.end()) return columns;
  std::vector<int> numbered(names.size(), -1);
  for (std::size_t v = 0; v < names.size(); ++v)
    numbered[v] = table.Find(std::string("q").append(std::to_string(v)));
  if (std::find(numbered.begin(), numbered.end(), -1) == numbered.end()) return numbered;
  for (std::size_t v = 0; v < names.size(); ++v)
    if (columns[v] < 0)
      throw Error(what + ": no column for coordinate '" + names[v] + "' of model " + model.name() +
                  " (columns are named <joint> or <joint>[k], or q0 ... q" +
                  std::to_string(model.nv() - 1) + ")");
  return columns;
}

SceneTrajectory ReadSceneTrajectory(const Model& model, const std::string& path,
                                    const std::string& what) {
  const TimeTable table = ReadTableFile(path, what);
  if (table.num_rows() == 0) throw Error(what + ": '" + path + "' has no rows");
  const std::vector<int> columns = CoordinateColumns(model, table, path);
  const std::vector<bool> angular = AngularCoordinates(model);
  SceneTrajectory t;
  for (int r = 0; r < table.num_rows(); ++r) {
    VectorX q(model.nv());
    for (int v = 0; v < model.nv(); ++v) {
      const double x = table.values(r, columns[v]);
      if (!std::isfinite(x))
        throw Error(path + ": row " + std::to_string(r + 1) + ", column '" +
                    table.labels[columns[v]] + "': missing value");
      q[v] = table.in_degrees && angular[v] ? x * kDeg : x;
    }
    t.time.push_back(table.time[r]);
    t.q.push_back(q);
  }
  return t;
}

int NearestFrame(const MarkerTrajectories& m, double time) {
  if (m.num_frames() == 0) return -1;
  const VectorX& t = m.time;
  const auto it = std::lower_bound(t.data(), t.data() + t.size(), time);
  int best = static_cast<int>(it - t.data());
  if (best == t.size() || (best > 0 && time - t[best - 1] < t[best] - time)) --best;
  const double half = m.rate > 0 ? 0.5 / m.rate : 0.0;
  return std::abs(t[best] - time) <= half + 1e-9 ? best : -1;
}

bool SceneOptions::video() const { return LowerCaseExtension(output) != ".png"; }

SceneResult PlotTableColumns(const TimeTable& t, const std::string& title, int width, int height,
                             const std::string& output) {
  std::vector<PlotSeries> series;
  for (int c = 0; c < t.num_columns(); ++c) {
    PlotSeries s;
    s.label = t.labels[c];
    s.x.assign(t.time.data(), t.time.data() + t.time.size());
    s.y.assign(t.values.col(c).data(), t.values.col(c).data() + t.num_rows());
    series.push_back(std::move(s));
  }
  PlotOptions o;
  o.title = title;
  o.x_label =
      t.time_label == "time" ? AxisLabel("time", "s") : AxisLabel(t.time_label, "the file's units");
  o.y_label =
      AxisLabel("value", t.in_degrees ? "the file's units, angles in deg" : "the file's units");
  o.width = width;
  o.height = height;
  WritePlot(output, series, o);
  return {output, output + " " + std::to_string(width) + "x" + std::to_string(height) +
                      " PNG plot of " + std::to_string(t.num_columns()) + " columns"};
}

SceneResult RenderScene(const Model& model, const SceneOptions& r) {
  Data data(model);
  const bool video = r.video();
  // The instants to draw: every trajectory row for a video, else one configuration.
  std::vector<VectorX> qs;
  std::vector<double> times;
  if (r.trajectory && video) {
    qs = r.trajectory->q;
    times = r.trajectory->time;
  } else if (r.trajectory) {
    const std::vector<double>& t = r.trajectory->time;
    const double at = r.time.value_or(t.front());
    std::size_t best = 0;
    for (std::size_t k = 1; k < t.size(); ++k)
      if (std::abs(t[k] - at) < std::abs(t[best] - at)) best = k;
    qs = {r.trajectory->q[best]};
    times = {t[best]};
  } else {
    qs = {r.q};
    times = {r.time.value_or(r.measured ? r.measured->time[0] : 0.0)};
  }

  // One camera and ground for all frames: frame the whole motion with its markers.
  BoundingBox box;
  std::vector<Scene> scenes;
  for (std::size_t k = 0; k < qs.size(); ++k) {
    ComputeForwardKinematics(model, qs[k], &data);
    for (const Transform& pose : data.pose)
      if (!pose.p.allFinite() || !pose.R.allFinite())
        throw ComputationError("forward kinematics gave non-finite poses at t = " +
                               FormatShortest(times[k]));
    const BoundingBox links = LinkOriginsBox(data);
    box.Extend(links.min);
    box.Extend(links.max);
    scenes.push_back(BuildScene(r, data, times[k]));
    box.Extend(scenes.back().model_markers);
    box.Extend(scenes.back().measured_markers);
  }
  const Camera camera = MakeCamera(r, box);
  const std::string size = std::to_string(r.width) + "x" + std::to_string(r.height);

  Image image;
  if (!video) {
    ComputeForwardKinematics(model, qs[0], &data);
    RenderOptions o = Style(r, box, scenes[0]);
    o.text = TimeText(model, r, times[0]);
    RenderModel(model, data, scenes[0].model_markers, scenes[0].measured_markers, camera, o,
                &image);
    WritePng(r.output, image);
    return {r.output, r.output + " " + size + " PNG"};
  }

  VideoOptions options;
  if (r.fps) {
    options.fps = *r.fps;
  } else if (times.size() > 1 && times.back() > times.front()) {
    options.fps = static_cast<double>(times.size() - 1) / (times.back() - times.front());
  }
  const std::string ext = LowerCaseExtension(r.output);
  if (ext == ".mp4")
    options.formats = {VideoFormat::kMp4, VideoFormat::kAvi, VideoFormat::kImageSequence};
  else if (ext == ".avi")
    options.formats = {VideoFormat::kAvi, VideoFormat::kImageSequence};
  else
    options.formats = {VideoFormat::kImageSequence};
  VideoWriter writer(r.output, r.width, r.height, options);
  for (std::size_t k = 0; k < qs.size(); ++k) {
    ComputeForwardKinematics(model, qs[k], &data);
    RenderOptions o = Style(r, box, scenes[k]);
    o.text = TimeText(model, r, times[k]);
    RenderModel(model, data, scenes[k].model_markers, scenes[k].measured_markers, camera, o,
                &image);
    writer.Write(image);
    if (r.frame_progress) r.frame_progress(static_cast<long>(k + 1), static_cast<long>(qs.size()));
  }
  writer.Close();
  return {writer.Describe(), writer.output_path() + " " + size + " " +
                                 std::string(VideoFormatName(writer.format())) + " " +
                                 std::to_string(writer.frames_written()) + " frames"};
}

}  // namespace motid
