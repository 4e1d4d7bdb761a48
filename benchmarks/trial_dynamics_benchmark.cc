// Joint moments of a 1000-frame trial (motid dynamics' work): the coordinate processing (padding,
// filter, quintic spline), the external loads' splines and one inverse dynamics with two ground
// reactions per frame. Items per second = frames per second. With the shared data present the
// OpenSim gait model subject01.osim is used (23 coordinates, CustomJoints); otherwise the
// humanoid-like tree.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "motid/dynamics/trial_dynamics.h"
#include "motid/model/builders.h"
#include "motid/model/osim.h"

namespace motid {
namespace {

struct Trial {
  Model model;
  ModelCoordinates names;
  TimeTable coordinates, grf;
  ExternalLoadsSpec spec;
};

Trial MakeTrial(int frames) {
  Trial t;
  std::filesystem::path osim;
  if (const char* shared = std::getenv("MOTID_SHARED"))
    osim = std::filesystem::path(shared) / "data/mocap/opensim-core-id-tests/subject01.osim";
  if (!osim.empty() && std::filesystem::exists(osim)) {
    OsimModel m = ReadOsim(osim);
    t.model = std::move(m.model);
    for (const OsimCoordinate& c : m.coordinates) t.names.names.push_back(c.name);
    t.names.default_q = DefaultCoordinates(m);
  } else {
    t.model = MakeHumanoid();
    for (int v = 0; v < t.model.nv(); ++v)
      t.names.names.push_back(std::string("q").append(std::to_string(v)));
    t.names.default_q = VectorX::Zero(t.model.nv());
  }
  const int nv = t.model.nv();
  const double rate = 100.0;
  t.coordinates.labels = t.names.names;
  t.coordinates.time = VectorX::LinSpaced(frames, 0.0, (frames - 1) / rate);
  t.coordinates.values.resize(frames, nv);
  for (int i = 0; i < frames; ++i)
    for (int v = 0; v < nv; ++v)
      t.coordinates.values(i, v) =
          t.names.default_q[v] + 0.2 * std::sin(0.7 * v + 6.0 * t.coordinates.time[i]);
  // Two plates at 10 times the coordinate rate, loads on the last two links.
  const int samples = 10 * (frames - 1) + 1;
  t.grf.time = VectorX::LinSpaced(samples, 0.0, (frames - 1) / rate);
  t.grf.labels = {"a_vx", "a_vy", "a_vz", "a_px", "a_py", "a_pz",
                  "b_vx", "b_vy", "b_vz", "b_px", "b_py", "b_pz"};
  t.grf.values.resize(samples, 12);
  for (int i = 0; i < samples; ++i) {
    const double s = t.grf.time[i];
    t.grf.values.row(i) << 10 * std::sin(s), 400 + 200 * std::sin(5 * s), 3, 0.1 * s, 0, 0.05,
        -10 * std::sin(s), 400 - 200 * std::sin(5 * s), -3, 0.1 * s + 0.5, 0, -0.05;
  }
  for (int k = 0; k < 2; ++k) {
    ExternalForceSpec f;
    f.name = k == 0 ? "a" : "b";
    f.applied_to_body = t.model.link(t.model.num_links() - 1 - k).name;
    f.force_identifier = f.name + "_v";
    f.point_identifier = f.name + "_p";
    t.spec.forces.push_back(f);
  }
  return t;
}

void BM_TrialDynamics(benchmark::State& st) {
  const int frames = static_cast<int>(st.range(0));
  const Trial t = MakeTrial(frames);
  const ExternalLoads loads(t.spec, t.grf, t.model, "grf");
  TrialDynamicsOptions o;
  o.cutoff_hz = 6.0;
  for (auto _ : st) {
    const TrialDynamicsResult r = ComputeTrialDynamics(t.model, t.names, t.coordinates, &loads, o);
    benchmark::DoNotOptimize(r.generalized_forces.data());
  }
  st.SetItemsProcessed(st.iterations() * frames);
  st.SetLabel(t.model.name() + ", nv " + std::to_string(t.model.nv()));
}
BENCHMARK(BM_TrialDynamics)->Arg(1000)->Unit(benchmark::kMillisecond);

// The loads' spline fit alone (done once per trial).
void BM_ExternalLoadsFit(benchmark::State& st) {
  const Trial t = MakeTrial(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    const ExternalLoads loads(t.spec, t.grf, t.model, "grf");
    benchmark::DoNotOptimize(&loads);
  }
}
BENCHMARK(BM_ExternalLoadsFit)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace motid

BENCHMARK_MAIN();
