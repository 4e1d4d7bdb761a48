#include "motid/motion/continuation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "motid/core/error.h"

namespace motid {

bool MotionContinuationOptions::IsValid(int num_terms, std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (static_cast<int>(bound_scales.size()) > num_terms)
    return fail("bound scales given for " + std::to_string(bound_scales.size()) +
                " terms, the problem has " + std::to_string(num_terms));
  for (size_t t = 0; t < bound_scales.size(); ++t)
    for (double s : bound_scales[t])
      if (!(s > 0.0) || !std::isfinite(s))
        return fail("bound scales of term " + std::to_string(t) + " must be finite and > 0");
  for (Eigen::Index k = 1; k < coarse_times.size(); ++k)
    if (!(coarse_times[k] > coarse_times[k - 1]))
      return fail("coarse sample times must be increasing");
  std::string why;
  if (!step_solver.IsValid(&why)) return fail("continuation steps: " + why);
  if (!final_solver.IsValid(&why)) return fail("final solve: " + why);
  return true;
}

MotionContinuationSummary SolveMotionWithContinuation(
    const Model& model, const std::shared_ptr<const JointTrajectory>& trajectory,
    const VectorX& times, const std::vector<Term>& terms,
    const MotionProblemOptions& problem_options, const MotionContinuationOptions& options,
    VectorX* z) {
  std::string why;
  if (!options.IsValid(static_cast<int>(terms.size()), &why))
    throw Error("motion continuation: " + why);
  const auto start = std::chrono::steady_clock::now();
  size_t num_steps = 0;
  for (const auto& scales : options.bound_scales) num_steps = std::max(num_steps, scales.size());
  const int num_solves = static_cast<int>(num_steps) + 1;
  const VectorX& step_times = options.coarse_times.size() > 0 ? options.coarse_times : times;

  MotionContinuationSummary summary;
  for (size_t step = 0; step < num_steps; ++step) {
    std::vector<Term> relaxed = terms;
    for (size_t t = 0; t < options.bound_scales.size(); ++t) {
      const auto& scales = options.bound_scales[t];
      if (scales.empty() || relaxed[t].kind != TermKind::kBounds) continue;
      const double s = step < scales.size() ? scales[step] : 1.0;
      relaxed[t].lower *= s;  // infinite bounds stay infinite
      relaxed[t].upper *= s;
      relaxed[t].weight /= s * s;  // the same penalty for the same relative violation
    }
    if (options.on_step) options.on_step(static_cast<int>(step), num_solves, step_times.size());
    MotionProblem problem(model, trajectory, step_times, std::move(relaxed), problem_options);
    summary.solves.push_back(SolveMotion(&problem, options.step_solver, z));
    summary.iterations += summary.solves.back().iterations;
  }
  if (options.on_step) options.on_step(num_solves - 1, num_solves, times.size());
  MotionProblem problem(model, trajectory, times, terms, problem_options);
  summary.solves.push_back(SolveMotion(&problem, options.final_solver, z));
  summary.iterations += summary.solves.back().iterations;
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace motid
