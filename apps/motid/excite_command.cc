#include "excite_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "json_writer.h"
#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/fourier_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/excite/design.h"
#include "motid/ident/base_parameters.h"
#include "motid/io/csv.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/urdf.h"
#include "motid/viz/plot.h"
#include "parameters_config.h"
#include "version.h"

namespace motid::app {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kName = "excite";
constexpr double kInf = std::numeric_limits<double>::infinity();

struct ExciteArgs {
  CommonOptions common;
  int max_iterations = -1;
  int starts = -1;
  long long seed = -1;
  int threads = -1;
};

// ---- typed reading of config nodes, every error naming file, line and key path ----

// ---- the request ----

enum class TrajectoryKind { kFourier, kBSpline };

struct ExciteRequest {
  std::string config_path;
  std::string model_spec;
  Model model;
  RegressorOptions regressor;
  CriterionOptions criterion;
  TrajectoryKind kind = TrajectoryKind::kFourier;
  double duration = 10.0;
  VectorX start_position;
  int harmonics = 5;
  double base_frequency_hz = 0.0;  // 0: 1 / duration
  int degree = 4;
  double spacing = 0.5;
  VectorX q_lower, q_upper, qd_max, qdd_max, tau_max;
  double position_margin = 0.0;
  std::vector<Term> extra_terms;  // workspace boxes, distances
  double criterion_rate_hz = 10.0;
  double penalty_rate_hz = 20.0;
  double check_rate_hz = 200.0;
  double output_rate_hz = 100.0;
  ExcitationDesignOptions design;
  std::string out_dir;
};

Model ReadModel(const Config& r, const YAML::Node& root) {
  ModelLoadOptions options;
  options.read_geometry = false;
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

void ParseTrajectory(const Config& r, const YAML::Node& node, ExciteRequest* req) {
  r.Keys(node, "trajectory",
         {"kind", "duration", "start_position", "harmonics", "base_frequency_hz", "degree",
          "spacing"});
  const int nv = req->model.nv();
  if (node["kind"]) {
    req->kind = r.Enum<TrajectoryKind>(
        node["kind"], "trajectory.kind",
        {{"fourier", TrajectoryKind::kFourier}, {"bspline", TrajectoryKind::kBSpline}});
  }
  if (node["duration"]) req->duration = r.Positive(node["duration"], "trajectory.duration");
  if (node["start_position"])
    req->start_position =
        r.Numbers(node["start_position"], "trajectory.start_position", nv, true, true);
  if (node["harmonics"]) req->harmonics = r.Integer(node["harmonics"], "trajectory.harmonics", 1);
  if (node["base_frequency_hz"])
    req->base_frequency_hz = r.Positive(node["base_frequency_hz"], "trajectory.base_frequency_hz");
  if (node["degree"]) req->degree = r.Integer(node["degree"], "trajectory.degree", 3);
  if (node["spacing"]) req->spacing = r.Positive(node["spacing"], "trajectory.spacing");
}

void ParseLimits(const Config& r, const YAML::Node& node, ExciteRequest* req) {
  r.Keys(node, "limits",
         {"q_lower", "q_upper", "qd_max", "qdd_max", "tau_max", "position_margin", "workspace",
          "distances"});
  const int nv = req->model.nv();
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
    req->position_margin = r.NonNegative(node["position_margin"], "limits.position_margin");
  if (const YAML::Node w = node["workspace"]) {
    if (!w.IsSequence()) throw Error(r.Where(w, "limits.workspace") + ": expected a list");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string key = "limits.workspace[" + std::to_string(i) + "]";
      r.Keys(w[i], key, {"link", "offset", "lower", "upper"});
      Term t;
      t.name = "workspace[" + std::to_string(i) + "]";
      t.quantity = Quantity::kPointPosition;
      t.kind = TermKind::kBounds;
      t.point = ReadPoint(r, req->model, w[i], key, "link", "offset");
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
      t.point = ReadPoint(r, req->model, d[i], key, "link", "offset");
      t.other = ReadPoint(r, req->model, d[i], key, "other_link", "other_offset");
      if (!d[i]["min"]) throw Error(r.Where(d[i], key) + ": needs 'min' [m]");
      t.lower = VectorX::Constant(1, r.Positive(d[i]["min"], key + ".min"));
      t.upper = VectorX::Constant(1, kInf);
      req->extra_terms.push_back(t);
    }
  }
}

ExciteRequest ResolveRequest(const ExciteArgs& args) {
  if (args.common.config_path.empty())
    throw Error("CONFIG: motid excite needs a config file (see docs/excitation.md)");
  const Config config = Config::Load(args.common.config_path);
  const YAML::Node& root = config.root();
  config.Keys(root, "",
              {"project_root", "model", "urdf_zero_inertia", "parameters", "trajectory", "limits",
               "criterion", "solver", "output"});
  const Config& r = config;
  ExciteRequest req;
  req.config_path = args.common.config_path;
  if (!root["model"]) throw Error(config.path() + ": missing key 'model'");
  req.model_spec = r.String(root["model"], "model");
  req.model = ReadModel(r, root);
  const int nv = req.model.nv();
  for (const Link& l : req.model.links())
    if (l.nv > 1)
      throw Error(r.Where(root["model"], "model") + ": joint '" + l.joint_name +
                  "' has several coordinates; excitation design needs 1-DOF joints");

  if (const YAML::Node p = root["parameters"]) ReadRegressorParameters(r, p, &req.regressor);

  // Limits: the URDF's, then the config's.
  req.q_lower = VectorX::Constant(nv, -kInf);
  req.q_upper = VectorX::Constant(nv, kInf);
  req.qd_max = VectorX::Constant(nv, kInf);
  req.qdd_max = VectorX::Constant(nv, kInf);
  req.tau_max = VectorX::Constant(nv, kInf);
  for (const Link& l : req.model.links()) {
    if (l.nv != 1) continue;
    req.q_lower[l.idx_v] = l.limits.lower;
    req.q_upper[l.idx_v] = l.limits.upper;
    req.qd_max[l.idx_v] = l.limits.velocity;
    req.tau_max[l.idx_v] = l.limits.effort;
  }
  if (root["limits"]) ParseLimits(r, root["limits"], &req);
  for (int j = 0; j < nv; ++j)
    if (!(req.q_lower[j] + 2.0 * req.position_margin < req.q_upper[j]))
      throw Error(config.path() + ": limits: joint " + CoordinateNames(req.model)[j] +
                  " has an empty position range");
  req.q_lower.array() += req.position_margin;
  req.q_upper.array() -= req.position_margin;

  if (!root["trajectory"]) throw Error(config.path() + ": missing key 'trajectory'");
  ParseTrajectory(r, root["trajectory"], &req);
  if (req.start_position.size() == 0) {
    req.start_position = VectorX::Zero(nv);
    for (int j = 0; j < nv; ++j)
      if (std::isfinite(req.q_lower[j]) && std::isfinite(req.q_upper[j]))
        req.start_position[j] = 0.5 * (req.q_lower[j] + req.q_upper[j]);
  }
  for (int j = 0; j < nv; ++j)
    if (!(req.start_position[j] >= req.q_lower[j] && req.start_position[j] <= req.q_upper[j]))
      throw Error(r.Where(root["trajectory"], "trajectory.start_position") + ": joint " +
                  CoordinateNames(req.model)[j] + " starts outside its position limits");
  if (req.kind == TrajectoryKind::kBSpline) {
    const double spans = req.duration / req.spacing;
    if (std::abs(spans - std::round(spans)) > 1e-9 * std::max(1.0, spans))
      throw Error(r.Where(root["trajectory"], "trajectory.spacing") +
                  ": the duration must be a whole number of spacings");
  }

  if (const YAML::Node c = root["criterion"]) {
    r.Keys(c, "criterion", {"kind", "combined_weight", "rate_hz"});
    if (c["kind"]) {
      req.criterion.criterion =
          r.Enum<ExcitationCriterion>(c["kind"], "criterion.kind",
                                      {{"condition_number", ExcitationCriterion::kConditionNumber},
                                       {"log_determinant", ExcitationCriterion::kLogDeterminant},
                                       {"combined", ExcitationCriterion::kCombined}});
    }
    if (c["combined_weight"])
      req.criterion.combined_weight =
          r.NonNegative(c["combined_weight"], "criterion.combined_weight");
    if (c["rate_hz"]) req.criterion_rate_hz = r.Positive(c["rate_hz"], "criterion.rate_hz");
  }
  if (const YAML::Node s = root["solver"]) {
    r.Keys(s, "solver",
           {"starts", "seed", "max_iterations", "baseline", "random_scale", "initial_penalty",
            "penalty_growth", "penalty_stages", "penalty_margin", "penalty_rate_hz", "threads"});
    ExcitationDesignOptions& d = req.design;
    if (s["starts"]) d.num_starts = r.Integer(s["starts"], "solver.starts", 1);
    if (s["seed"]) d.seed = static_cast<std::uint64_t>(r.Integer(s["seed"], "solver.seed", 0));
    if (s["max_iterations"])
      d.max_iterations = r.Integer(s["max_iterations"], "solver.max_iterations", 0);
    if (s["baseline"]) d.num_baseline = r.Integer(s["baseline"], "solver.baseline", 1);
    if (s["random_scale"]) d.random_scale = r.Positive(s["random_scale"], "solver.random_scale");
    if (s["initial_penalty"])
      d.initial_penalty = r.Positive(s["initial_penalty"], "solver.initial_penalty");
    if (s["penalty_growth"]) {
      d.penalty_growth = r.Positive(s["penalty_growth"], "solver.penalty_growth");
      if (!(d.penalty_growth > 1.0))
        throw Error(r.Where(s["penalty_growth"], "solver.penalty_growth") + ": must be > 1");
    }
    if (s["penalty_stages"])
      d.max_penalty_stages = r.Integer(s["penalty_stages"], "solver.penalty_stages", 1);
    if (s["penalty_margin"])
      d.penalty_margin = r.NonNegative(s["penalty_margin"], "solver.penalty_margin");
    if (s["penalty_rate_hz"])
      req.penalty_rate_hz = r.Positive(s["penalty_rate_hz"], "solver.penalty_rate_hz");
    if (s["threads"]) d.num_threads = r.Integer(s["threads"], "solver.threads", 0);
  }
  if (const YAML::Node o = root["output"]) {
    r.Keys(o, "output", {"rate_hz", "check_rate_hz"});
    if (o["rate_hz"]) req.output_rate_hz = r.Positive(o["rate_hz"], "output.rate_hz");
    if (o["check_rate_hz"])
      req.check_rate_hz = r.Positive(o["check_rate_hz"], "output.check_rate_hz");
  }
  if (args.max_iterations >= 0) req.design.max_iterations = args.max_iterations;
  if (args.starts >= 1) req.design.num_starts = args.starts;
  if (args.seed >= 0) req.design.seed = static_cast<std::uint64_t>(args.seed);
  if (args.threads >= 0) req.design.num_threads = args.threads;
  req.out_dir = args.common.out_dir;
  if (!req.out_dir.empty()) PrepareOutputDirectory(req.out_dir, "--out");
  return req;
}

VectorX RateTimes(double duration, double rate_hz) {
  const int n = std::max(2, static_cast<int>(std::lround(duration * rate_hz)) + 1);
  return UniformTimes(0.0, duration, n);
}

std::shared_ptr<const JointTrajectory> MakeTrajectory(const ExciteRequest& req,
                                                      VectorX* rest_params) {
  const int nv = req.model.nv();
  if (req.kind == TrajectoryKind::kFourier) {
    FourierOptions o;
    o.dof = nv;
    o.num_harmonics = req.harmonics;
    const double hz = req.base_frequency_hz > 0.0 ? req.base_frequency_hz : 1.0 / req.duration;
    o.base_frequency = 2.0 * std::numbers::pi * hz;
    o.t_end = req.duration;
    o.rest_at_ends = true;
    o.start_position = req.start_position;
    std::string why;
    if (!o.IsValid(&why)) throw Error("trajectory: " + why);
    auto t = std::make_shared<FourierTrajectory>(o);
    MatrixX c = MatrixX::Zero(nv, 2 * req.harmonics + 1);
    c.col(0) = req.start_position;
    *rest_params = t->ParametersFromCoefficients(c);
    return t;
  }
  BSplineOptions o;
  o.dof = nv;
  o.degree = req.degree;
  o.spacing = req.spacing;
  o.num_bases = BSplineNumBases(req.degree, 0.0, req.duration, req.spacing);
  o.start = o.end = BoundaryCondition::kClamped;
  o.start_position = o.end_position = req.start_position;
  std::string why;
  if (!o.IsValid(&why)) throw Error("trajectory: " + why);
  auto t = std::make_shared<BSplineTrajectory>(o);
  *rest_params = t->ParametersFromCoefficients(req.start_position.replicate(1, o.num_bases));
  return t;
}

// ---- outputs ----

std::string CoefficientsYaml(const ExciteRequest& req, const JointTrajectory& trajectory,
                             const VectorX& params) {
  std::ostringstream y;
  const std::vector<std::string> names = CoordinateNames(req.model);
  y << "# motid excite " << kVersion << ": the designed trajectory, from " << req.config_path
    << "\n";
  y << "joints: [";
  for (std::size_t j = 0; j < names.size(); ++j) y << (j ? ", " : "") << names[j];
  y << "]\nduration: " << FormatShortest(req.duration) << "\n";
  MatrixX c;
  if (const auto* f = dynamic_cast<const FourierTrajectory*>(&trajectory)) {
    y << "kind: fourier\n";
    y << "# q_j(t) = q0_j + sum_l a_jl / (w l) sin(w l t) - b_jl / (w l) cos(w l t)\n";
    y << "harmonics: " << f->num_harmonics() << "\n";
    y << "base_frequency_rad_s: " << FormatShortest(f->base_frequency()) << "\n";
    y << "# one row per joint: [q0, a_1 .. a_L, b_1 .. b_L]\n";
    c = f->Coefficients(params);
  } else if (const auto* b = dynamic_cast<const BSplineTrajectory*>(&trajectory)) {
    y << "kind: bspline\ndegree: " << b->degree() << "\nspacing: " << FormatShortest(b->spacing())
      << "\n# one row per joint: all control points c_0 .. c_n-1 (uniform knots, clamped ends)\n";
    c = b->Coefficients(params);
  }
  y << "coefficients:\n";
  for (Eigen::Index j = 0; j < c.rows(); ++j) {
    y << "  - [";
    for (Eigen::Index k = 0; k < c.cols(); ++k) y << (k ? ", " : "") << FormatShortest(c(j, k));
    y << "]\n";
  }
  y << "parameters: [";
  for (Eigen::Index k = 0; k < params.size(); ++k)
    y << (k ? ", " : "") << FormatShortest(params[k]);
  y << "]\n";
  return y.str();
}

void WriteSamples(const fs::path& path, const std::vector<std::string>& names, const VectorX& t,
                  const std::vector<std::pair<std::string, const MatrixX*>>& blocks) {
  TimeTable table;
  table.time = t;
  int cols = 0;
  for (const auto& b : blocks) cols += static_cast<int>(b.second->cols());
  table.values.resize(t.size(), cols);
  int c = 0;
  for (const auto& b : blocks)
    for (Eigen::Index j = 0; j < b.second->cols(); ++j, ++c) {
      table.labels.push_back(b.first + ":" + names[static_cast<std::size_t>(j)]);
      table.values.col(c) = b.second->col(j);
    }
  WriteCsv(path, table);
}

void WritePlots(const fs::path& dir, const ExciteRequest& req, const VectorX& times,
                const std::vector<const MatrixX*>& designed,
                const std::vector<const MatrixX*>& base) {
  const std::vector<std::string> names = CoordinateNames(req.model);
  const std::vector<double> x(times.data(), times.data() + times.size());
  const char* file[] = {"positions.png", "velocities.png", "torques.png"};
  const char* what[] = {"position [rad]", "velocity [rad/s]", "torque [N m]"};
  const char* title[] = {"joint positions", "joint velocities", "joint torques"};
  for (int kind = 0; kind < 3; ++kind) {
    std::vector<PlotPanel> panels;
    for (std::size_t j = 0; j < names.size(); ++j) {
      PlotPanel panel;
      panel.options.title = names[j];
      panel.options.x_label = "time [s]";
      panel.options.y_label = what[kind];
      panel.options.width = 640;
      panel.options.height = 380;
      for (int s = 0; s < 2; ++s) {
        PlotSeries series;
        series.label = s == 0 ? "designed" : "random baseline";
        series.style = s == 0 ? LineStyle::kSolid : LineStyle::kDashed;
        series.line_width = s == 0 ? 2.0 : 1.5;
        series.x = x;
        const MatrixX& m = *(s == 0 ? designed : base)[static_cast<std::size_t>(kind)];
        for (Eigen::Index k = 0; k < m.rows(); ++k)
          series.y.push_back(m(k, static_cast<Eigen::Index>(j)));
        panel.series.push_back(std::move(series));
      }
      const Eigen::Index jj = static_cast<Eigen::Index>(j);
      const double lo = kind == 0   ? req.q_lower[jj]
                        : kind == 1 ? -req.qd_max[jj]
                                    : -req.tau_max[jj];
      const double hi = kind == 0 ? req.q_upper[jj] : kind == 1 ? req.qd_max[jj] : req.tau_max[jj];
      if (std::isfinite(lo)) panel.options.reference_lines.push_back({lo, "limit"});
      if (std::isfinite(hi)) panel.options.reference_lines.push_back({hi, "limit"});
      panels.push_back(std::move(panel));
    }
    WritePlotGrid((dir / file[kind]).string(), panels, 2, title[kind]);
  }
}

void WriteValue(JsonWriter* json, const std::string& key, const CriterionValue& v) {
  json->Key(key);
  json->BeginObject();
  json->Member("criterion", v.value);
  json->Member("condition_number", v.condition_number);
  json->Member("sigma_max", v.sigma_max);
  json->Member("sigma_min", v.sigma_min);
  json->Member("log_determinant", v.log_determinant);
  json->EndObject();
}

int RunExcite(const ExciteRequest& req) {
  const auto clock = std::chrono::steady_clock::now();
  const Model& model = req.model;
  const BaseParameters base = ComputeBaseParameters(model, req.regressor, 200, 1);
  VectorX rest;
  const auto trajectory = MakeTrajectory(req, &rest);
  const VectorX criterion_times = RateTimes(req.duration, req.criterion_rate_hz);
  const RegressorCriterion criterion(model, trajectory, criterion_times, req.regressor,
                                     base.independent, req.criterion);
  ExcitationProblem problem;
  problem.criterion = &criterion;
  problem.terms =
      JointLimitTerms(model, req.q_lower, req.q_upper, req.qd_max, req.qdd_max, req.tau_max);
  problem.terms.insert(problem.terms.end(), req.extra_terms.begin(), req.extra_terms.end());
  problem.penalty_times = RateTimes(req.duration, req.penalty_rate_hz);
  problem.check_times = RateTimes(req.duration, req.check_rate_hz);
  problem.rest_params = rest;
  Progress(kName, model.name() + ": " + std::to_string(model.nv()) + " joints, " +
                      std::to_string(base.rank()) + " base parameters, " +
                      std::to_string(trajectory->num_parameters()) + " trajectory parameters, " +
                      std::to_string(problem.terms.size()) + " limits");
  ExcitationDesignOptions options = req.design;
  std::mutex mutex;
  options.progress = [&mutex](int start, int stage, int iteration, double cost) {
    std::lock_guard<std::mutex> lock(mutex);
    Progress(kName, "start " + std::to_string(start) + " stage " + std::to_string(stage) +
                        " iteration " + std::to_string(iteration) + ": cost " +
                        FormatShortest(cost));
    return true;
  };
  const ExcitationDesign design = DesignExcitation(problem, options);
  Progress(kName, "condition number " + FormatShortest(design.value.condition_number) +
                      " (random feasible baseline " +
                      FormatShortest(design.baseline.condition_number) + "), worst limit margin " +
                      FormatShortest(design.worst_limit_margin));

  // One analytic gradient against one central-difference gradient, at the design.
  const int n = criterion.num_parameters();
  VectorX g_analytic, g_fd(n);
  auto t0 = std::chrono::steady_clock::now();
  criterion.Evaluate(design.params, &g_analytic);
  const double analytic_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  VectorX a = design.params;
  for (int i = 0; i < n; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(a[i]));
    a[i] = design.params[i] + h;
    const double up = criterion.Evaluate(a, nullptr);
    a[i] = design.params[i] - h;
    const double down = criterion.Evaluate(a, nullptr);
    a[i] = design.params[i];
    g_fd[i] = (up - down) / (2.0 * h);
  }
  const double fd_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double gradient_difference = (g_analytic - g_fd).lpNorm<Eigen::Infinity>() /
                                     std::max(1e-300, g_fd.lpNorm<Eigen::Infinity>());

  // The designed and the baseline trajectories at the output rate.
  const VectorX out_times = RateTimes(req.duration, req.output_rate_hz);
  const MotionProblem sampler(model, trajectory, out_times, {});
  MatrixX q, qd, qdd, tau, bq, bqd, bqdd, btau;
  sampler.Sample(sampler.InitialVariables(design.params), &q, &qd, &qdd, &tau);
  sampler.Sample(sampler.InitialVariables(design.baseline_params), &bq, &bqd, &bqdd, &btau);
  const RegressorCriterion at_output(model, trajectory, out_times, req.regressor, base.independent,
                                     req.criterion);
  CriterionValue output_value;
  at_output.Evaluate(design.params, nullptr, &output_value);
  const MotionProblem check(model, trajectory, problem.check_times, problem.terms);
  const std::vector<TermReport> terms = check.Report(check.InitialVariables(design.params));
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock).count();

  std::ostringstream out;
  JsonWriter json(&out);
  json.BeginObject();
  json.Member("command", kName);
  json.Member("version", kVersion);
  json.Member("config", req.config_path);
  json.Member("model", model.name());
  json.Member("nv", model.nv());
  json.Member("trajectory", req.kind == TrajectoryKind::kFourier ? "fourier" : "bspline");
  json.Member("num_trajectory_parameters", n);
  json.Member("num_base_parameters", base.rank());
  json.Member("criterion_kind", CriterionName(req.criterion.criterion));
  json.Member("criterion", design.value.value);
  json.Member("condition_number", design.value.condition_number);
  json.Member("condition_number_at_output_rate", output_value.condition_number);
  json.Member("sigma_min", design.value.sigma_min);
  json.Member("log_determinant", design.value.log_determinant);
  json.Member("worst_limit_margin", design.worst_limit_margin);
  json.Member("baseline_condition_number", design.baseline.condition_number);
  json.Member("baseline_criterion", design.baseline.value);
  json.Member("baseline_worst_limit_margin", design.baseline_worst_limit_margin);
  json.Member("num_baseline", req.design.num_baseline);
  json.Member("wall_time_s", wall);
  json.Member("design_wall_time_s", design.wall_time_s);
  json.Member("criterion_samples", static_cast<int>(criterion_times.size()));
  json.Member("check_samples", static_cast<int>(problem.check_times.size()));
  json.Key("gradient");
  json.BeginObject();
  json.Member("analytic_s", analytic_s);
  json.Member("finite_difference_s", fd_s);
  json.Member("speedup", fd_s / analytic_s);
  json.Member("max_relative_difference", gradient_difference);
  json.EndObject();
  json.Member("best_start", design.best_start);
  json.Key("starts");
  json.BeginArray();
  for (const ExcitationStart& s : design.starts) {
    json.BeginObject();
    json.Member("initial_condition_number", s.initial.condition_number);
    json.Member("condition_number", s.final.condition_number);
    json.Member("criterion", s.final.value);
    json.Member("worst_limit_margin", s.worst_limit_margin);
    json.Member("feasibility_scale", s.alpha);
    json.Key("kept_start");
    json.Bool(s.kept_start);
    json.Member("iterations", s.iterations);
    json.Member("penalty_stages", s.stages);
    json.Member("message", s.message);
    json.EndObject();
  }
  json.EndArray();
  json.Key("limits");
  json.BeginArray();
  for (std::size_t t = 0; t < terms.size(); ++t) {
    json.BeginObject();
    json.Member("name", check.terms()[t].name);
    json.Member("margin", -terms[t].max_violation);
    json.Member("worst_time_s", terms[t].worst_time);
    json.Member("min", terms[t].min_value);
    json.Member("max", terms[t].max_value);
    json.EndObject();
  }
  json.EndArray();
  WriteValue(&json, "designed", design.value);
  WriteValue(&json, "baseline", design.baseline);
  json.EndObject();
  out << "\n";
  std::cout << out.str();

  if (!req.out_dir.empty()) {
    const fs::path dir = req.out_dir;
    const std::vector<std::string> names = CoordinateNames(model);
    WriteFileAtomically(dir / "report.json", out.str());
    WriteFileAtomically(dir / "coefficients.yaml",
                        CoefficientsYaml(req, *trajectory, design.params));
    WriteFileAtomically(dir / "baseline_coefficients.yaml",
                        CoefficientsYaml(req, *trajectory, design.baseline_params));
    WriteSamples(dir / "trajectory.csv", names, out_times, {{"q", &q}, {"qd", &qd}, {"qdd", &qdd}});
    // The model's torques along the trajectory, in the layout `motid identify` reads.
    WriteSamples(dir / "model_torques.csv", names, out_times,
                 {{"q", &q}, {"qd", &qd}, {"tau", &tau}});
    WritePlots(dir, req, out_times, {&q, &qd, &tau}, {&bq, &bqd, &btau});
    Progress(kName, "wrote " + dir.string());
  }
  return kExitSuccess;
}

}  // namespace

SubcommandAction AddExciteCommand(CLI::App* command) {
  auto args = std::make_shared<ExciteArgs>();
  AddCommonOptions(command, &args->common);
  command
      ->add_option("--max-iterations", args->max_iterations,
                   "override solver.max_iterations (per penalty stage)")
      ->type_name("N");
  command->add_option("--starts", args->starts, "override solver.starts")->type_name("N");
  command->add_option("--seed", args->seed, "override solver.seed")->type_name("N");
  command->add_option("--threads", args->threads, "override solver.threads (0: all)")
      ->type_name("N");
  command->footer(
      "The config sets model, parameters, trajectory, limits, criterion, solver and output; see "
      "docs/excitation.md and data/examples/excite_tx40.yaml.");
  return [args] { return RunExcite(ResolveRequest(*args)); };
}

}  // namespace motid::app
