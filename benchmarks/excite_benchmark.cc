// The cost of the excitation criterion's gradient (libs/excite): the analytical gradient (one
// torque-Jacobian-transpose product per sample and singular triple, chained through the Fourier
// coefficients) against central finite differences of the criterion (2 criterion evaluations per
// trajectory parameter), side by side in one binary. A 7-joint serial arm with viscous, Coulomb
// and offset friction, 5 harmonics over 20 s at rest at both ends (42 parameters), 101 samples;
// the condition number (two singular triples) and the log-determinant (all of them).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "motid/bspline/fourier_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/excite/criterion.h"
#include "motid/ident/base_parameters.h"
#include "motid/model/builders.h"

namespace motid::bench {
namespace {

struct ArmCriterion {
  Model model = MakeSerialRevoluteChain(7, 2);
  RegressorOptions regressor{
      .viscous_friction = true, .coulomb_friction = true, .friction_offset = true};
  std::unique_ptr<RegressorCriterion> criterion;
  VectorX a;

  explicit ArmCriterion(ExcitationCriterion kind) {
    FourierOptions o;
    o.dof = model.nv();
    o.num_harmonics = 5;
    o.base_frequency = 2.0 * std::numbers::pi * 0.075;
    o.t_end = 20.0;
    o.rest_at_ends = true;
    o.start_position = VectorX::Constant(model.nv(), 0.3);
    auto trajectory = std::make_shared<FourierTrajectory>(o);
    const BaseParameters base = ComputeBaseParameters(model, regressor, 200, 1);
    criterion =
        std::make_unique<RegressorCriterion>(model, trajectory, UniformTimes(0, 20, 101), regressor,
                                             base.independent, CriterionOptions{.criterion = kind});
    std::srand(3);
    a = 0.3 * VectorX::Random(trajectory->num_parameters());
  }
};

void Analytic(benchmark::State& state, ExcitationCriterion kind) {
  ArmCriterion c(kind);
  VectorX g;
  for (auto _ : state) benchmark::DoNotOptimize(c.criterion->Evaluate(c.a, &g));
  state.counters["parameters"] = static_cast<double>(c.a.size());
}

void FiniteDifference(benchmark::State& state, ExcitationCriterion kind) {
  ArmCriterion c(kind);
  VectorX g(c.a.size()), x = c.a;
  for (auto _ : state) {
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      x[i] = c.a[i] + 1e-6;
      const double up = c.criterion->Evaluate(x, nullptr);
      x[i] = c.a[i] - 1e-6;
      const double down = c.criterion->Evaluate(x, nullptr);
      x[i] = c.a[i];
      g[i] = (up - down) / 2e-6;
    }
    benchmark::DoNotOptimize(g.data());
  }
  state.counters["parameters"] = static_cast<double>(c.a.size());
}

void Value(benchmark::State& state, ExcitationCriterion kind) {
  ArmCriterion c(kind);
  for (auto _ : state) benchmark::DoNotOptimize(c.criterion->Evaluate(c.a, nullptr));
}

BENCHMARK_CAPTURE(Value, condition_number, ExcitationCriterion::kConditionNumber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Analytic, condition_number, ExcitationCriterion::kConditionNumber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FiniteDifference, condition_number, ExcitationCriterion::kConditionNumber)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Analytic, log_determinant, ExcitationCriterion::kLogDeterminant)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FiniteDifference, log_determinant, ExcitationCriterion::kLogDeterminant)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace motid::bench

BENCHMARK_MAIN();
