// The C++ side of the Python call-overhead measurement (tools/bench-python): the same calls that
// python/benchmarks/overhead.py times through the bindings, on the same models and states.
// Arg 0: the humanoid; N > 0: motid.serial_chain(N) (seed 0, as motid.load("serialN")).
#include <benchmark/benchmark.h>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/model/builders.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

Model OverheadModel(int n) { return n == 0 ? MakeHumanoid() : MakeSerialRevoluteChain(n); }

void BM_InverseDynamics(benchmark::State& st) {
  const Model model = OverheadModel(static_cast<int>(st.range(0)));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  VectorX tau(model.nv());
  for (auto _ : st) {
    tau = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &data);
    benchmark::DoNotOptimize(tau.data());
  }
  st.SetLabel(model.name());
}

void BM_TorqueJacobian(benchmark::State& st) {
  const Model model = OverheadModel(static_cast<int>(st.range(0)));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  MatrixX J(model.nv(), 3 * model.nv());
  for (auto _ : st) {
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &data);
    GetTorqueJacobian(model, &data, JacobianVariables::kCoordinates, J);
    benchmark::DoNotOptimize(J.data());
  }
  st.SetLabel(model.name());
}

BENCHMARK(BM_InverseDynamics)->Arg(0)->Arg(25);
BENCHMARK(BM_TorqueJacobian)->Arg(0)->Arg(25);

}  // namespace
}  // namespace motid

BENCHMARK_MAIN();
