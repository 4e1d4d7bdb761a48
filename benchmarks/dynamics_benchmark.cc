// Forward kinematics (CMTM chain product vs recursion) and inverse dynamics on serial chains and
// the humanoid-like tree, with Orocos KDL's ChainIdSolver_RNE on the same chains in the same run.
#include <benchmark/benchmark.h>

#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/model/builders.h"
#include "motid/testing/kdl_chain.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

Model BenchmarkModel(int n) { return n == 0 ? MakeHumanoid() : MakeSerialRevoluteChain(n, 1); }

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

void BM_InverseDynamics(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  for (auto _ : st) {
    ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &data);
    benchmark::DoNotOptimize(data.tau.data());
  }
  st.SetLabel(model.name());
}

void BM_InverseDynamicsKdl(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  const KDL::Chain chain = testing::ToKdlChain(model);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0, 0, -9.81));
  const int n = model.nv();
  KDL::JntArray q(n), qd(n), qdd(n), tau(n);
  q.data = s.q;
  qd.data = s.qd;
  qdd.data = s.qdd;
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  for (auto _ : st) {
    solver.CartToJnt(q, qd, qdd, f_ext, tau);
    benchmark::DoNotOptimize(tau.data.data());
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
