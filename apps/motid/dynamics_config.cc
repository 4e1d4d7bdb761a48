#include "dynamics_config.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "motid/dynamics/inverse_dynamics_setup.h"

namespace motid::app {

namespace {

bool IsXml(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".xml";
}

}  // namespace

DynamicsConfig ReadDynamicsConfig(const Config& in) {
  const YAML::Node& root = in.root();
  in.Keys(root, "",
          {"project_root", "model", "coordinates", "coordinates_in_degrees", "time", "lowpass_hz",
           "external_loads", "force_plates", "plot_columns"});
  DynamicsConfig c;
  c.source = in.path();
  DynamicsRequest& r = c.request;
  r.model = in.Path(in.Require("model", "the model file (.osim or .urdf)"), "model");
  r.coordinates = in.Path(in.Require("coordinates", "the coordinates file (.mot, .sto or .csv)"),
                          "coordinates");
  if (root["coordinates_in_degrees"])
    r.coordinates_in_degrees = in.Bool(root["coordinates_in_degrees"], "coordinates_in_degrees");
  if (root["time"]) {
    const VectorX t = in.Numbers(root["time"], "time", 2, false);
    if (!(t[0] <= t[1]))
      throw Error(in.Where(root["time"], "time") + ": the start must not be after the end");
    r.trial.start_time = t[0];
    r.trial.end_time = t[1];
  }
  if (root["lowpass_hz"]) r.trial.cutoff_hz = in.Number(root["lowpass_hz"], "lowpass_hz");
  if (root["external_loads"] && root["force_plates"])
    throw Error(in.Where(root["force_plates"], "force_plates") +
                ": give external_loads or force_plates, not both");
  if (root["external_loads"]) r.external_loads = in.Path(root["external_loads"], "external_loads");
  if (const YAML::Node& fp = root["force_plates"]) {
    in.Keys(fp, "force_plates", {"file", "bodies", "feet", "threshold_n"});
    if (!fp["file"]) throw Error(in.Where(fp, "force_plates") + ": missing key 'file'");
    r.c3d = in.Path(fp["file"], "force_plates.file");
    if (fp["bodies"]) {
      r.plate_bodies = in.Strings(fp["bodies"], "force_plates.bodies");
      for (std::string& b : r.plate_bodies)
        if (b == "none") b.clear();
    }
    if (fp["feet"]) r.foot_bodies = in.Strings(fp["feet"], "force_plates.feet");
    if (fp["threshold_n"])
      r.plate_cop_threshold = in.NonNegative(fp["threshold_n"], "force_plates.threshold_n");
  }
  if (root["plot_columns"])
    c.plot_columns = in.Integer(root["plot_columns"], "plot_columns", 1, 12);
  std::string why;
  if (!r.IsValid(&why)) throw Error(in.path() + ": " + why);
  return c;
}

DynamicsConfig ReadDynamicsSetup(const std::string& path) {
  DynamicsConfig c;
  c.source = path;
  c.request = RequestFromSetup(ReadInverseDynamicsSetup(path));
  std::string why;
  if (!c.request.IsValid(&why)) throw Error(path + ": " + why);
  return c;
}

DynamicsConfig ReadDynamicsFile(const std::string& path) {
  return IsXml(path) ? ReadDynamicsSetup(path) : ReadDynamicsConfig(Config::Load(path));
}

}  // namespace motid::app
