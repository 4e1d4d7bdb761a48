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
  in.Keys(
      root, "",
      {"project_root", "model", "coordinates", "coordinates_in_degrees", "time", "lowpass_hz",
       "external_loads", "force_plates", "plot_columns", "reduce_residuals", "segment_parameters"});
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
  if (const YAML::Node& rr = root["reduce_residuals"]) {
    const std::string k = "reduce_residuals";
    in.Keys(rr, k,
            {"knot_spacing_s", "degree", "force_scale_n", "moment_scale_nm", "angle_scale_deg",
             "translation_scale_m", "max_angle_change_deg", "max_translation_change_m",
             "max_iterations"});
    ResidualReductionOptions o;
    if (rr["knot_spacing_s"])
      o.knot_spacing = in.Positive(rr["knot_spacing_s"], k + ".knot_spacing_s");
    if (rr["degree"]) o.degree = in.Integer(rr["degree"], k + ".degree", 3, 5);
    if (rr["force_scale_n"]) o.force_scale = in.Positive(rr["force_scale_n"], k + ".force_scale_n");
    if (rr["moment_scale_nm"])
      o.moment_scale = in.Positive(rr["moment_scale_nm"], k + ".moment_scale_nm");
    if (rr["angle_scale_deg"])
      o.angle_scale_deg = in.Positive(rr["angle_scale_deg"], k + ".angle_scale_deg");
    if (rr["translation_scale_m"])
      o.translation_scale = in.Positive(rr["translation_scale_m"], k + ".translation_scale_m");
    if (rr["max_angle_change_deg"])
      o.max_angle_change_deg = in.Positive(rr["max_angle_change_deg"], k + ".max_angle_change_deg");
    if (rr["max_translation_change_m"])
      o.max_translation_change =
          in.Positive(rr["max_translation_change_m"], k + ".max_translation_change_m");
    if (rr["max_iterations"])
      o.max_iterations = in.Integer(rr["max_iterations"], k + ".max_iterations", 1, 10000);
    r.reduce_residuals = o;
  }
  if (const YAML::Node& sp = root["segment_parameters"]) {
    const std::string k = "segment_parameters";
    in.Keys(sp, k, {"fit_fraction", "prior_weight", "body_mass_kg", "symmetric_sides", "apply"});
    TrialSegmentsOptions o;
    if (sp["fit_fraction"]) o.fit_fraction = in.Positive(sp["fit_fraction"], k + ".fit_fraction");
    if (sp["prior_weight"])
      o.identification.prior_weight = in.Positive(sp["prior_weight"], k + ".prior_weight");
    if (sp["body_mass_kg"])
      o.identification.body_mass = in.Positive(sp["body_mass_kg"], k + ".body_mass_kg");
    if (sp["symmetric_sides"])
      o.symmetric_sides = in.Bool(sp["symmetric_sides"], k + ".symmetric_sides");
    if (sp["apply"]) o.apply = in.Bool(sp["apply"], k + ".apply");
    r.segment_parameters = o;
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
