// Benchmark pieces shared by the benchmark programs: the models (Arg 0: the humanoid-like tree,
// N > 0: a serial revolute chain of N joints) and inverse dynamics by motid and by Orocos KDL, so
// that every program can state its times as ratios to one inverse-dynamics call of the same run.
#pragma once

#include <benchmark/benchmark.h>

#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/model/builders.h"
#include "motid/testing/kdl_chain.h"
#include "motid/testing/random_state.h"

namespace motid::bench {

inline Model BenchmarkModel(int n) {
  return n == 0 ? MakeHumanoid() : MakeSerialRevoluteChain(n, 1);
}

/// Inverse dynamics of `model` at a random state, per iteration.
inline void RunInverseDynamics(benchmark::State& st, const Model& model) {
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  for (auto _ : st) {
    ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &data);
    benchmark::DoNotOptimize(data.tau.data());
  }
  st.SetLabel(model.name());
}

inline void BM_InverseDynamics(benchmark::State& st) {
  RunInverseDynamics(st, BenchmarkModel(st.range(0)));
}

inline void BM_InverseDynamicsKdl(benchmark::State& st) {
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

}  // namespace motid::bench
