#include "excite_config.h"

#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>

#include "motid/model/coordinate_names.h"
#include "parameters_config.h"

namespace motid::app {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Model ReadModel(const Config& r, const YAML::Node& root) {
  ModelLoadOptions options;
  options.read_geometry = false;
  options.reject_zero_inertia = true;  // unless point_mass: the criteria need every inertia
  if (const YAML::Node z = root["urdf_zero_inertia"])
    options.zero_inertia_as_point_mass =
        r.Enum<bool>(z, "urdf_zero_inertia", {{"reject", false}, {"point_mass", true}});
  return r.LoadModelAt(root["model"], "model", options);
}

LinkPoint ReadPoint(const Config& r, const Model& model, const YAML::Node& node,
                    const std::string& key, const char* link_key, const char* offset_key) {
  if (!node[link_key]) throw Error(r.Where(node, key) + ": needs '" + link_key + "'");
  const std::string name = r.String(node[link_key], key + "." + link_key);
  LinkPoint p;
  p.link = model.FindLink(name);
  if (p.link < 0)
    throw Error(r.Where(node[link_key], key + "." + link_key) + ": no link '" + name + "'");
  if (node[offset_key])
    p.offset = r.Numbers(node[offset_key], key + "." + offset_key, 3, true, true);
  return p;
}

void ParseTrajectory(const Config& r, const YAML::Node& node, ExciteRequest* request) {
  ExcitationTrajectoryOptions* req = &request->options.trajectory;
  r.Keys(node, "trajectory",
         {"kind", "duration", "start_position", "harmonics", "base_frequency_hz", "degree",
          "spacing"});
  const int nv = request->model.nv();
  if (node["kind"]) {
    req->kind = r.Enum<ExcitationTrajectoryKind>(node["kind"], "trajectory.kind",
                                                 {{"fourier", ExcitationTrajectoryKind::kFourier},
                                                  {"bspline", ExcitationTrajectoryKind::kBSpline}});
  }
  if (node["duration"]) req->duration = r.Positive(node["duration"], "trajectory.duration");
  if (node["start_position"])
    req->start_position =
        r.Numbers(node["start_position"], "trajectory.start_position", nv, true, true);
  if (node["harmonics"])
    req->harmonics = r.Integer(node["harmonics"], "trajectory.harmonics", 1, kMaxBases);
  if (node["base_frequency_hz"])
    req->base_frequency_hz = r.Positive(node["base_frequency_hz"], "trajectory.base_frequency_hz");
  if (node["degree"]) req->degree = r.Integer(node["degree"], "trajectory.degree", 3, 15);
  if (node["spacing"]) req->spacing = r.Positive(node["spacing"], "trajectory.spacing");
}

void ParseLimits(const Config& r, const YAML::Node& node, ExciteRequest* request) {
  DesignExcitationOptions* req = &request->options;
  r.Keys(node, "limits",
         {"q_lower", "q_upper", "qd_max", "qdd_max", "tau_max", "position_margin", "workspace",
          "distances"});
  const int nv = request->model.nv();
  if (node["q_lower"]) req->q_lower = r.Numbers(node["q_lower"], "limits.q_lower", nv, true, true);
  if (node["q_upper"]) req->q_upper = r.Numbers(node["q_upper"], "limits.q_upper", nv, true, true);
  const std::pair<const char*, VectorX*> maxima[] = {
      {"qd_max", &req->qd_max}, {"qdd_max", &req->qdd_max}, {"tau_max", &req->tau_max}};
  for (const auto& [k, target] : maxima) {
    if (!node[k]) continue;
    const std::string key = std::string("limits.") + k;
    *target = r.Numbers(node[k], key, nv, true, true);
    if (!(target->array() > 0.0).all())
      throw Error(r.Where(node[k], key) + ": every entry must be > 0");
  }
  if (node["position_margin"])
    request->position_margin = r.NonNegative(node["position_margin"], "limits.position_margin");
  if (const YAML::Node w = node["workspace"]) {
    if (!w.IsSequence()) throw Error(r.Where(w, "limits.workspace") + ": expected a list");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string key = "limits.workspace[" + std::to_string(i) + "]";
      r.Keys(w[i], key, {"link", "offset", "lower", "upper"});
      Term t;
      t.name = "workspace[" + std::to_string(i) + "]";
      t.quantity = Quantity::kPointPosition;
      t.kind = TermKind::kBounds;
      t.point = ReadPoint(r, request->model, w[i], key, "link", "offset");
      t.lower = w[i]["lower"] ? r.Numbers(w[i]["lower"], key + ".lower", 3, true, true)
                              : VectorX::Constant(3, -kInf);
      t.upper = w[i]["upper"] ? r.Numbers(w[i]["upper"], key + ".upper", 3, true, true)
                              : VectorX::Constant(3, kInf);
      req->extra_terms.push_back(t);
    }
  }
  if (const YAML::Node d = node["distances"]) {
    if (!d.IsSequence()) throw Error(r.Where(d, "limits.distances") + ": expected a list");
    for (std::size_t i = 0; i < d.size(); ++i) {
      const std::string key = "limits.distances[" + std::to_string(i) + "]";
      r.Keys(d[i], key, {"link", "offset", "other_link", "other_offset", "min"});
      Term t;
      t.name = "distance[" + std::to_string(i) + "]";
      t.quantity = Quantity::kPointDistance;
      t.kind = TermKind::kBounds;
      t.point = ReadPoint(r, request->model, d[i], key, "link", "offset");
      t.other = ReadPoint(r, request->model, d[i], key, "other_link", "other_offset");
      if (!d[i]["min"]) throw Error(r.Where(d[i], key) + ": needs 'min' [m]");
      t.lower = VectorX::Constant(1, r.Positive(d[i]["min"], key + ".min"));
      t.upper = VectorX::Constant(1, kInf);
      req->extra_terms.push_back(t);
    }
  }
}

}  // namespace

ExciteRequest ReadExciteRequest(const ExciteArgs& args) {
  if (args.common.config_path.empty())
    throw Error("CONFIG: motid excite needs a config file (see docs/excitation.md)");
  Config config = Config::Load(args.common.config_path);
  for (const auto& [text, key, option] :
       {std::tuple{&args.max_iterations, "solver.max_iterations", "--max-iterations"},
        std::tuple{&args.starts, "solver.starts", "--starts"},
        std::tuple{&args.seed, "solver.seed", "--seed"},
        std::tuple{&args.threads, "solver.threads", "--threads"}})
    if (!text->empty()) config.Override(key, *text, option);
  const YAML::Node& root = config.root();
  config.Keys(root, "",
              {"project_root", "model", "urdf_zero_inertia", "parameters", "trajectory", "limits",
               "criterion", "solver", "output"});
  const Config& r = config;
  ExciteRequest req;
  DesignExcitationOptions& o = req.options;
  ExcitationTrajectoryOptions& traj = o.trajectory;
  req.config_path = args.common.config_path;
  if (!root["model"]) throw Error(config.path() + ": missing key 'model'");
  req.model_spec = r.String(root["model"], "model");
  req.model = ReadModel(r, root);
  const int nv = req.model.nv();
  for (const Link& l : req.model.links())
    if (l.nv > 1)
      throw Error(r.Where(root["model"], "model") + ": joint '" + l.joint_name +
                  "' has several coordinates; excitation design needs 1-DOF joints");

  if (const YAML::Node p = root["parameters"]) ReadRegressorParameters(r, p, &o.regressor);

  // Limits: the URDF's, then the config's.
  o.q_lower = VectorX::Constant(nv, -kInf);
  o.q_upper = VectorX::Constant(nv, kInf);
  o.qd_max = VectorX::Constant(nv, kInf);
  o.qdd_max = VectorX::Constant(nv, kInf);
  o.tau_max = VectorX::Constant(nv, kInf);
  for (const Link& l : req.model.links()) {
    if (l.nv != 1) continue;
    o.q_lower[l.idx_v] = l.limits.lower;
    o.q_upper[l.idx_v] = l.limits.upper;
    o.qd_max[l.idx_v] = l.limits.velocity;
    o.tau_max[l.idx_v] = l.limits.effort;
  }
  if (root["limits"]) ParseLimits(r, root["limits"], &req);
  for (int j = 0; j < nv; ++j)
    if (!(o.q_lower[j] + 2.0 * req.position_margin < o.q_upper[j]))
      throw Error(config.path() + ": limits: joint " + CoordinateNames(req.model)[j] +
                  " has an empty position range");
  o.q_lower.array() += req.position_margin;
  o.q_upper.array() -= req.position_margin;

  if (!root["trajectory"]) throw Error(config.path() + ": missing key 'trajectory'");
  ParseTrajectory(r, root["trajectory"], &req);
  if (traj.start_position.size() == 0) {
    traj.start_position = VectorX::Zero(nv);
    for (int j = 0; j < nv; ++j)
      if (std::isfinite(o.q_lower[j]) && std::isfinite(o.q_upper[j]))
        traj.start_position[j] = 0.5 * (o.q_lower[j] + o.q_upper[j]);
  }
  for (int j = 0; j < nv; ++j)
    if (!(traj.start_position[j] >= o.q_lower[j] && traj.start_position[j] <= o.q_upper[j]))
      throw Error(r.Where(root["trajectory"], "trajectory.start_position") + ": joint " +
                  CoordinateNames(req.model)[j] + " starts outside its position limits");
  if (traj.kind == ExcitationTrajectoryKind::kBSpline) {
    const double spans = traj.duration / traj.spacing;
    if (!(spans <= kMaxBases))
      throw Error(r.Where(root["trajectory"], "trajectory.spacing") + ": " + FormatShortest(spans) +
                  " spans of the B-spline, more than the bound of " + std::to_string(kMaxBases));
    if (std::abs(spans - std::round(spans)) > 1e-9 * std::max(1.0, spans))
      throw Error(r.Where(root["trajectory"], "trajectory.spacing") +
                  ": the duration must be a whole number of spacings");
  }

  if (const YAML::Node c = root["criterion"]) {
    r.Keys(c, "criterion", {"kind", "combined_weight", "rate_hz"});
    if (c["kind"]) {
      o.criterion.criterion =
          r.Enum<ExcitationCriterion>(c["kind"], "criterion.kind",
                                      {{"condition_number", ExcitationCriterion::kConditionNumber},
                                       {"log_determinant", ExcitationCriterion::kLogDeterminant},
                                       {"combined", ExcitationCriterion::kCombined}});
    }
    if (c["combined_weight"])
      o.criterion.combined_weight =
          r.NonNegative(c["combined_weight"], "criterion.combined_weight");
    if (c["rate_hz"]) o.criterion_rate_hz = r.Positive(c["rate_hz"], "criterion.rate_hz");
  }
  if (const YAML::Node s = root["solver"]) {
    r.Keys(s, "solver",
           {"starts", "seed", "max_iterations", "baseline", "random_scale", "initial_penalty",
            "penalty_growth", "penalty_stages", "penalty_margin", "penalty_rate_hz", "threads"});
    ExcitationDesignOptions& d = o.design;
    if (s["starts"]) d.num_starts = r.Integer(s["starts"], "solver.starts", 1, kMaxStarts);
    if (s["seed"]) d.seed = static_cast<std::uint64_t>(r.Integer(s["seed"], "solver.seed", 0));
    if (s["max_iterations"])
      d.max_iterations = r.Integer(s["max_iterations"], "solver.max_iterations", 0);
    if (s["baseline"]) d.num_baseline = r.Integer(s["baseline"], "solver.baseline", 1, kMaxStarts);
    if (s["random_scale"]) d.random_scale = r.Positive(s["random_scale"], "solver.random_scale");
    if (s["initial_penalty"])
      d.initial_penalty = r.Positive(s["initial_penalty"], "solver.initial_penalty");
    if (s["penalty_growth"]) {
      d.penalty_growth = r.Positive(s["penalty_growth"], "solver.penalty_growth");
      if (!(d.penalty_growth > 1.0))
        throw Error(r.Where(s["penalty_growth"], "solver.penalty_growth") + ": must be > 1");
    }
    if (s["penalty_stages"])
      d.max_penalty_stages = r.Integer(s["penalty_stages"], "solver.penalty_stages", 1, 1000);
    if (s["penalty_margin"])
      d.penalty_margin = r.NonNegative(s["penalty_margin"], "solver.penalty_margin");
    if (s["penalty_rate_hz"])
      o.penalty_rate_hz = r.Positive(s["penalty_rate_hz"], "solver.penalty_rate_hz");
    if (s["threads"]) d.num_threads = r.Threads(s["threads"], "solver.threads");
  }
  if (const YAML::Node out = root["output"]) {
    r.Keys(out, "output", {"rate_hz", "check_rate_hz"});
    if (out["rate_hz"]) o.output_rate_hz = r.Positive(out["rate_hz"], "output.rate_hz");
    if (out["check_rate_hz"])
      o.check_rate_hz = r.Positive(out["check_rate_hz"], "output.check_rate_hz");
  }
  // Every time grid of the design, checked before anything is sampled.
  for (const auto& [section, key, rate] :
       {std::tuple{"criterion", "rate_hz", o.criterion_rate_hz},
        std::tuple{"solver", "penalty_rate_hz", o.penalty_rate_hz},
        std::tuple{"output", "rate_hz", o.output_rate_hz},
        std::tuple{"output", "check_rate_hz", o.check_rate_hz}}) {
    const std::string name = std::string(section).append(".").append(key);
    const YAML::Node node = root[section] ? root[section][key] : YAML::Node();
    CheckGridSamples(traj.duration, rate, node ? r.Where(node, name) : config.path() + ": " + name);
  }
  req.out_dir = args.common.out_dir;
  if (!req.out_dir.empty()) PrepareOutputDirectory(req.out_dir, "--out");
  return req;
}

}  // namespace motid::app
