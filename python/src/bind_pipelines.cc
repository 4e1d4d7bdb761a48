// motid.optimize: the motion optimization of `motid optimize`, from the same config (parsed by the
// command's config layer, so keys and messages are the command's), solved by the same library call
// as the command (OptimizeMotion) with the GIL released, progress to a Python callable.
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "motid/motion/optimize_motion.h"
#include "optimize_config.h"

namespace motid::python {

namespace {

using Log = std::function<void(const std::string&)>;

py::tuple Optimize(const std::string& config_path, const Log& log) {
  app::OptimizeArgs args;
  args.common.config_path = config_path;
  const app::OptimizeRequest req = app::ResolveOptimizeRequest(args);
  const Model& model = req.model;
  // Progress goes to Python from the solver's threads: with the GIL, one line at a time.
  OptimizeMotionOptions options = req.MotionOptions();
  options.progress = [&log](const std::string& line) {
    py::gil_scoped_acquire acquire;
    log(line);
  };
  OptimizeMotionResult result;
  {
    py::gil_scoped_release release;
    result = OptimizeMotion(model, options);
  }
  const MotionContinuationSummary& summary = result.summary;
  const MotionSolverSummary& fin = summary.final_solve();
  py::dict s;
  s["config"] = req.config_path;
  s["model"] = model.name();
  s["nv"] = model.nv();
  s["iterations"] = summary.iterations;
  s["wall_time_s"] = summary.wall_time_s;
  s["cost"] = fin.final_cost;
  s["penalty_weight"] = fin.penalty_weight;
  s["converged"] = fin.converged;
  py::list solves;
  for (const MotionSolverSummary& one : summary.solves) {
    py::dict d;
    d["iterations"] = one.iterations;
    d["penalty_stages"] = one.stages;
    d["penalty_weight"] = one.penalty_weight;
    d["cost"] = one.final_cost;
    d["converged"] = one.converged;
    d["wall_time_s"] = one.wall_time_s;
    solves.append(d);
  }
  s["solves"] = solves;
  py::list terms;
  for (size_t t = 0; t < req.terms.size(); ++t) {
    const TermReport& r = fin.terms[t];
    py::dict d;
    d["name"] = r.name;
    d["kind"] = req.terms[t].kind == TermKind::kTarget ? "target" : "bounds";
    d["cost"] = r.cost;
    d["max_violation"] = r.max_violation;
    d["worst_time_s"] = r.worst_time;
    d["min_value"] = r.min_value;
    d["max_value"] = r.max_value;
    terms.append(d);
  }
  s["terms"] = terms;
  py::dict arrays;
  arrays["times"] = result.times;
  arrays["parameters"] = result.parameters;
  arrays["anchors"] = result.anchors;
  arrays["q"] = result.q;
  arrays["qd"] = result.qd;
  arrays["qdd"] = result.qdd;
  arrays["tau"] = result.tau;
  return py::make_tuple(s, arrays);
}

}  // namespace

void BindPipelines(py::module_& m) {
  m.def("_optimize", &Optimize, py::arg("config_path"), py::arg("log"),
        "_optimize(config_path, log) -> (summary, arrays); motid.optimize() wraps it.");
}

}  // namespace motid::python
