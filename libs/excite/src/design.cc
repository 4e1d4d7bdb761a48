#include "motid/excite/design.h"
#include "motid/model/coordinate_names.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "motid/core/error.h"

namespace motid {
namespace {

// criterion + penalties of the bounds.
class Objective final : public ceres::FirstOrderFunction {
 public:
  Objective(const RegressorCriterion& criterion, const MotionProblem& penalty)
      : criterion_(criterion), penalty_(penalty) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    const VectorX a = Eigen::Map<const VectorX>(parameters, NumParameters());
    try {
      VectorX g1, g2;
      const double f = criterion_.Evaluate(a, gradient ? &g1 : nullptr);
      const double p = penalty_.Evaluate(a, gradient ? &g2 : nullptr);
      *cost = f + p;
      if (gradient) {
        Eigen::Map<VectorX>(gradient, NumParameters()) = g1 + g2;
        if (!(g1 + g2).allFinite()) return false;
      }
      return std::isfinite(*cost);
    } catch (const std::exception&) {  // never throw through Ceres
      return false;
    }
  }
  int NumParameters() const override { return criterion_.num_parameters(); }

 private:
  const RegressorCriterion& criterion_;
  const MotionProblem& penalty_;
};

class Progress final : public ceres::IterationCallback {
 public:
  Progress(const ExcitationDesignOptions& o, int start, int stage)
      : options_(o), start_(start), stage_(stage) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (options_.progress && !options_.progress(start_, stage_, s.iteration, s.cost))
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const ExcitationDesignOptions& options_;
  int start_, stage_;
};

template <typename F>
void ParallelFor(int n, int num_threads, const F& body) {
  const int threads = num_threads > 0 ? num_threads : tbb::this_task_arena::max_concurrency();
  if (threads <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute([&] { tbb::parallel_for(0, n, [&](int i) { body(i); }); });
}

MotionProblemOptions SerialProblemOptions(double penalty_margin) {
  MotionProblemOptions o;
  o.num_threads = 1;  // parallelism is over candidates and starts
  o.penalty_margin = penalty_margin;
  return o;
}

}  // namespace

std::vector<Term> JointLimitTerms(const Model& model, const VectorX& q_lower,
                                  const VectorX& q_upper, const VectorX& qd_max,
                                  const VectorX& qdd_max, const VectorX& tau_max) {
  const int nv = model.nv();
  const std::vector<std::string> names = CoordinateNames(model);
  for (const VectorX* v : {&q_lower, &q_upper, &qd_max, &qdd_max, &tau_max})
    if (v->size() != 0 && v->size() != nv)
      throw Error("joint limits: expected " + std::to_string(nv) + " values, got " +
                  std::to_string(v->size()));
  std::vector<Term> terms;
  const double inf = std::numeric_limits<double>::infinity();
  const auto add = [&](Quantity quantity, const char* prefix, int j, double lower, double upper) {
    if (!std::isfinite(lower) && !std::isfinite(upper)) return;
    Term t;
    t.name = std::string(prefix) + ":" + names[j];
    t.quantity = quantity;
    t.kind = TermKind::kBounds;
    t.coordinate = j;
    t.lower = VectorX::Constant(1, lower);
    t.upper = VectorX::Constant(1, upper);
    terms.push_back(t);
  };
  for (int j = 0; j < nv; ++j) {
    add(Quantity::kJointPosition, "q", j, q_lower.size() ? q_lower[j] : -inf,
        q_upper.size() ? q_upper[j] : inf);
    if (qd_max.size()) add(Quantity::kJointVelocity, "qd", j, -qd_max[j], qd_max[j]);
    if (qdd_max.size()) add(Quantity::kJointAcceleration, "qdd", j, -qdd_max[j], qdd_max[j]);
    if (tau_max.size()) add(Quantity::kJointTorque, "tau", j, -tau_max[j], tau_max[j]);
  }
  return terms;
}

double WorstLimitMargin(const MotionProblem& check, const VectorX& params, int* worst_term) {
  const std::vector<TermReport> report = check.Report(check.InitialVariables(params));
  double worst = std::numeric_limits<double>::infinity();
  if (worst_term) *worst_term = -1;
  for (std::size_t t = 0; t < report.size(); ++t) {
    if (check.terms()[t].kind != TermKind::kBounds) continue;
    if (-report[t].max_violation < worst) {
      worst = -report[t].max_violation;
      if (worst_term) *worst_term = static_cast<int>(t);
    }
  }
  return worst;
}

VectorX ScaleToFeasible(const MotionProblem& check, const VectorX& rest, const VectorX& params,
                        double* alpha) {
  const auto at = [&](double a) { return VectorX(rest + a * (params - rest)); };
  if (alpha) *alpha = 1.0;
  if (WorstLimitMargin(check, params) >= 0.0) return params;
  int worst = -1;
  const double rest_margin = WorstLimitMargin(check, rest, &worst);
  if (rest_margin < 0.0)
    throw Error("the motionless trajectory at the start posture violates limit '" +
                check.terms()[worst].name + "' by " + std::to_string(-rest_margin));
  double lo = 0.0, hi = 1.0;
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (WorstLimitMargin(check, at(mid)) >= 0.0 ? lo : hi) = mid;
  }
  if (alpha) *alpha = lo;
  return at(lo);
}

bool ExcitationDesignOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (num_starts < 1) return fail("num_starts must be >= 1");
  if (num_baseline < 1) return fail("num_baseline must be >= 1");
  if (!(random_scale > 0.0) || !std::isfinite(random_scale))
    return fail("random_scale must be finite and > 0");
  if (max_iterations < 0) return fail("max_iterations must be >= 0");
  if (lbfgs_rank < 1) return fail("lbfgs_rank must be >= 1");
  if (!(initial_penalty > 0.0) || !std::isfinite(initial_penalty))
    return fail("initial_penalty must be finite and > 0");
  if (!(penalty_growth > 1.0)) return fail("penalty_growth must be > 1");
  if (max_penalty_stages < 1) return fail("max_penalty_stages must be >= 1");
  if (!(penalty_margin >= 0.0)) return fail("penalty_margin must be >= 0");
  if (num_threads < 0) return fail("num_threads must be >= 0");
  return true;
}

ExcitationDesign DesignExcitation(const ExcitationProblem& problem,
                                  const ExcitationDesignOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("excitation design: " + why);
  if (problem.criterion == nullptr) throw Error("excitation design: no criterion");
  const auto start_clock = std::chrono::steady_clock::now();
  const RegressorCriterion& criterion = *problem.criterion;
  const Model& model = criterion.model();
  const auto& trajectory = criterion.shared_trajectory();
  const int n = criterion.num_parameters();
  if (problem.rest_params.size() != n)
    throw Error("excitation design: rest_params has " + std::to_string(problem.rest_params.size()) +
                " entries, expected " + std::to_string(n));
  const MotionProblem check(model, trajectory, problem.check_times, problem.terms,
                            SerialProblemOptions(0.0));

  // Random feasible candidates: candidate i from its own generator, so the set does not depend on
  // the number of threads.
  const int num_candidates = std::max(options.num_baseline, options.num_starts);
  std::vector<VectorX> candidates(num_candidates);
  std::vector<CriterionValue> values(num_candidates);
  std::atomic<int> candidates_done{0};
  ParallelFor(num_candidates, options.num_threads, [&](int i) {
    std::mt19937_64 rng(options.seed * 1000003ULL + static_cast<std::uint64_t>(i));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    VectorX a(n);
    for (int k = 0; k < n; ++k) a[k] = problem.rest_params[k] + options.random_scale * u(rng);
    candidates[i] = ScaleToFeasible(check, problem.rest_params, a);
    criterion.Evaluate(candidates[i], nullptr, &values[i]);
    if (options.candidate_progress) options.candidate_progress(++candidates_done, num_candidates);
  });

  ExcitationDesign design;
  std::vector<int> order(num_candidates);
  std::iota(order.begin(), order.end(), 0);
  const auto better = [&](int x, int y) {
    const double vx = std::isfinite(values[x].value) ? values[x].value : 1e300;
    const double vy = std::isfinite(values[y].value) ? values[y].value : 1e300;
    return vx < vy || (vx == vy && x < y);
  };
  int best_baseline = 0;
  for (int i = 1; i < options.num_baseline; ++i)
    if (better(i, best_baseline)) best_baseline = i;
  design.baseline_params = candidates[best_baseline];
  design.baseline = values[best_baseline];
  design.baseline_worst_limit_margin = WorstLimitMargin(check, design.baseline_params);

  std::stable_sort(order.begin(), order.end(), better);
  design.starts.resize(options.num_starts);
  ParallelFor(options.num_starts, options.num_threads, [&](int s) {
    ExcitationStart& st = design.starts[s];
    st.initial_params = candidates[order[s]];
    st.initial = values[order[s]];
    VectorX a = st.initial_params;
    MotionProblem penalty(model, trajectory, problem.penalty_times, problem.terms,
                          SerialProblemOptions(options.penalty_margin));
    // The best feasible trajectory so far: the start, then each stage's optimum scaled to
    // feasibility.
    st.params = st.initial_params;
    st.final = st.initial;
    st.kept_start = true;
    st.alpha = 1.0;
    double rho = options.initial_penalty;
    for (int stage = 0; stage < options.max_penalty_stages; ++stage) {
      penalty.options().penalty_weight = rho;
      ceres::GradientProblem gp(new Objective(criterion, penalty));
      ceres::GradientProblemSolver::Options so;
      so.line_search_direction_type = ceres::LBFGS;
      so.max_lbfgs_rank = options.lbfgs_rank;
      so.max_num_iterations = options.max_iterations;
      so.function_tolerance = 1e-10;
      so.gradient_tolerance = 1e-10;
      so.parameter_tolerance = 1e-10;
      so.logging_type = ceres::SILENT;
      Progress progress(options, s, stage);
      so.callbacks.push_back(&progress);
      ceres::GradientProblemSolver::Summary summary;
      ceres::Solve(so, gp, a.data(), &summary);
      st.iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
      st.stages = stage + 1;
      st.message = summary.message;
      double alpha = 1.0;
      const VectorX feasible = ScaleToFeasible(check, problem.rest_params, a, &alpha);
      CriterionValue v;
      criterion.Evaluate(feasible, nullptr, &v);
      if (v.value < st.final.value) {
        st.params = feasible;
        st.final = v;
        st.alpha = alpha;
        st.kept_start = false;
      }
      if (alpha == 1.0) break;  // the optimum meets every limit: no need for a larger rho
      rho *= options.penalty_growth;
    }
    st.worst_limit_margin = WorstLimitMargin(check, st.params);
  });

  design.best_start = 0;
  for (int s = 1; s < options.num_starts; ++s)
    if (design.starts[s].final.value < design.starts[design.best_start].final.value)
      design.best_start = s;
  const ExcitationStart& best = design.starts[design.best_start];
  design.params = best.params;
  design.value = best.final;
  design.worst_limit_margin = best.worst_limit_margin;
  design.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_clock).count();
  return design;
}

}  // namespace motid
