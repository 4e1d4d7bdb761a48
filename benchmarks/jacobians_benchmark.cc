// The paper's Fig. 2 and beyond: the torque Jacobian row of the first joint of a serial revolute
// chain by CMTM (O(N)), the classical recursion (O(N^2)), central finite differences and
// forward-mode automatic differentiation; the full torque Jacobian on serial chains and the
// humanoid-like tree; inverse dynamics (motid and KDL) in the same run for the ratios.
#include <benchmark/benchmark.h>

#include "benchmark_common.h"
#include "motid/cmtm/classical_derivatives.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"
#include "motid/ident/regressor.h"
#include "motid/model/builders.h"
#include "motid/testing/kdl_chain.h"
#include "motid/testing/random_state.h"
#include "motid/testing/templated_rnea.h"

namespace motid {
namespace {

using bench::BenchmarkModel;
using bench::BM_InverseDynamics;
using bench::BM_InverseDynamicsKdl;

// One torque row (joint 1) with respect to all (q, qd, qdd).
void BM_TorqueRowCmtm(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  Eigen::MatrixXd row(1, 3 * model.nv());
  for (auto _ : st) {
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &data);
    GetTorqueJacobianRows(model, data, 0, JacobianVariables::kCoordinates, row);
    benchmark::DoNotOptimize(row.data());
  }
  st.SetLabel(model.name());
}

void BM_TorqueRowClassical(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  ClassicalDerivativesWorkspace work(model);
  Eigen::RowVectorXd row(3 * model.nv());
  for (auto _ : st) {
    ComputeTorqueJacobianRowClassical(model, s.q, s.qd, s.qdd, 0, &data, &work, row);
    benchmark::DoNotOptimize(row.data());
  }
  st.SetLabel(model.name());
}

void BM_TorqueRowFiniteDifference(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  const int nv = model.nv();
  Data data(model);
  VectorX x[3] = {s.q, s.qd, s.qdd};
  Eigen::RowVectorXd row(3 * nv);
  const double h = 1e-6;
  for (auto _ : st) {
    for (int c = 0; c < 3 * nv; ++c) {
      double& xc = x[c / nv][c % nv];
      const double x0 = xc;
      xc = x0 + h;
      const double tp = ComputeInverseDynamics(model, x[0], x[1], x[2], &data)[0];
      xc = x0 - h;
      const double tm = ComputeInverseDynamics(model, x[0], x[1], x[2], &data)[0];
      xc = x0;
      row[c] = (tp - tm) / (2 * h);
    }
    benchmark::DoNotOptimize(row.data());
  }
  st.SetLabel(model.name());
}

void BM_TorqueRowAutoDiff(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  for (auto _ : st) {
    // Forward mode needs every input direction for any one output row.
    const MatrixX J = testing::TorqueJacobianAutoDiff<8>(model, s.q, s.qd, s.qdd);
    benchmark::DoNotOptimize(J.data());
  }
  st.SetLabel(model.name());
}

// The O(N) preparation alone (shared by every Jacobian).
void BM_JacobianTerms(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  for (auto _ : st) {
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &data);
    benchmark::DoNotOptimize(data.F.data());
  }
  st.SetLabel(model.name());
}

void BM_TorqueJacobianFull(benchmark::State& st) {
  const Model model = BenchmarkModel(st.range(0));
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

// The spherical arm of Sec. V against the serial chain with the same nv (Arg 5: the arm of 5
// spherical joints, Arg 15: a chain of 15 revolute joints), and the inertial regressor against
// inverse dynamics (Arg 0: the humanoid-like tree, Arg 5: the arm).
Model ComparisonModel(int code) {
  if (code == 5) return MakeSpherical5Arm();
  return BenchmarkModel(code);
}

void BM_CompareInverseDynamics(benchmark::State& st) {
  bench::RunInverseDynamics(st, ComparisonModel(st.range(0)));
}

// Forward kinematics with velocities and accelerations (Eqs. 46, 48).
void BM_CompareForwardKinematics(benchmark::State& st) {
  const Model model = ComparisonModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  for (auto _ : st) {
    ComputeForwardKinematics(model, s.q, s.qd, s.qdd, &data);
    benchmark::DoNotOptimize(data.vdot.back().data());
  }
  st.SetLabel(model.name());
}

void CompareTorqueJacobianFull(benchmark::State& st, JacobianVariables vars) {
  const Model model = ComparisonModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  Data data(model);
  MatrixX J(model.nv(), 3 * model.nv());
  for (auto _ : st) {
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &data);
    GetTorqueJacobian(model, &data, vars, J);
    benchmark::DoNotOptimize(J.data());
  }
  st.SetLabel(model.name());
}
void BM_CompareTorqueJacobianFull(benchmark::State& st) {
  CompareTorqueJacobianFull(st, JacobianVariables::kCoordinates);
}
void BM_CompareTorqueJacobianFullTangent(benchmark::State& st) {
  CompareTorqueJacobianFull(st, JacobianVariables::kTangent);
}

void BM_Regressor(benchmark::State& st) {
  const Model model = ComparisonModel(st.range(0));
  const testing::State s = testing::RandomState(model, 1);
  RegressorData data(model, RegressorOptions{});
  for (auto _ : st) {
    ComputeRegressor(model, s.q, s.qd, s.qdd, &data);
    benchmark::DoNotOptimize(data.Y.data());
  }
  st.SetLabel(model.name());
}

#define MOTID_FIG2_SIZES Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Arg(200)->Arg(400)
BENCHMARK(BM_InverseDynamics)->MOTID_FIG2_SIZES->Arg(25)->Arg(0);
BENCHMARK(BM_InverseDynamicsKdl)->MOTID_FIG2_SIZES->Arg(25);
BENCHMARK(BM_TorqueRowCmtm)->MOTID_FIG2_SIZES;
BENCHMARK(BM_TorqueRowClassical)->MOTID_FIG2_SIZES;
BENCHMARK(BM_TorqueRowFiniteDifference)->MOTID_FIG2_SIZES;
BENCHMARK(BM_TorqueRowAutoDiff)->MOTID_FIG2_SIZES;
BENCHMARK(BM_JacobianTerms)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(0);
BENCHMARK(BM_TorqueJacobianFull)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(0);
BENCHMARK(BM_CompareInverseDynamics)->Arg(5)->Arg(15)->Arg(0);
BENCHMARK(BM_CompareForwardKinematics)->Arg(5)->Arg(15);
BENCHMARK(BM_CompareTorqueJacobianFull)->Arg(5)->Arg(15);
BENCHMARK(BM_CompareTorqueJacobianFullTangent)->Arg(5)->Arg(15);
BENCHMARK(BM_Regressor)->Arg(5)->Arg(0);

}  // namespace
}  // namespace motid

BENCHMARK_MAIN();
