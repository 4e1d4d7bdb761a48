#include "optimize_config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "motid/model/coordinate_names.h"
#include "motid/spatial/so3.h"

namespace motid::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// solver.gradient and --gradient: whether the gradient is by finite differences.
const EnumTable<bool> kGradients = {{"analytic", false}, {"finite_difference", true}};

Quantity ParseQuantity(const std::string& s, const std::string& where) {
  static const std::pair<std::string_view, Quantity> kNames[] = {
      {"joint_position", Quantity::kJointPosition},
      {"joint_velocity", Quantity::kJointVelocity},
      {"joint_acceleration", Quantity::kJointAcceleration},
      {"joint_torque", Quantity::kJointTorque},
      {"joint_force", Quantity::kJointForce},
      {"point_position", Quantity::kPointPosition},
      {"point_velocity", Quantity::kPointVelocity},
      {"point_acceleration", Quantity::kPointAcceleration},
      {"link_orientation", Quantity::kLinkOrientation},
      {"link_angular_velocity", Quantity::kLinkAngularVelocity},
      {"link_angular_acceleration", Quantity::kLinkAngularAcceleration},
      {"point_distance", Quantity::kPointDistance},
  };
  std::string list;
  for (const auto& [name, q] : kNames) {
    if (name == s) return q;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  throw Error(where + ": unknown quantity '" + s + "' (one of: " + list + ")");
}

bool IsJointQuantity(Quantity q) {
  return q == Quantity::kJointPosition || q == Quantity::kJointVelocity ||
         q == Quantity::kJointAcceleration || q == Quantity::kJointTorque;
}

int FindLinkOrThrow(const Model& model, const std::string& name, const std::string& where) {
  const int link = model.FindLink(name);
  if (link < 0) {
    std::string names;
    for (int i = 0; i < model.num_links(); ++i) names += (i ? ", " : "") + model.link(i).name;
    throw Error(where + ": no link '" + name + "' in model " + model.name() + " (links: " + names +
                ")");
  }
  return link;
}

int FindJointOrThrow(const Model& model, const std::string& name, const std::string& where) {
  std::string names;
  for (int i = 0; i < model.num_links(); ++i) {
    if (model.link(i).nv == 0) continue;
    if (model.link(i).joint_name == name) return i;
    names += (names.empty() ? "" : ", ") + model.link(i).joint_name;
  }
  throw Error(where + ": no moving joint '" + name + "' in model " + model.name() +
              " (joints: " + names + ")");
}

/// One `terms` entry, expanded into one Term per joint coordinate or point pair.
void ParseTerm(const Config& r, const YAML::Node& node, const std::string& path, const Model& model,
               std::vector<Term>* terms, std::vector<std::vector<double>>* scales) {
  r.Keys(node, path, {"name",       "kind",
                      "quantity",   "joint",
                      "joints",     "component",
                      "link",       "offset",
                      "other_link", "other_offset",
                      "links",      "skip_adjacent",
                      "target",     "target_rotation",
                      "lower",      "upper",
                      "limit",      "weight",
                      "time",       "continuation"});
  const auto at = [&](const char* key) { return node[key]; };
  const auto sub = [&](const char* key) { return path + "." + key; };
  if (!at("quantity")) throw Error(r.Where(node, path) + ": missing key 'quantity'");
  const Quantity quantity = ParseQuantity(r.String(at("quantity"), sub("quantity")),
                                          r.Where(at("quantity"), sub("quantity")));
  const int m = QuantitySize(quantity);
  Term base;
  base.quantity = quantity;
  base.name = at("name") ? r.String(at("name"), sub("name")) : path;

  const bool has_bounds = at("limit") || at("lower") || at("upper");
  base.kind = has_bounds ? TermKind::kBounds : TermKind::kTarget;
  if (at("kind")) {
    base.kind = r.Enum<TermKind>(at("kind"), sub("kind"),
                                 {{"target", TermKind::kTarget}, {"bounds", TermKind::kBounds}});
  }
  const bool bounds = base.kind == TermKind::kBounds;
  if (bounds && (at("target") || at("target_rotation")))
    throw Error(r.Where(node, path) + ": a bounds term takes limit, lower, upper, not a target");
  if (!bounds && has_bounds)
    throw Error(r.Where(node, path) + ": a target term takes target, not limit, lower, upper");
  if (bounds && !has_bounds)
    throw Error(r.Where(node, path) + ": a bounds term needs limit, or lower and/or upper");
  if (at("limit") && (at("lower") || at("upper")))
    throw Error(r.Where(at("limit"), sub("limit")) + ": give either limit or lower/upper");

  if (at("weight")) {
    base.weight = r.Number(at("weight"), sub("weight"));
    if (!(base.weight >= 0.0)) throw Error(r.Where(at("weight"), sub("weight")) + ": must be >= 0");
  }
  if (at("time")) {
    base.time = r.Number(at("time"), sub("time"));
    if (base.time < 0.0) throw Error(r.Where(at("time"), sub("time")) + ": must be >= 0");
  }
  if (bounds) {
    if (at("limit")) {
      const VectorX limit = r.Numbers(at("limit"), sub("limit"), m);
      if ((limit.array() <= 0.0).any())
        throw Error(r.Where(at("limit"), sub("limit")) + ": limits must be > 0");
      base.lower = -limit;
      base.upper = limit;
    } else {
      base.lower =
          at("lower") ? r.Numbers(at("lower"), sub("lower"), m) : VectorX::Constant(m, -kInf);
      base.upper =
          at("upper") ? r.Numbers(at("upper"), sub("upper"), m) : VectorX::Constant(m, kInf);
      if ((base.lower.array() > base.upper.array()).any())
        throw Error(r.Where(node, path) + ": lower bound above upper bound");
    }
  } else if (quantity == Quantity::kLinkOrientation) {
    const VectorX rv = at("target_rotation")
                           ? r.Numbers(at("target_rotation"), sub("target_rotation"), 3)
                           : VectorX(VectorX::Zero(3));
    base.target_rotation = ExpSO3(Vector3(rv));
  } else if (at("target")) {
    base.target = r.Numbers(at("target"), sub("target"), m);
  }
  std::vector<double> continuation;
  if (at("continuation")) {
    if (!bounds)
      throw Error(r.Where(at("continuation"), sub("continuation")) +
                  ": continuation applies to bounds terms only");
    const VectorX c = r.Numbers(at("continuation"), sub("continuation"));
    if ((c.array() <= 0.0).any() || !c.allFinite())
      throw Error(r.Where(at("continuation"), sub("continuation")) +
                  ": bound factors must be finite and > 0");
    continuation.assign(c.data(), c.data() + c.size());
  }
  const auto push = [&](Term t) {
    terms->push_back(std::move(t));
    scales->push_back(continuation);
  };

  if (IsJointQuantity(quantity)) {
    if (at("link") || at("links") || at("offset"))
      throw Error(r.Where(node, path) + ": joint quantities take joint or joints, not links");
    std::vector<std::string> joints;
    if (at("joint")) joints.push_back(r.String(at("joint"), sub("joint")));
    if (at("joints")) {
      const auto more = r.Strings(at("joints"), sub("joints"));
      joints.insert(joints.end(), more.begin(), more.end());
    }
    if (joints.empty()) throw Error(r.Where(node, path) + ": missing key 'joint' or 'joints'");
    int component = -1;
    if (at("component")) component = r.Integer(at("component"), sub("component"), 0);
    std::vector<int> coordinates;
    for (const std::string& j : joints) {
      const Link& link = model.link(FindJointOrThrow(model, j, r.Where(node, path)));
      if (component >= link.nv)
        throw Error(r.Where(at("component"), sub("component")) + ": joint " + j + " has " +
                    std::to_string(link.nv) + " coordinates");
      for (int c = 0; c < link.nv; ++c)
        if (component < 0 || c == component) coordinates.push_back(link.idx_v + c);
    }
    for (int c : coordinates) {
      Term t = base;
      t.coordinate = c;
      if (coordinates.size() > 1) t.name = base.name + "[" + CoordinateName(model, c) + "]";
      push(std::move(t));
    }
    return;
  }
  if (at("joint") || at("joints") || at("component"))
    throw Error(r.Where(node, path) + ": link quantities take link (or links), not joints");
  if (at("offset")) base.point.offset = r.Numbers(at("offset"), sub("offset"), 3);
  if (quantity == Quantity::kPointDistance && at("links")) {
    if (at("link") || at("other_link"))
      throw Error(r.Where(node, path) + ": give either links or link and other_link");
    const auto names = r.Strings(at("links"), sub("links"));
    const bool skip_adjacent =
        at("skip_adjacent") ? r.Bool(at("skip_adjacent"), sub("skip_adjacent")) : false;
    std::vector<int> links;
    for (const auto& n : names) links.push_back(FindLinkOrThrow(model, n, r.Where(node, path)));
    for (size_t a = 0; a < links.size(); ++a)
      for (size_t b = a + 1; b < links.size(); ++b) {
        const bool adjacent =
            model.link(links[a]).parent == links[b] || model.link(links[b]).parent == links[a];
        if (skip_adjacent && adjacent) continue;
        Term t = base;
        t.point = {links[a], base.point.offset};
        t.other = {links[b], base.point.offset};
        t.name = base.name + "[" + names[a] + "-" + names[b] + "]";
        push(std::move(t));
      }
    return;
  }
  if (at("skip_adjacent"))
    throw Error(r.Where(at("skip_adjacent"), sub("skip_adjacent")) + ": needs links");
  if (!at("link")) throw Error(r.Where(node, path) + ": missing key 'link'");
  base.point.link = FindLinkOrThrow(model, r.String(at("link"), sub("link")), r.Where(node, path));
  if (quantity == Quantity::kPointDistance) {
    if (!at("other_link")) throw Error(r.Where(node, path) + ": missing key 'other_link'");
    base.other.link =
        FindLinkOrThrow(model, r.String(at("other_link"), sub("other_link")), r.Where(node, path));
    if (at("other_offset"))
      base.other.offset = r.Numbers(at("other_offset"), sub("other_offset"), 3);
  } else if (at("other_link") || at("other_offset")) {
    throw Error(r.Where(node, path) + ": other_link is for point_distance only");
  }
  push(std::move(base));
}

void ParseSolverSettings(const Config& r, const YAML::Node& node, const std::string& path,
                         MotionSolverOptions* o) {
  const auto sub = [&](const char* key) { return path + "." + key; };
  if (node["max_iterations"])
    o->max_iterations = r.Integer(node["max_iterations"], sub("max_iterations"), 0);
  if (node["lbfgs_rank"]) o->lbfgs_rank = r.Integer(node["lbfgs_rank"], sub("lbfgs_rank"), 1);
  if (node["initial_penalty"])
    o->initial_penalty = r.Positive(node["initial_penalty"], sub("initial_penalty"));
  if (node["penalty_growth"]) {
    o->penalty_growth = r.Number(node["penalty_growth"], sub("penalty_growth"));
    if (!(o->penalty_growth > 1.0))
      throw Error(r.Where(node["penalty_growth"], sub("penalty_growth")) + ": must be > 1");
  }
  if (node["max_penalty_stages"])
    o->max_penalty_stages = r.Integer(node["max_penalty_stages"], sub("max_penalty_stages"), 1);
  if (node["target_tolerance"])
    o->target_tolerance = r.Positive(node["target_tolerance"], sub("target_tolerance"));
  if (node["violation_tolerance"]) {
    o->violation_tolerance = r.Number(node["violation_tolerance"], sub("violation_tolerance"));
    if (!(o->violation_tolerance >= 0.0))
      throw Error(r.Where(node["violation_tolerance"], sub("violation_tolerance")) +
                  ": must be >= 0");
  }
  if (node["function_tolerance"])
    o->function_tolerance = r.Positive(node["function_tolerance"], sub("function_tolerance"));
  if (node["gradient_tolerance"])
    o->gradient_tolerance = r.Positive(node["gradient_tolerance"], sub("gradient_tolerance"));
  if (node["parameter_tolerance"])
    o->parameter_tolerance = r.Positive(node["parameter_tolerance"], sub("parameter_tolerance"));
}

const std::vector<std::string_view> kSolverSettingKeys = {
    "max_iterations",     "lbfgs_rank",         "initial_penalty",     "penalty_growth",
    "max_penalty_stages", "target_tolerance",   "violation_tolerance", "function_tolerance",
    "gradient_tolerance", "parameter_tolerance"};

void ParseSolver(const Config& r, const YAML::Node& node, OptimizeRequest* req) {
  const std::string path = "solver";
  std::vector<std::string_view> allowed(kSolverSettingKeys);
  for (std::string_view k :
       {"gradient", "penalty_margin", "threads", "progress_every", "continuation_steps", "final"})
    allowed.push_back(k);
  r.Keys(node, path, allowed);
  ParseSolverSettings(r, node, path, &req->step_solver);
  ParseSolverSettings(r, node, path, &req->final_solver);
  for (const char* key : {"continuation_steps", "final"}) {
    const YAML::Node sub = node[key];
    if (!sub) continue;
    const std::string sub_path = path + "." + key;
    r.Keys(sub, sub_path, kSolverSettingKeys);
    ParseSolverSettings(r, sub, sub_path,
                        std::string_view(key) == "final" ? &req->final_solver : &req->step_solver);
  }
  if (node["gradient"]) {
    if (r.Enum<bool>(node["gradient"], path + ".gradient", kGradients))
      req->step_solver.finite_difference_gradient = req->final_solver.finite_difference_gradient =
          true;
  }
  if (node["penalty_margin"]) {
    req->problem_options.penalty_margin =
        r.Number(node["penalty_margin"], path + ".penalty_margin");
    if (!(req->problem_options.penalty_margin >= 0.0))
      throw Error(r.Where(node["penalty_margin"], path + ".penalty_margin") + ": must be >= 0");
  }
  if (node["threads"])
    req->problem_options.num_threads = r.Threads(node["threads"], path + ".threads");
  if (node["progress_every"])
    req->progress_every = r.Integer(node["progress_every"], path + ".progress_every", 0);
}

BoundaryCondition ParseCondition(const Config& r, const YAML::Node& node, const std::string& path) {
  return r.Enum<BoundaryCondition>(
      node, path, {{"clamped", BoundaryCondition::kClamped}, {"free", BoundaryCondition::kFree}});
}

void ParseTrajectory(const Config& r, const YAML::Node& node, OptimizeRequest* req) {
  const std::string path = "trajectory";
  r.Keys(node, path,
         {"degree", "num_bases", "spacing", "t_start", "start", "end", "start_position",
          "end_position", "free_start_position", "free_end_position", "initial_guess"});
  const int nv = req->model.nv();
  BSplineOptions& o = req->spline;
  o.dof = nv;
  const auto sub = [&](const char* key) { return path + "." + key; };
  if (node["degree"]) o.degree = r.Integer(node["degree"], sub("degree"), 1);
  if (node["num_bases"]) o.num_bases = r.Integer(node["num_bases"], sub("num_bases"), 1, kMaxBases);
  if (node["spacing"]) o.spacing = r.Positive(node["spacing"], sub("spacing"));
  if (node["t_start"]) o.t_start = r.Number(node["t_start"], sub("t_start"));
  o.start =
      node["start"] ? ParseCondition(r, node["start"], sub("start")) : BoundaryCondition::kClamped;
  o.end = node["end"] ? ParseCondition(r, node["end"], sub("end")) : BoundaryCondition::kClamped;
  if (node["initial_guess"]) {
    const YAML::Node g = node["initial_guess"];
    if (!g.IsSequence() || g.size() == 0)
      throw Error(r.Where(g, sub("initial_guess")) +
                  ": expected a list of waypoints {time: T, q: [...]}");
    for (std::size_t i = 0; i < g.size(); ++i) {
      const std::string wp = sub("initial_guess") + "[" + std::to_string(i) + "]";
      r.Keys(g[i], wp, {"time", "q"});
      if (!g[i]["time"] || !g[i]["q"])
        throw Error(r.Where(g[i], wp) + ": a waypoint needs time and q");
      Waypoint w{r.Number(g[i]["time"], wp + ".time"), r.Numbers(g[i]["q"], wp + ".q", nv)};
      if (!req->guess.empty() && !(w.time > req->guess.back().time))
        throw Error(r.Where(g[i]["time"], wp + ".time") + ": waypoint times must increase");
      req->guess.push_back(std::move(w));
    }
  }
  o.start_position = node["start_position"]
                         ? r.Numbers(node["start_position"], sub("start_position"), nv)
                         : (req->guess.empty() ? VectorX(VectorX::Zero(nv)) : req->guess.front().q);
  o.end_position = node["end_position"]
                       ? r.Numbers(node["end_position"], sub("end_position"), nv)
                       : (req->guess.empty() ? o.start_position : req->guess.back().q);
  if (node["free_start_position"])
    req->free_start = r.Bool(node["free_start_position"], sub("free_start_position"));
  if (node["free_end_position"])
    req->free_end = r.Bool(node["free_end_position"], sub("free_end_position"));
  std::string why;
  if (!o.IsValid(&why)) throw Error(r.Where(node, path) + ": " + why);
  if (req->free_start && o.start != BoundaryCondition::kClamped)
    throw Error(r.Where(node, path) + ": free_start_position needs start: clamped");
  if (req->free_end && o.end != BoundaryCondition::kClamped)
    throw Error(r.Where(node, path) + ": free_end_position needs end: clamped");
  int anchor = 0;
  if (o.start == BoundaryCondition::kClamped) {
    if (req->free_start) req->problem_options.free_anchors.push_back(anchor);
    ++anchor;
  }
  if (o.end == BoundaryCondition::kClamped && req->free_end)
    req->problem_options.free_anchors.push_back(anchor);
}

void ParseOutput(const Config& r, const YAML::Node& node, OptimizeRequest* req) {
  const std::string path = "output";
  r.Keys(node, path,
         {"snapshots", "end_effector", "end_effector_offset", "view_direction", "width", "height",
          "torque_plot_joints"});
  OutputSettings& o = req->output;
  const auto sub = [&](const char* key) { return path + "." + key; };
  if (node["snapshots"])
    o.num_snapshots = r.Integer(node["snapshots"], sub("snapshots"), 2, kMaxSnapshots);
  if (node["end_effector"])
    o.end_effector_link =
        FindLinkOrThrow(req->model, r.String(node["end_effector"], sub("end_effector")),
                        r.Where(node["end_effector"], sub("end_effector")));
  if (node["end_effector_offset"])
    o.end_effector_offset = r.Numbers(node["end_effector_offset"], sub("end_effector_offset"), 3);
  if (node["view_direction"]) {
    o.framing.view_direction = r.Numbers(node["view_direction"], sub("view_direction"), 3);
    if (o.framing.view_direction.norm() == 0.0)
      throw Error(r.Where(node["view_direction"], sub("view_direction")) + ": must be non-zero");
  }
  if (node["width"]) o.framing.width = r.Integer(node["width"], sub("width"), 200, kMaxImageSide);
  if (node["height"])
    o.framing.height = r.Integer(node["height"], sub("height"), 150, kMaxImageSide);
  if (node["torque_plot_joints"])
    for (const auto& j : r.Strings(node["torque_plot_joints"], sub("torque_plot_joints")))
      o.torque_plot_joints.push_back(FindJointOrThrow(
          req->model, j, r.Where(node["torque_plot_joints"], sub("torque_plot_joints"))));
}

}  // namespace

std::string CoordinateName(const Model& model, int coordinate) {
  if (coordinate >= 0 && coordinate < model.nv()) return CoordinateNames(model)[coordinate];
  return "q[" + std::to_string(coordinate) + "]";
}

OptimizeRequest ResolveOptimizeRequest(const OptimizeArgs& args) {
  if (args.common.config_path.empty())
    throw Error("CONFIG: motid optimize needs a config file (see docs/apps.md)");
  Config config = Config::Load(args.common.config_path);
  if (!args.max_iterations.empty()) {
    // Every solve: the base settings and the two sections that may set their own limit.
    for (const char* key : {"solver.max_iterations", "solver.continuation_steps.max_iterations",
                            "solver.final.max_iterations"})
      config.Override(key, args.max_iterations, "--max-iterations");
  }
  if (!args.threads.empty()) config.Override("solver.threads", args.threads, "--threads");
  const Config& r = config;
  const YAML::Node& root = config.root();
  r.Keys(root, "", {"model", "trajectory", "grid", "terms", "solver", "output"});
  OptimizeRequest req;
  req.config_path = args.common.config_path;
  for (const char* key : {"model", "trajectory", "terms"})
    if (!root[key]) throw Error(config.path() + ": missing key '" + key + "'");
  req.model_spec = r.String(root["model"], "model");
  req.model = LoadModel(req.model_spec, r.Where(root["model"], "model"));
  ParseTrajectory(r, root["trajectory"], &req);
  if (root["grid"]) {
    r.Keys(root["grid"], "grid", {"step", "coarse_step"});
    if (root["grid"]["step"]) req.step = r.Positive(root["grid"]["step"], "grid.step");
    if (root["grid"]["coarse_step"])
      req.coarse_step = r.Positive(root["grid"]["coarse_step"], "grid.coarse_step");
  }
  // The time grids, checked before anything is sampled: a step of 1e-12 is an error, not a
  // grid of whatever an integer overflow makes of it.
  const double t0 = req.spline.t_start;
  const double t1 = t0 + (req.spline.num_bases - req.spline.degree) * req.spline.spacing;
  for (const auto& [key, step] :
       {std::pair{"step", req.step}, std::pair{"coarse_step", req.coarse_step}}) {
    if (step <= 0.0) continue;  // coarse_step 0: no coarse grid
    const YAML::Node node = root["grid"] ? root["grid"][key] : YAML::Node();
    const std::string name = std::string("grid.").append(key);
    CheckGridSamples(t1 - t0, 1.0 / step, node ? r.Where(node, name) : config.path() + ": " + name);
  }
  // Knots closer than the grid step are not seen by the samples (a spacing of 1e-300 would
  // leave a trajectory of two samples).
  if (req.spline.spacing < req.step) {
    const YAML::Node node = root["trajectory"]["spacing"];
    throw Error(
        (node ? r.Where(node, "trajectory.spacing") : config.path() + ": trajectory.spacing") +
        ": the knot spacing " + FormatShortest(req.spline.spacing) +
        " s is finer than the grid step " + FormatShortest(req.step) +
        " s (grid.step), so the samples cannot resolve the B-spline");
  }
  const YAML::Node terms = root["terms"];
  if (!terms.IsSequence() || terms.size() == 0)
    throw Error(r.Where(terms, "terms") + ": expected a list of terms");
  for (std::size_t i = 0; i < terms.size(); ++i)
    ParseTerm(r, terms[i], "terms[" + std::to_string(i) + "]", req.model, &req.terms,
              &req.bound_scales);
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const YAML::Node time = terms[i]["time"];
    if (!time) continue;
    const std::string key = std::string("terms[").append(std::to_string(i)).append("].time");
    const double t = r.Number(time, key);
    if (t < t0 - 1e-9 || t > t1 + 1e-9)
      throw Error(r.Where(time, key) + ": " + FormatShortest(t) +
                  " s is outside the trajectory's time grid [" + FormatShortest(t0) + ", " +
                  FormatShortest(t1) + "] s");
  }
  if (root["solver"]) ParseSolver(r, root["solver"], &req);
  if (root["output"]) ParseOutput(r, root["output"], &req);

  if (!args.gradient.empty()) {
    req.step_solver.finite_difference_gradient = req.final_solver.finite_difference_gradient =
        Config::EnumFromText<bool>(args.gradient, "--gradient", kGradients);
  }
  req.out_dir = args.common.out_dir;
  if (!req.out_dir.empty()) PrepareOutputDirectory(req.out_dir, "--out");
  return req;
}

OptimizeMotionOptions OptimizeRequest::MotionOptions() const {
  OptimizeMotionOptions o;
  o.spline = spline;
  o.guess = guess;
  o.step = step;
  o.coarse_step = coarse_step;
  o.terms = terms;
  o.bound_scales = bound_scales;
  o.problem_options = problem_options;
  o.step_solver = step_solver;
  o.final_solver = final_solver;
  o.progress_every = progress_every;
  return o;
}

}  // namespace motid::app
