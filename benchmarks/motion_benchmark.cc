// The cost of the whole-trajectory gradient of the paper's Sec. V problem (data/examples/
// spherical5.yaml: 5 spherical joints, 24 B-spline bases, targets, torque limits, link distances):
// the analytical gradient of Eq. 2 with CMTM Jacobians against central finite differences of the
// objective, per gradient and per 20 L-BFGS iterations, on the 20 ms and the 1 ms grid. One thread,
// so that the ratios compare the algorithms, not the scheduling.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/model/builders.h"
#include "motid/motion/solver.h"

namespace motid::bench {
namespace {

struct Spherical5Problem {
  Model model = MakeSpherical5Arm();
  std::shared_ptr<BSplineTrajectory> trajectory;
  std::unique_ptr<MotionProblem> problem;
  VectorX z0;

  explicit Spherical5Problem(int samples) {
    const int nv = model.nv();
    BSplineOptions o;
    o.dof = nv;
    o.start = o.end = BoundaryCondition::kClamped;
    o.start_position = VectorX::Zero(nv);
    o.end_position = VectorX::Zero(nv);
    o.end_position[1] = M_PI / 2;
    trajectory = std::make_shared<BSplineTrajectory>(o);
    const int tip = model.FindLink("tip");
    std::vector<Term> terms;
    const Vector3 targets[] = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
    for (int i = 0; i < 3; ++i) {
      Term t;
      t.quantity = Quantity::kPointPosition;
      t.point.link = tip;
      t.target = targets[i];
      t.time = i;
      t.weight = 1000;
      terms.push_back(t);
    }
    for (int c = 0; c < nv; ++c) {
      const double limit = c < 3 ? 0.1 : 20.0;
      Term b;
      b.kind = TermKind::kBounds;
      b.quantity = Quantity::kJointTorque;
      b.coordinate = c;
      b.lower = VectorX::Constant(1, -limit);
      b.upper = VectorX::Constant(1, limit);
      b.weight = 1.0 / (limit * limit);
      terms.push_back(b);
      Term e = b;
      e.kind = TermKind::kTarget;
      e.weight = 1e-3 / (limit * limit);
      terms.push_back(e);
    }
    for (int a = 0; a < 6; ++a)
      for (int b = a + 2; b < 6; ++b) {
        Term d;
        d.kind = TermKind::kBounds;
        d.quantity = Quantity::kPointDistance;
        d.point.link = a;
        d.other.link = b;
        d.lower = VectorX::Constant(1, 0.1);
        d.weight = 100;
        terms.push_back(d);
      }
    MotionProblemOptions po;
    po.free_anchors = {1};
    po.num_threads = 1;
    po.penalty_weight = 1e3;
    const VectorX times = UniformTimes(0.0, 2.0, samples);
    problem = std::make_unique<MotionProblem>(model, trajectory, times, terms, po);
    // The first guess of the example: joint 1 turns the straight arm through both targets.
    const VectorX tf = UniformTimes(0.0, 2.0, 201);
    MatrixX q = MatrixX::Zero(tf.size(), nv);
    for (Eigen::Index k = 0; k < tf.size(); ++k) {
      const auto smooth = [](double s) { return s * s * (3 - 2 * s); };
      const Vector3 r1(-M_PI / 2, 0, 0), r2(0, M_PI / 2, 0);
      q.row(k).head<3>() =
          (tf[k] <= 1 ? Vector3(smooth(tf[k]) * r1) : Vector3(r1 + smooth(tf[k] - 1) * (r2 - r1)))
              .transpose();
    }
    z0 = problem->InitialVariables(TrajectoryGrid(*trajectory, tf).FitPositions(q));
  }
};

void BM_Objective(benchmark::State& st) {
  const Spherical5Problem p(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(p.problem->Evaluate(p.z0, nullptr));
  st.counters["variables"] = p.problem->num_variables();
}

void BM_GradientAnalytic(benchmark::State& st) {
  const Spherical5Problem p(static_cast<int>(st.range(0)));
  VectorX g;
  for (auto _ : st) {
    benchmark::DoNotOptimize(p.problem->Evaluate(p.z0, &g));
    benchmark::DoNotOptimize(g.data());
  }
}

void BM_GradientFiniteDifference(benchmark::State& st) {
  const Spherical5Problem p(static_cast<int>(st.range(0)));
  VectorX g(p.z0.size()), z = p.z0;
  const double h = 1e-6;
  for (auto _ : st) {
    for (Eigen::Index i = 0; i < z.size(); ++i) {
      z[i] = p.z0[i] + h;
      const double up = p.problem->Evaluate(z, nullptr);
      z[i] = p.z0[i] - h;
      const double down = p.problem->Evaluate(z, nullptr);
      z[i] = p.z0[i];
      g[i] = (up - down) / (2 * h);
    }
    benchmark::DoNotOptimize(g.data());
  }
}

/// 20 L-BFGS iterations from the first guess (one penalty stage), analytical or FD gradient.
void Solve20(benchmark::State& st, bool finite_difference) {
  Spherical5Problem p(static_cast<int>(st.range(0)));
  MotionSolverOptions so;
  so.max_iterations = 20;
  so.max_penalty_stages = 1;
  so.lbfgs_rank = 40;
  so.method = MotionSolverMethod::kLbfgs;
  so.finite_difference_gradient = finite_difference;
  int iterations = 0;
  for (auto _ : st) {
    VectorX z = p.z0;
    iterations = SolveMotion(p.problem.get(), so, &z).iterations;
    benchmark::DoNotOptimize(z.data());
  }
  st.counters["iterations"] = iterations;
}
void BM_Solve20Analytic(benchmark::State& st) { Solve20(st, false); }
void BM_Solve20FiniteDifference(benchmark::State& st) { Solve20(st, true); }

BENCHMARK(BM_Objective)->Arg(101)->Arg(2001)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GradientAnalytic)->Arg(101)->Arg(2001)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GradientFiniteDifference)->Arg(101)->Arg(2001)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solve20Analytic)->Arg(101)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solve20FiniteDifference)->Arg(101)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace motid::bench

BENCHMARK_MAIN();
