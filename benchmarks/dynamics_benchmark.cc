// Forward kinematics (CMTM chain product vs recursion) and inverse dynamics on serial chains and
// the humanoid-like tree, with Orocos KDL's ChainIdSolver_RNE on the same chains in the same run.
#include <benchmark/benchmark.h>

#include "benchmark_common.h"
#include "motid/cmtm/kinematics.h"
#include "motid/model/builders.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

using bench::BenchmarkModel;
using bench::BM_InverseDynamics;
using bench::BM_InverseDynamicsKdl;

void BM_ForwardKinematicsRecursion(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  for (auto _ : st) {
    ComputeForwardKinematics(model, s.q, s.qd, s.qdd, &data);
    benchmark::DoNotOptimize(data.vdot.back());
  }
  st.SetLabel(model.name());
}

void BM_ForwardKinematicsCmtmProduct(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  for (auto _ : st) {
    ComputeForwardKinematicsByCmtm(model, s.q, s.qd, s.qdd, &data);
    benchmark::DoNotOptimize(data.vdot.back());
  }
  st.SetLabel(model.name());
}

#define MOTID_SERIAL_SIZES Arg(10)->Arg(25)->Arg(50)->Arg(100)->Arg(200)
BENCHMARK(BM_ForwardKinematicsRecursion)->MOTID_SERIAL_SIZES->Arg(0);
BENCHMARK(BM_ForwardKinematicsCmtmProduct)->MOTID_SERIAL_SIZES->Arg(0);
BENCHMARK(BM_InverseDynamics)->MOTID_SERIAL_SIZES->Arg(0);
BENCHMARK(BM_InverseDynamicsKdl)->MOTID_SERIAL_SIZES;

}  // namespace
}  // namespace motid

BENCHMARK_MAIN();
