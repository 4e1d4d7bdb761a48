// One frame of the residual-reduction objective: the weighted root residual and its Jacobian with
// respect to the active control points of the correction B-spline, analytic (CMTM torque Jacobian
// rows of the root joint and the external-wrench term, chained with the spline weights) against
// central differences of the same residual (2 x nv x width inverse dynamics). The ratio of the
// two times is the speed-up of the analytic gradient. Models: the OpenSim gait model
// subject01.osim (23 coordinates, CustomJoints) when MOTID_SHARED points at the shared data, and
// the 36-coordinate humanoid.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "motid/dynamics/residual_reduction.h"
#include "motid/ident/base_parameters.h"
#include "motid/model/builders.h"
#include "motid/model/osim.h"

namespace motid {
namespace {

Model BenchmarkModel(int which) {
  if (which == 1) {
    if (const char* shared = std::getenv("MOTID_SHARED")) {
      const std::filesystem::path osim =
          std::filesystem::path(shared) / "data/mocap/opensim-core-id-tests/subject01.osim";
      if (std::filesystem::exists(osim)) return ReadOsim(osim).model;
    }
  }
  return MakeHumanoid();
}

struct Frame {
  explicit Frame(int which) : model(BenchmarkModel(which)), data(model) {
    const int nv = model.nv();
    VectorX q, qd, qdd;
    RandomIdentificationState(model, 7u, &q, &qd, &qdd);
    VectorX time = VectorX::LinSpaced(67, 0.5, 1.6);
    const BSplineTrajectory spline = CorrectionSpline(time, nv, options);
    SampleWeights w = spline.MakeSampleWeights();
    spline.ComputeSampleWeights(1.03, &w);
    std::vector<ExternalWrench> loads(2);
    for (int k = 0; k < 2; ++k) {
      loads[k].link = model.num_links() - 1 - 3 * k;
      loads[k].force = Vector3(10.0, 20.0, 400.0);
      loads[k].point = Vector3(0.1 * k, 0.0, 0.05);
    }
    term = std::make_unique<FrameRootResidual>(model, q, qd, qdd, loads, w, options);
    active = MatrixX::Constant(nv, term->width(), 0.01);
  }
  ResidualReductionOptions options;
  Model model;
  Data data;
  std::unique_ptr<FrameRootResidual> term;
  MatrixX active, J;
  Vector6 r;
};

void BM_Analytic(benchmark::State& state) {
  Frame f(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    f.term->Evaluate(f.active, &f.r, &f.J, &f.data);
    benchmark::DoNotOptimize(f.J.data());
  }
  state.SetLabel(f.model.name() + ", nv " + std::to_string(f.model.nv()));
}

void BM_CentralDifferences(benchmark::State& state) {
  Frame f(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    f.term->NumericJacobian(f.active, 1e-6, &f.J, &f.data);
    benchmark::DoNotOptimize(f.J.data());
  }
  state.SetLabel(f.model.name() + ", nv " + std::to_string(f.model.nv()));
}

// 0: the humanoid, 1: subject01.osim (the humanoid when the shared data are absent).
BENCHMARK(BM_Analytic)->Arg(0)->Arg(1);
BENCHMARK(BM_CentralDifferences)->Arg(0)->Arg(1);

}  // namespace
}  // namespace motid

BENCHMARK_MAIN();
