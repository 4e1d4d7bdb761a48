#include "calibrate_config.h"

#include <cmath>
#include <limits>

#include "motid/io/marker_set.h"
#include "motid/model/coordinate_names.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

VectorX MarkerWeights(const Config& in, const YAML::Node& node, const std::string& key,
                      const MarkerSet& markers, double default_weight) {
  VectorX w = VectorX::Constant(markers.size(), default_weight);
  if (!node) return w;
  if (!node.IsMap()) throw Error(in.Where(node, key) + ": expected a mapping marker: weight");
  if (node["default"]) w.setConstant(in.Number(node["default"], key + ".default"));
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    if (name == "default") continue;
    const int m = markers.Find(name);
    if (m < 0)
      throw Error(in.Where(entry.first, key + "." + name) + ": no marker '" + name +
                  "' in the marker set");
    w[m] = in.Number(entry.second, key + "." + name);
  }
  for (int m = 0; m < w.size(); ++m)
    if (!(w[m] >= 0.0) || !std::isfinite(w[m]))
      throw Error(in.Where(node, key) + ": weight of '" + markers.markers[m].name +
                  "' must be finite and >= 0");
  return w;
}

TrialSpec ReadTrialSpec(const Config& in, const YAML::Node& node, const std::string& key,
                        const MarkerSet& markers, double default_weight) {
  in.Keys(node, key, {"file", "time", "calibration_frames", "marker_weights"});
  TrialSpec spec;
  spec.where = in.Where(node, key);
  if (!node["file"]) throw Error(spec.where + ": missing key 'file'");
  spec.file = in.Path(node["file"], key + ".file");
  if (node["time"]) {
    spec.time = in.Numbers(node["time"], key + ".time", 2, false);
    if (!((*spec.time)[0] <= (*spec.time)[1]))
      throw Error(in.Where(node["time"], key + ".time") + ": start must not exceed end");
  }
  if (node["calibration_frames"])
    spec.calibration_frames =
        in.Integer(node["calibration_frames"], key + ".calibration_frames", 0);
  spec.weights =
      MarkerWeights(in, node["marker_weights"], key + ".marker_weights", markers, default_weight);
  return spec;
}

// Free parameters from the geometry section.
std::vector<GeometryParameter> ReadGeometry(const Config& in, const YAML::Node& node,
                                            const Model& model, const MarkerSet& markers,
                                            double* marker_noise) {
  std::vector<GeometryParameter> params;
  if (!node) return params;
  in.Keys(node, "geometry", {"scale", "joint_offsets", "marker_offsets", "marker_noise"});
  const auto bound_sigma = [&](const YAML::Node& n, const std::string& key, double* lower,
                               double* upper, double* sigma, bool offsets) {
    if (offsets && n["bound"]) {
      *upper = in.Number(n["bound"], key + ".bound");
      *lower = -*upper;
      if (!(*upper > 0.0)) throw Error(in.Where(n["bound"], key + ".bound") + ": must be > 0");
    }
    if (!offsets && n["lower"]) *lower = in.Number(n["lower"], key + ".lower");
    if (!offsets && n["upper"]) *upper = in.Number(n["upper"], key + ".upper");
    if (n["sigma"]) {
      *sigma = in.Number(n["sigma"], key + ".sigma");
      if (!(*sigma > 0.0)) throw Error(in.Where(n["sigma"], key + ".sigma") + ": must be > 0");
    }
  };
  if (const YAML::Node s = node["scale"]) {
    in.Keys(s, "geometry.scale", {"mode", "links", "lower", "upper", "sigma"});
    const std::string mode = s["mode"] ? in.String(s["mode"], "geometry.scale.mode") : "uniform";
    if (mode != "uniform" && mode != "per_axis")
      throw Error(in.Where(s["mode"], "geometry.scale.mode") +
                  ": expected uniform or per_axis, got '" + mode + "'");
    double lower = 0.5, upper = 2.0, sigma = kInf;
    bound_sigma(s, "geometry.scale", &lower, &upper, &sigma, false);
    if (!(lower <= 1.0 && 1.0 <= upper))
      throw Error(in.Where(s, "geometry.scale") + ": lower <= 1 <= upper is required");
    std::vector<int> links;
    const std::vector<std::string> names =
        s["links"] ? in.Strings(s["links"], "geometry.scale.links", true)
                   : std::vector<std::string>{};
    if (names.empty() || (names.size() == 1 && names[0] == "all")) {
      for (int i = 0; i < model.num_links(); ++i) links.push_back(i);
    } else {
      for (const std::string& name : names) {
        const int i = model.FindLink(name);
        if (i < 0)
          throw Error(in.Where(s["links"], "geometry.scale.links") + ": no link '" + name +
                      "' in model " + model.name());
        links.push_back(i);
      }
    }
    for (int i : links) {
      for (int a = (mode == "uniform" ? -1 : 0); a < (mode == "uniform" ? 0 : 3); ++a) {
        GeometryParameter p;
        p.kind = GeometryParameterKind::kScale;
        p.index = i;
        p.axis = a;
        p.lower = lower;
        p.upper = upper;
        p.prior_sigma = sigma;
        p.name = "scale:" + model.link(i).name + (a < 0 ? "" : std::string(":") + "xyz"[a]);
        params.push_back(p);
      }
    }
  }
  if (const YAML::Node j = node["joint_offsets"]) {
    in.Keys(j, "geometry.joint_offsets", {"joints", "bound", "sigma"});
    double lower = -0.05, upper = 0.05, sigma = kInf;
    bound_sigma(j, "geometry.joint_offsets", &lower, &upper, &sigma, true);
    if (!j["joints"]) throw Error(in.Where(j, "geometry.joint_offsets") + ": missing 'joints'");
    for (const std::string& name : in.Strings(j["joints"], "geometry.joint_offsets.joints", true)) {
      const int i = model.FindJoint(name);
      if (i < 0)
        throw Error(in.Where(j["joints"], "geometry.joint_offsets.joints") + ": no joint '" + name +
                    "' in model " + model.name());
      if (model.parent(i) < 0)
        throw Error(in.Where(j["joints"], "geometry.joint_offsets.joints") + ": joint '" + name +
                    "' connects to the world; its placement is not calibrated");
      for (int a = 0; a < 3; ++a) {
        GeometryParameter p;
        p.kind = GeometryParameterKind::kJointOffset;
        p.index = i;
        p.axis = a;
        p.lower = lower;
        p.upper = upper;
        p.prior_sigma = sigma;
        p.name = "joint_offset:" + name + ":" + "xyz"[a];
        params.push_back(p);
      }
    }
  }
  if (const YAML::Node groups = node["marker_offsets"]) {
    // One group {markers, bound, sigma} or a list of them; a later group overrides an earlier one
    // for the markers it names.
    struct Setting {
      double lower, upper, sigma;
    };
    std::map<int, Setting> settings;
    const bool list = groups.IsSequence();
    for (std::size_t gi = 0; gi < (list ? groups.size() : 1); ++gi) {
      const YAML::Node m = list ? groups[gi] : groups;
      std::string key = "geometry.marker_offsets";
      if (list) key.append("[").append(std::to_string(gi)).append("]");
      in.Keys(m, key, {"markers", "bound", "sigma"});
      Setting setting{-0.05, 0.05, kInf};
      bound_sigma(m, key, &setting.lower, &setting.upper, &setting.sigma, true);
      const std::vector<std::string> names = m["markers"]
                                                 ? in.Strings(m["markers"], key + ".markers", true)
                                                 : std::vector<std::string>{"all"};
      if (names.size() == 1 && names[0] == "all") {
        for (int k = 0; k < markers.size(); ++k)
          if (!markers.markers[k].fixed) settings[k] = setting;
      } else {
        for (const std::string& name : names) {
          const int k = markers.Find(name);
          if (k < 0)
            throw Error(in.Where(m["markers"], key + ".markers") + ": no marker '" + name +
                        "' in the marker set");
          settings[k] = setting;
        }
      }
    }
    for (const auto& [k, setting] : settings)
      for (int a = 0; a < 3; ++a) {
        GeometryParameter p;
        p.kind = GeometryParameterKind::kMarkerOffset;
        p.index = k;
        p.axis = a;
        p.lower = setting.lower;
        p.upper = setting.upper;
        p.prior_sigma = setting.sigma;
        p.name = "marker_offset:" + markers.markers[k].name + ":" + "xyz"[a];
        params.push_back(p);
      }
  }
  if (node["marker_noise"]) {
    *marker_noise = in.Number(node["marker_noise"], "geometry.marker_noise");
    if (!(*marker_noise > 0.0))
      throw Error(in.Where(node["marker_noise"], "geometry.marker_noise") + ": must be > 0");
  }
  return params;
}

}  // namespace

CalibrateRequest ReadCalibrateRequest(const CalibrateArgs& args) {
  if (args.common.config_path.empty()) throw Error("CONFIG: a config file is required");
  const Config config = Config::Load(args.common.config_path);
  const Config& in = config;
  const YAML::Node root = config.root();
  config.Keys(root, "",
              {"project_root", "model", "marker_set", "add_markers", "marker_map", "lab_up",
               "static", "motion", "coordinate_tasks", "geometry", "robust_loss", "ik",
               "calibration_iterations", "upper_body_markers", "video"});
  CalibrateRequest r;
  for (const char* key : {"model", "marker_set", "motion"})
    if (!root[key]) throw Error(config.path() + ": missing key '" + std::string(key) + "'");
  r.model = in.LoadModelAt(root["model"], "model");
  const std::filesystem::path marker_set = in.Path(root["marker_set"], "marker_set");
  try {
    r.markers = ReadMarkerSet(marker_set);
  } catch (const Error& e) {
    throw Error(in.Where(root["marker_set"], "marker_set") + ": " + e.what());
  }
  if (const YAML::Node add = root["add_markers"]) {
    if (!add.IsSequence()) throw Error(in.Where(add, "add_markers") + ": expected a list");
    for (std::size_t i = 0; i < add.size(); ++i) {
      const std::string key = "add_markers[" + std::to_string(i) + "]";
      in.Keys(add[i], key, {"name", "link", "offset", "weight"});
      if (!add[i]["name"] || !add[i]["link"] || !add[i]["offset"])
        throw Error(in.Where(add[i], key) + ": name, link and offset are required");
      Marker m;
      m.name = in.String(add[i]["name"], key + ".name");
      m.link = in.String(add[i]["link"], key + ".link");
      m.offset = in.Numbers(add[i]["offset"], key + ".offset", 3, false);
      if (r.markers.Find(m.name) >= 0)
        throw Error(in.Where(add[i], key) + ": marker '" + m.name + "' already exists");
      if (r.model.FindLink(m.link) < 0)
        throw Error(in.Where(add[i]["link"], key + ".link") + ": no link '" + m.link +
                    "' in model " + r.model.name());
      r.markers.markers.push_back(m);
    }
  }
  for (const Marker& m : r.markers.markers)
    if (r.model.FindLink(m.link) < 0)
      throw Error(in.Where(root["marker_set"], "marker_set") + ": marker '" + m.name +
                  "' is on link '" + m.link + "', which model " + r.model.name() + " lacks");
  if (const YAML::Node map = root["marker_map"]) {
    if (!map.IsMap()) throw Error(in.Where(map, "marker_map") + ": expected label: marker");
    for (const auto& entry : map) {
      const std::string label = entry.first.Scalar();
      const std::string name = in.String(entry.second, "marker_map." + label);
      if (r.markers.Find(name) < 0)
        throw Error(in.Where(entry.second, "marker_map." + label) + ": no marker '" + name +
                    "' in the marker set");
      r.marker_map[label] = name;
    }
  }
  if (root["lab_up"]) {
    const std::string up = in.String(root["lab_up"], "lab_up");
    if (up != "y" && up != "z")
      throw Error(in.Where(root["lab_up"], "lab_up") + ": expected y or z, got '" + up + "'");
    r.lab_up = up[0];
  }
  if (root["static"]) r.static_trial = ReadTrialSpec(in, root["static"], "static", r.markers, 1.0);
  r.motion = ReadTrialSpec(in, root["motion"], "motion", r.markers, 1.0);
  if (const YAML::Node tasks = root["coordinate_tasks"]) {
    if (!tasks.IsMap())
      throw Error(in.Where(tasks, "coordinate_tasks") + ": expected coordinate: {value, weight}");
    const std::vector<std::string> names = CoordinateNames(r.model);
    for (const auto& entry : tasks) {
      const std::string name = entry.first.Scalar();
      const std::string key = "coordinate_tasks." + name;
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end())
        throw Error(in.Where(entry.first, key) + ": no coordinate '" + name + "' in model " +
                    r.model.name() + " (names are <joint> or <joint>[k])");
      in.Keys(entry.second, key, {"value", "weight"});
      CoordinateTask t;
      t.coordinate = static_cast<int>(it - names.begin());
      if (entry.second["value"]) t.value = in.Number(entry.second["value"], key + ".value");
      if (entry.second["weight"]) t.weight = in.Number(entry.second["weight"], key + ".weight");
      if (!(t.weight >= 0.0)) throw Error(in.Where(entry.second, key) + ": weight must be >= 0");
      r.tasks.push_back(t);
    }
  }
  r.parameters = ReadGeometry(in, root["geometry"], r.model, r.markers, &r.marker_noise);
  if (root["robust_loss"]) {
    r.robust_loss = in.Number(root["robust_loss"], "robust_loss");
    if (!(r.robust_loss >= 0.0))
      throw Error(in.Where(root["robust_loss"], "robust_loss") + ": must be >= 0 [m]");
  }
  if (const YAML::Node ik = root["ik"]) {
    in.Keys(ik, "ik", {"threads", "chunk_frames", "max_iterations", "min_markers_per_body"});
    if (ik["threads"]) r.ik.threads = in.Integer(ik["threads"], "ik.threads", 0);
    if (ik["chunk_frames"])
      r.ik.chunk_frames = in.Integer(ik["chunk_frames"], "ik.chunk_frames", 1);
    if (ik["max_iterations"])
      r.ik.max_iterations = in.Integer(ik["max_iterations"], "ik.max_iterations", 1);
    if (ik["min_markers_per_body"])
      r.ik.min_markers_per_body =
          in.Integer(ik["min_markers_per_body"], "ik.min_markers_per_body", 1);
  }
  if (args.threads > 0) r.ik.threads = args.threads;
  if (root["calibration_iterations"])
    r.calibration_iterations =
        in.Integer(root["calibration_iterations"], "calibration_iterations", 1);
  if (root["upper_body_markers"])
    for (const std::string& name :
         in.Strings(root["upper_body_markers"], "upper_body_markers", true)) {
      if (r.markers.Find(name) < 0)
        throw Error(in.Where(root["upper_body_markers"], "upper_body_markers") + ": no marker '" +
                    name + "' in the marker set");
      r.upper_body.insert(name);
    }
  if (const YAML::Node v = root["video"]) {
    in.Keys(v, "video", {"every", "width", "height", "fps", "enabled"});
    if (v["every"]) r.video_every = in.Integer(v["every"], "video.every", 1);
    if (v["width"]) r.video_width = in.Integer(v["width"], "video.width", 64);
    if (v["height"]) r.video_height = in.Integer(v["height"], "video.height", 64);
    if (v["fps"]) r.video_fps = in.Number(v["fps"], "video.fps");
    if (v["enabled"]) r.video = in.String(v["enabled"], "video.enabled") != "false";
  }
  if (args.no_video) r.video = false;
  return r;
}

}  // namespace motid::app
