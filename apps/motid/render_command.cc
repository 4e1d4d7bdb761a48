#include "render_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/progress.h"
#include "motid/io/c3d.h"
#include "motid/io/csv.h"
#include "motid/io/marker_file.h"
#include "motid/io/marker_set.h"
#include "motid/io/marker_trajectories.h"
#include "motid/io/opensim_table.h"
#include "motid/io/trc.h"
#include "motid/model/coordinate_names.h"
#include "motid/viz/camera.h"
#include "motid/viz/image.h"
#include "motid/viz/plot.h"
#include "motid/viz/render.h"
#include "motid/viz/video.h"

namespace motid::app {
namespace {

constexpr std::string_view kName = "render";
constexpr double kDeg = std::numbers::pi / 180.0;

// Settings, each from its command-line option or else its config key (options win).
constexpr const char* kKeys[] = {"model",  "markers", "q",       "trajectory", "measured",
                                 "time",   "lab_up",  "azimuth", "elevation",  "distance",
                                 "target", "eye",     "fov",     "width",      "height",
                                 "output", "fps",     "ground",  "plot",       "columns"};

struct RenderArgs {
  CommonOptions common;
  std::map<std::string, std::string> values;
  std::map<std::string, CLI::Option*> options;
};

std::string OptionName(std::string_view key) {
  std::string name = "--" + std::string(key);
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

class Settings {
 public:
  explicit Settings(const RenderArgs& args) : args_(args) {
    if (args.common.config_path.empty()) return;
    config_ = Config::Load(args.common.config_path);
    config_->Keys(config_->root(), "",
                  {"model",   "markers",   "q",        "trajectory", "measured", "time",   "lab_up",
                   "azimuth", "elevation", "distance", "target",     "eye",      "fov",    "width",
                   "height",  "output",    "fps",      "ground",     "plot",     "columns"});
  }

  /// The text of `key`, and in `what` the option or config location it came from.
  std::optional<std::string> Text(const std::string& key, std::string* what) const {
    if (*args_.options.at(key)) {
      *what = OptionName(key);
      return args_.values.at(key);
    }
    if (config_ && config_->Has(key)) {
      *what = config_->Where(config_->root()[key], key);
      return config_->GetString(key);
    }
    return std::nullopt;
  }

  std::optional<double> Number(const std::string& key, std::string* what) const {
    const std::optional<std::string> text = Text(key, what);
    if (!text) return std::nullopt;
    return ParseNumber(*text, *what);
  }

  /// A list: comma-separated on the command line, a YAML sequence in the config.
  std::optional<VectorX> List(const std::string& key, std::string* what) const {
    if (*args_.options.at(key)) {
      *what = OptionName(key);
      return ParseNumberList(args_.values.at(key), *what);
    }
    if (config_ && config_->Has(key)) {
      *what = config_->Where(config_->root()[key], key);
      return config_->GetNumberList(key);
    }
    return std::nullopt;
  }

  /// Names: comma-separated on the command line, a YAML sequence (or one string) in the config.
  std::optional<std::vector<std::string>> Names(const std::string& key, std::string* what) const {
    std::vector<std::string> names;
    const auto split = [&](const std::string& text) {
      std::size_t start = 0;
      for (;;) {
        const std::size_t comma = text.find(',', start);
        std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (item.empty()) throw Error(*what + ": empty name in '" + text + "'");
        names.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    };
    if (*args_.options.at(key)) {
      *what = OptionName(key);
      split(args_.values.at(key));
      return names;
    }
    if (!config_ || !config_->Has(key)) return std::nullopt;
    const YAML::Node node = config_->root()[key];
    *what = config_->Where(node, key);
    if (node.IsScalar()) {
      split(node.Scalar());
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        if (!node[i].IsScalar())
          throw Error(config_->Where(node[i], key + "[" + std::to_string(i) + "]") +
                      ": expected a column name");
        names.push_back(node[i].Scalar());
      }
    } else {
      throw Error(*what + ": expected a list of column names");
    }
    return names;
  }

 private:
  const RenderArgs& args_;
  std::optional<Config> config_;
};

std::string Extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

void RequireFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(what + ": '" + path + "': no such file");
}

// ---- trajectories ----

/// Index of each coordinate's column in `table`: named <joint> (1-DOF) or <joint>[k], optionally
/// prefixed "q:", or else q0 ... q<nv-1> in coordinate order.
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
  for (std::size_t v = 0; v < names.size(); ++v) numbered[v] = table.Find("q" + std::to_string(v));
  if (std::find(numbered.begin(), numbered.end(), -1) == numbered.end()) return numbered;
  for (std::size_t v = 0; v < names.size(); ++v)
    if (columns[v] < 0)
      throw Error(what + ": no column for coordinate '" + names[v] + "' of model " + model.name() +
                  " (columns are named <joint> or <joint>[k], or q0 ... q" +
                  std::to_string(model.nv() - 1) + ")");
  return columns;
}

/// True for coordinates that are angles (revolute, spherical, the rotation of a free joint).
std::vector<bool> AngularCoordinates(const Model& model) {
  std::vector<bool> angular(model.nv(), false);
  for (const Link& link : model.links())
    for (int k = 0; k < link.nv; ++k) {
      const JointType t = TypeOf(link.joint);
      angular[link.idx_v + k] = t == JointType::kRevolute || t == JointType::kSpherical ||
                                (t == JointType::kFree && k >= 3);
    }
  return angular;
}

struct Trajectory {
  std::vector<double> time;
  std::vector<VectorX> q;
};

TimeTable ReadTable(const std::string& path, const std::string& what) {
  RequireFile(path, what);
  const std::string ext = Extension(path);
  if (ext == ".csv") return ReadCsv(path);
  if (ext == ".mot" || ext == ".sto") return ReadOpenSimTable(path);
  throw Error(what + ": '" + path + "': unknown table format '" + ext + "' (csv, mot, sto)");
}

Trajectory ReadTrajectory(const Model& model, const std::string& path, const std::string& what) {
  const TimeTable table = ReadTable(path, what);
  if (table.num_rows() == 0) throw Error(what + ": '" + path + "' has no rows");
  const std::vector<int> columns = CoordinateColumns(model, table, path);
  const std::vector<bool> angular = AngularCoordinates(model);
  Trajectory t;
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

// ---- markers ----

struct Measured {
  MarkerTrajectories markers;
  Matrix3 to_world = Matrix3::Identity();  ///< lab frame of the file -> world
};

/// The frame of `m` nearest to `time`, or -1 if none lies within half a sample period.
int NearestFrame(const MarkerTrajectories& m, double time) {
  if (m.num_frames() == 0) return -1;
  const VectorX& t = m.time;
  const auto it = std::lower_bound(t.data(), t.data() + t.size(), time);
  int best = static_cast<int>(it - t.data());
  if (best == t.size() || (best > 0 && time - t[best - 1] < t[best] - time)) --best;
  const double half = m.rate > 0 ? 0.5 / m.rate : 0.0;
  return std::abs(t[best] - time) <= half + 1e-9 ? best : -1;
}

struct Scene {
  std::vector<Vector3> model_markers;     ///< model markers, then NaN for unmatched measured ones
  std::vector<Vector3> measured_markers;  ///< paired with model_markers by index
  std::vector<Path> sticks;               ///< link origin to each of its markers
};

struct Request {
  std::string model_spec;
  Model model;
  MarkerSet markers;
  std::vector<int> marker_links;  ///< link index of each marker
  std::optional<Trajectory> trajectory;
  VectorX q;
  std::optional<Measured> measured;
  std::optional<double> time;  ///< still picture: the instant of the measured frame / trajectory
  double azimuth = -37.0, elevation = 20.0;  ///< [deg]
  std::optional<double> distance;
  std::optional<Vector3> target, eye;
  double fov = 35.0;
  int width = 800, height = 600;
  std::string output;
  bool video = false;
  std::optional<double> fps;
  bool ground_auto = true, ground_off = false;
  double ground = 0.0;
  std::optional<TimeTable> plot;  ///< plot these columns over time instead of drawing a model
  std::string plot_path;
};

Scene BuildScene(const Request& r, const Data& data, double time) {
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
  const MarkerTrajectories& m = r.measured->markers;
  const Vector3 missing = Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
  const int frame = NearestFrame(m, time);
  const auto position = [&](int marker) {
    return frame < 0 ? missing : Vector3(r.measured->to_world * m.Position(frame, marker));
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

// ---- resolving the settings ----

int ParseSize(const Settings& settings, const std::string& key, int fallback) {
  std::string what;
  const std::optional<double> v = settings.Number(key, &what);
  if (!v) return fallback;
  if (*v != std::floor(*v) || *v < 16 || *v > 8192)
    throw Error(what + ": '" + FormatShortest(*v) +
                "' must be a whole number of pixels in [16, 8192]");
  return static_cast<int>(*v);
}

Vector3 ParsePoint(const VectorX& v, const std::string& what) {
  CheckSize(v, 3, what, "x, y, z in metres");
  return v;
}

// Plot mode: columns of a table over time; no model, camera or markers.
Request ResolvePlot(const Settings& settings, const std::string& path, const std::string& what) {
  Request r;
  r.plot_path = path;
  std::string w;
  for (const char* key : {"model", "markers", "trajectory", "measured", "time", "lab_up", "azimuth",
                          "elevation", "distance", "fov", "fps", "ground"})
    if (settings.Text(key, &w))
      throw Error(w + ": not used with --plot, which draws table columns over time");
  for (const char* key : {"q", "target", "eye"})
    if (settings.List(key, &w))
      throw Error(w + ": not used with --plot, which draws table columns over time");
  const TimeTable table = ReadTable(path, what);
  if (table.num_rows() == 0) throw Error(what + ": '" + path + "' has no rows");
  std::vector<std::string> columns = table.labels;
  if (const auto names = settings.Names("columns", &w)) {
    columns = *names;
    for (const std::string& c : columns)
      if (table.Find(c) < 0) {
        std::string all;
        for (const std::string& l : table.labels) all += (all.empty() ? "" : ", ") + l;
        throw Error(w + ": no column '" + c + "' in '" + path + "' (columns: " + all + ")");
      }
  } else if (columns.size() > 12) {
    columns.resize(12);  // a legend of more curves is unreadable; --columns picks others
  }
  TimeTable selected = table;
  selected.labels = columns;
  selected.values.resize(table.num_rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k)
    selected.values.col(static_cast<Eigen::Index>(k)) = table.values.col(table.Find(columns[k]));
  r.plot = std::move(selected);
  r.width = ParseSize(settings, "width", 900);
  r.height = ParseSize(settings, "height", 600);
  if (r.width < 200 || r.height < 150)
    throw Error("--width/--height: a plot needs at least 200 x 150 pixels");
  const std::optional<std::string> output = settings.Text("output", &w);
  if (!output) throw Error("--output: no output file given (a .png for --plot)");
  if (Extension(*output) != ".png") throw Error(w + ": '" + *output + "': a plot is a .png");
  r.output = *output;
  const std::filesystem::path folder = std::filesystem::path(r.output).parent_path();
  if (!folder.empty()) PrepareOutputDirectory(folder, w);
  return r;
}

Request Resolve(const RenderArgs& args) {
  const Settings settings(args);
  Request r;
  std::string what;
  if (const auto plot = settings.Text("plot", &what)) return ResolvePlot(settings, *plot, what);
  if (settings.Names("columns", &what))
    throw Error(what + ": columns select what --plot draws; there is no --plot");
  const std::optional<std::string> model = settings.Text("model", &what);
  if (!model)
    throw Error("--model: no model given (a URDF path or one of " + std::string(kModelSpecHelp) +
                ")");
  if (model->size() > 5 && model->ends_with(".urdf")) RequireFile(*model, what);
  r.model_spec = *model;
  r.model = LoadModel(*model, what);

  if (const auto markers = settings.Text("markers", &what)) {
    RequireFile(*markers, what);
    try {
      r.markers = ReadMarkerSet(*markers);
    } catch (const Error& e) {
      throw Error(what + ": " + e.what());
    }
    for (const Marker& m : r.markers.markers) {
      const int link = r.model.FindLink(m.link);
      if (link < 0)
        throw Error(what + ": marker '" + m.name + "' is on link '" + m.link + "', which model " +
                    r.model.name() + " does not have");
      r.marker_links.push_back(link);
    }
  }

  const std::optional<VectorX> q = settings.List("q", &what);
  if (q) CheckSize(*q, r.model.nv(), what, "nv of model " + r.model_spec);
  const std::string q_what = what;
  if (const auto path = settings.Text("trajectory", &what)) {
    if (q) throw Error(q_what + ": give either q or a trajectory, not both");
    r.trajectory = ReadTrajectory(r.model, *path, what);
  }
  r.q = q ? *q : VectorX(VectorX::Zero(r.model.nv()));

  if (const auto path = settings.Text("measured", &what)) {
    RequireFile(*path, what);
    Measured m;
    if (!IsMarkerFile(*path))
      throw Error(what + ": '" + *path + "': unknown marker format '" + Extension(*path) +
                  "' (trc, c3d)");
    m.markers = ReadMarkerFile(*path);
    if (m.markers.num_frames() == 0) throw Error(what + ": '" + *path + "' has no frames");
    r.measured = std::move(m);
  }
  if (const auto up = settings.Text("lab_up", &what)) {
    if (Config::EnumFromText<bool>(*up, what, {{"z", false}, {"y", true}})) {
      // OpenSim's lab convention (y up) to the z-up world: (x, y, z) -> (x, -z, y).
      const Matrix3 R = (Matrix3() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();
      if (r.measured) r.measured->to_world = R;
    }
  }
  r.time = settings.Number("time", &what);

  if (const auto a = settings.Number("azimuth", &what)) r.azimuth = *a;
  if (const auto e = settings.Number("elevation", &what)) {
    if (!(std::abs(*e) < 90.0))
      throw Error(what + ": '" + FormatShortest(*e) + "' must lie strictly between -90 and 90");
    r.elevation = *e;
  }
  if (const auto d = settings.Number("distance", &what)) {
    if (!(*d > 0.0)) throw Error(what + ": the camera distance must be > 0 m");
    r.distance = *d;
  }
  if (const auto t = settings.List("target", &what)) r.target = ParsePoint(*t, what);
  if (const auto e = settings.List("eye", &what)) r.eye = ParsePoint(*e, what);
  if (const auto f = settings.Number("fov", &what)) {
    if (!(*f > 0.0 && *f < 180.0))
      throw Error(what + ": the field of view must be in (0, 180) deg");
    r.fov = *f;
  }
  r.width = ParseSize(settings, "width", r.width);
  r.height = ParseSize(settings, "height", r.height);
  if (const auto f = settings.Number("fps", &what)) {
    if (!(*f > 0.0 && *f <= 1000.0)) throw Error(what + ": frames per second must be in (0, 1000]");
    r.fps = *f;
  }
  if (const auto g = settings.Text("ground", &what)) {
    if (*g == "off") {
      r.ground_off = true;
    } else if (*g != "auto") {
      r.ground_auto = false;
      r.ground = ParseNumber(*g, what + " (a height in metres, auto or off)");
    }
  }

  const std::optional<std::string> output = settings.Text("output", &what);
  const std::string output_what = output ? what : "--out";
  if (output) {
    r.output = *output;
  } else if (!args.common.out_dir.empty()) {
    PrepareOutputDirectory(args.common.out_dir, "--out");
    r.output =
        (std::filesystem::path(args.common.out_dir) / (r.trajectory ? "render.mp4" : "render.png"))
            .string();
  } else {
    throw Error(
        "--output: no output file given (a .png picture, or for a trajectory a .mp4 or "
        ".avi video or a folder name for PNG frames; or --out DIR)");
  }
  r.video = Extension(r.output) != ".png";
  if (r.video && !r.trajectory)
    throw Error(output_what + ": '" + r.output +
                "' is a video or image sequence, which needs a trajectory; a single "
                "configuration renders to a .png file");
  const std::filesystem::path folder = std::filesystem::path(r.output).parent_path();
  if (!folder.empty()) PrepareOutputDirectory(folder, output_what);
  return r;
}

// ---- drawing ----

Camera MakeCamera(const Request& r, const BoundingBox& box) {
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

RenderOptions Style(const Request& r, const BoundingBox& box, const Scene& scene) {
  RenderOptions o;
  o.draw_ground = !r.ground_off;
  o.ground_height = r.ground_auto ? box.min.z() : r.ground;
  o.paths = scene.sticks;
  return o;
}

std::string TimeText(const Request& r, double time) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "  t = %.3f s", time);
  return r.model.name() + (r.trajectory || r.time ? buffer : "");
}

int RunPlot(const Request& r) {
  const TimeTable& t = *r.plot;
  std::vector<PlotSeries> series;
  for (int c = 0; c < t.num_columns(); ++c) {
    PlotSeries s;
    s.label = t.labels[c];
    s.x.assign(t.time.data(), t.time.data() + t.time.size());
    s.y.assign(t.values.col(c).data(), t.values.col(c).data() + t.num_rows());
    series.push_back(std::move(s));
  }
  PlotOptions o;
  o.title = std::filesystem::path(r.plot_path).filename().string();
  o.x_label =
      t.time_label == "time" ? AxisLabel("time", "s") : AxisLabel(t.time_label, "the file's units");
  o.y_label =
      AxisLabel("value", t.in_degrees ? "the file's units, angles in deg" : "the file's units");
  o.width = r.width;
  o.height = r.height;
  WritePlot(r.output, series, o);
  Progress(kName, "wrote " + r.output);
  std::cout << r.output << " " << r.width << "x" << r.height << " PNG plot of " << t.num_columns()
            << " columns\n";
  return kExitSuccess;
}

int Run(const Request& r) {
  if (r.plot) return RunPlot(r);
  Data data(r.model);
  // The instants to draw: every trajectory row for a video, else one configuration.
  std::vector<VectorX> qs;
  std::vector<double> times;
  if (r.trajectory && r.video) {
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
    times = {r.time.value_or(r.measured ? r.measured->markers.time[0] : 0.0)};
  }

  // One camera and ground for all frames: frame the whole motion with its markers.
  BoundingBox box;
  std::vector<Scene> scenes;
  for (std::size_t k = 0; k < qs.size(); ++k) {
    ComputeForwardKinematics(r.model, qs[k], &data);
    for (const Transform& pose : data.pose)
      if (!pose.p.allFinite() || !pose.R.allFinite())
        throw std::runtime_error("forward kinematics gave non-finite poses at t = " +
                                 FormatShortest(times[k]));
    const BoundingBox links = LinkOriginsBox(data);
    box.Extend(links.min);
    box.Extend(links.max);
    scenes.push_back(BuildScene(r, data, times[k]));
    box.Extend(scenes.back().model_markers);
    box.Extend(scenes.back().measured_markers);
  }
  const Camera camera = MakeCamera(r, box);

  Image image;
  if (!r.video) {
    ComputeForwardKinematics(r.model, qs[0], &data);
    RenderOptions o = Style(r, box, scenes[0]);
    o.text = TimeText(r, times[0]);
    RenderModel(r.model, data, scenes[0].model_markers, scenes[0].measured_markers, camera, o,
                &image);
    WritePng(r.output, image);
    Progress(kName, "wrote " + r.output);
    std::cout << r.output << " " << r.width << "x" << r.height << " PNG\n";
    return kExitSuccess;
  }

  VideoOptions video;
  if (r.fps) {
    video.fps = *r.fps;
  } else if (times.size() > 1 && times.back() > times.front()) {
    video.fps = static_cast<double>(times.size() - 1) / (times.back() - times.front());
  }
  const std::string ext = Extension(r.output);
  if (ext == ".mp4")
    video.formats = {VideoFormat::kMp4, VideoFormat::kAvi, VideoFormat::kImageSequence};
  else if (ext == ".avi")
    video.formats = {VideoFormat::kAvi, VideoFormat::kImageSequence};
  else
    video.formats = {VideoFormat::kImageSequence};
  VideoWriter writer(r.output, r.width, r.height, video);
  ProgressReporter reporter(&std::cerr, StderrProgressOptions(std::string("motid ").append(kName)));
  for (std::size_t k = 0; k < qs.size(); ++k) {
    ComputeForwardKinematics(r.model, qs[k], &data);
    RenderOptions o = Style(r, box, scenes[k]);
    o.text = TimeText(r, times[k]);
    RenderModel(r.model, data, scenes[k].model_markers, scenes[k].measured_markers, camera, o,
                &image);
    writer.Write(image);
    reporter.Update(static_cast<long>(k + 1), static_cast<long>(qs.size()), "frames");
  }
  reporter.Finish();
  writer.Close();
  Progress(kName, "wrote " + writer.Describe());
  std::cout << writer.output_path() << " " << r.width << "x" << r.height << " "
            << VideoFormatName(writer.format()) << " " << writer.frames_written() << " frames\n";
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddRenderCommand(CLI::App* command) {
  auto args = std::make_shared<RenderArgs>();
  AddCommonOptions(command, &args->common);
  const std::map<std::string, std::pair<std::string, std::string>> help = {
      {"model", {"MODEL", "a URDF file or a built-in model: " + std::string(kModelSpecHelp)}},
      {"markers", {"FILE.yaml", "marker set of the model, drawn as dots"}},
      {"q", {"LIST", "joint coordinates, nv comma-separated numbers (default zeros)"}},
      {"trajectory",
       {"FILE", ".csv or .mot/.sto with a column per coordinate (<joint> or <joint>[k])"}},
      {"measured", {"FILE", ".trc or .c3d markers, drawn as crosses joined to the model markers"}},
      {"time", {"SECONDS", "instant of a still picture (measured frame, trajectory row)"}},
      {"lab_up", {"AXIS", "vertical axis of the measured markers' lab: z (default) or y"}},
      {"azimuth", {"DEG", "view direction about z, from +x towards +y (default -37)"}},
      {"elevation", {"DEG", "view direction above the horizontal (default 20)"}},
      {"distance", {"M", "camera distance from the target (default: frame the scene)"}},
      {"target", {"X,Y,Z", "point the camera looks at [m] (default: the scene centre)"}},
      {"eye", {"X,Y,Z", "camera position [m]; overrides azimuth, elevation and distance"}},
      {"fov", {"DEG", "vertical field of view (default 35)"}},
      {"width", {"PX", "image width (default 800)"}},
      {"height", {"PX", "image height (default 600)"}},
      {"output",
       {"FILE", ".png picture; with a trajectory .mp4, .avi or a name for a folder of PNG frames"}},
      {"fps", {"HZ", "video frame rate (default: that of the trajectory)"}},
      {"ground", {"Z", "ground grid height [m], auto (the lowest point, default) or off"}},
      {"plot", {"FILE", "instead of a model: plot the columns of a .csv/.mot/.sto over time"}},
      {"columns", {"NAMES", "comma-separated columns for --plot (default: the first 12)"}}};
  for (const char* key : kKeys) {
    const auto& [type, text] = help.at(key);
    args->options[key] =
        command->add_option(OptionName(key), args->values[key], text)->type_name(type);
  }
  command->footer(
      "A still picture of one configuration (--q, or the --time row of a trajectory) to a .png, or "
      "a trajectory to a video. Measured markers are matched to model markers by name; unmatched "
      "ones are drawn alone. --plot FILE --output X.png plots table columns over time instead. "
      "Config "
      "keys: the option names with '_' for '-'.");
  return [args] { return Run(Resolve(*args)); };
}

}  // namespace motid::app
