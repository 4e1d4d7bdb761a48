#include "render_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "motid/core/file_extension.h"
#include "motid/core/format.h"
#include "motid/core/progress.h"
#include "motid/io/marker_file.h"
#include "motid/io/marker_set.h"
#include "motid/viz/scene.h"

namespace motid::app {
namespace {

constexpr std::string_view kName = "render";

struct RenderArgs {
  CommonOptions common;
  KeyOptions keys;  // every setting is an option and a config key (options win)
};

void RequireFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(what + ": '" + path + "': no such file");
}

struct Request {
  std::string model_spec;
  Model model;
  SceneOptions scene;
  std::optional<TimeTable> plot;  ///< plot these columns over time instead of drawing a model
  std::string plot_path;
  int width = 900, height = 600;  ///< of the plot
  std::string output;             ///< of the plot
};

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
  const TimeTable table = ReadTableFile(path, what);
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
  if (LowerCaseExtension(*output) != ".png")
    throw Error(w + ": '" + *output + "': a plot is a .png");
  r.output = *output;
  const std::filesystem::path folder = std::filesystem::path(r.output).parent_path();
  if (!folder.empty()) PrepareOutputDirectory(folder, w);
  return r;
}

Request Resolve(const RenderArgs& args) {
  const Settings settings(args.common.config_path, args.keys);
  Request r;
  std::string what;
  if (const auto plot = settings.Text("plot", &what)) return ResolvePlot(settings, *plot, what);
  if (settings.Names("columns", &what))
    throw Error(what + ": columns select what --plot draws; there is no --plot");
  const std::optional<std::string> model = settings.Text("model", &what);
  if (!model)
    throw Error("--model: no model given (a URDF or .osim path or one of " +
                std::string(kModelSpecHelp) + ")");
  if (model->size() > 5 && model->ends_with(".urdf")) RequireFile(*model, what);
  r.model_spec = *model;
  r.model = LoadModel(*model, what);

  if (const auto markers = settings.Text("markers", &what)) {
    RequireFile(*markers, what);
    try {
      r.scene.markers = ReadMarkerSet(*markers);
    } catch (const Error& e) {
      throw Error(what + ": " + e.what());
    }
    for (const Marker& m : r.scene.markers.markers) {
      const int link = r.model.FindLink(m.link);
      if (link < 0)
        throw Error(what + ": marker '" + m.name + "' is on link '" + m.link + "', which model " +
                    r.model.name() + " does not have");
      r.scene.marker_links.push_back(link);
    }
  }

  const std::optional<VectorX> q = settings.List("q", &what);
  if (q) CheckSize(*q, r.model.nv(), what, "nv of model " + r.model_spec);
  const std::string q_what = what;
  if (const auto path = settings.Text("trajectory", &what)) {
    if (q) throw Error(q_what + ": give either q or a trajectory, not both");
    r.scene.trajectory = ReadSceneTrajectory(r.model, *path, what);
  }
  r.scene.q = q ? *q : VectorX(VectorX::Zero(r.model.nv()));

  if (const auto path = settings.Text("measured", &what)) {
    RequireFile(*path, what);
    if (!IsMarkerFile(*path))
      throw Error(what + ": '" + *path + "': unknown marker format '" + LowerCaseExtension(*path) +
                  "' (trc, c3d)");
    r.scene.measured = ReadMarkerFile(*path);
    const MarkerTrajectories& m = *r.scene.measured;
    if (m.num_frames() == 0) throw Error(what + ": '" + *path + "' has no frames");
    // A camera cannot frame positions of 1e20 m (its eye and target would coincide in floating
    // point); such values are not marker positions in any unit.
    constexpr double kMaxMarkerDistance = 1e6;  // [m]
    for (int f = 0; f < m.num_frames(); ++f)
      for (int k = 0; k < m.num_markers(); ++k) {
        const Vector3 p = m.Position(f, k);
        if (p.allFinite() && p.lpNorm<Eigen::Infinity>() > kMaxMarkerDistance)
          throw Error(what + ": '" + *path + "': marker " + m.labels[k] + " at frame " +
                      std::to_string(f + 1) + " is " + FormatShortest(p.lpNorm<Eigen::Infinity>()) +
                      " m from the origin, beyond 1e6 m: not a position in any length unit");
      }
  }
  if (const auto up = settings.Text("lab_up", &what)) {
    if (Config::EnumFromText<bool>(*up, what, {{"z", false}, {"y", true}})) {
      // OpenSim's lab convention (y up) to the z-up world: (x, y, z) -> (x, -z, y).
      const Matrix3 R = (Matrix3() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();
      r.scene.measured_to_world = R;
    }
  }
  r.scene.time = settings.Number("time", &what);

  if (const auto a = settings.Number("azimuth", &what)) r.scene.azimuth = *a;
  if (const auto e = settings.Number("elevation", &what)) {
    if (!(std::abs(*e) < 90.0))
      throw Error(what + ": '" + FormatShortest(*e) + "' must lie strictly between -90 and 90");
    r.scene.elevation = *e;
  }
  if (const auto d = settings.Number("distance", &what)) {
    if (!(*d > 0.0)) throw Error(what + ": the camera distance must be > 0 m");
    r.scene.distance = *d;
  }
  if (const auto t = settings.List("target", &what)) r.scene.target = ParsePoint(*t, what);
  if (const auto e = settings.List("eye", &what)) r.scene.eye = ParsePoint(*e, what);
  if (const auto f = settings.Number("fov", &what)) {
    if (!(*f > 0.0 && *f < 180.0))
      throw Error(what + ": the field of view must be in (0, 180) deg");
    r.scene.fov = *f;
  }
  r.scene.width = ParseSize(settings, "width", r.scene.width);
  r.scene.height = ParseSize(settings, "height", r.scene.height);
  if (const auto f = settings.Number("fps", &what)) {
    if (!(*f > 0.0 && *f <= 1000.0)) throw Error(what + ": frames per second must be in (0, 1000]");
    r.scene.fps = *f;
  }
  if (const auto g = settings.Text("ground", &what)) {
    if (*g == "off") {
      r.scene.ground_off = true;
    } else if (*g != "auto") {
      r.scene.ground_auto = false;
      r.scene.ground = ParseNumber(*g, what + " (a height in metres, auto or off)");
    }
  }

  const std::optional<std::string> output = settings.Text("output", &what);
  const std::string output_what = output ? what : "--out";
  if (output) {
    r.scene.output = *output;
  } else if (!args.common.out_dir.empty()) {
    PrepareOutputDirectory(args.common.out_dir, "--out");
    r.scene.output = (std::filesystem::path(args.common.out_dir) /
                      (r.scene.trajectory ? "render.mp4" : "render.png"))
                         .string();
  } else {
    throw Error(
        "--output: no output file given (a .png picture, or for a trajectory a .mp4 or "
        ".avi video or a folder name for PNG frames; or --out DIR)");
  }
  if (r.scene.video() && !r.scene.trajectory)
    throw Error(output_what + ": '" + r.scene.output +
                "' is a video or image sequence, which needs a trajectory; a single "
                "configuration renders to a .png file");
  const std::filesystem::path folder = std::filesystem::path(r.scene.output).parent_path();
  if (!folder.empty()) PrepareOutputDirectory(folder, output_what);
  return r;
}

int Run(const Request& r) {
  if (r.plot) {
    const SceneResult result =
        PlotTableColumns(*r.plot, std::filesystem::path(r.plot_path).filename().string(), r.width,
                         r.height, r.output);
    Progress(kName, "wrote " + result.written);
    std::cout << result.line << "\n";
    return kExitSuccess;
  }
  ProgressReporter reporter(&std::cerr, StderrProgressOptions(std::string("motid ").append(kName)));
  SceneOptions scene = r.scene;
  scene.frame_progress = [&reporter](long done, long total) {
    reporter.Update(done, total, "frames");
  };
  const SceneResult result = RenderScene(r.model, scene);
  reporter.Finish();
  Progress(kName, "wrote " + result.written);
  std::cout << result.line << "\n";
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddRenderCommand(CLI::App* command) {
  auto args = std::make_shared<RenderArgs>();
  AddCommonOptions(command, &args->common);
  args->keys.Add(
      command,
      {{"model",
        {"MODEL", "a URDF or .osim file or a built-in model: " + std::string(kModelSpecHelp)}},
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
        {"FILE",
         ".png picture; with a trajectory .mp4, .avi or a name for a folder of PNG frames"}},
       {"fps", {"HZ", "video frame rate (default: that of the trajectory)"}},
       {"ground", {"Z", "ground grid height [m], auto (the lowest point, default) or off"}},
       {"plot", {"FILE", "instead of a model: plot the columns of a .csv/.mot/.sto over time"}},
       {"columns", {"NAMES", "comma-separated columns for --plot (default: the first 12)"}}});
  command->footer(
      "A still picture of one configuration (--q, or the --time row of a trajectory) to a .png, or "
      "a trajectory to a video. Measured markers are matched to model markers by name; unmatched "
      "ones are drawn alone. --plot FILE --output X.png plots table columns over time instead. "
      "Config "
      "keys: the option names with '_' for '-'.");
  return [args] { return Run(Resolve(*args)); };
}

}  // namespace motid::app
