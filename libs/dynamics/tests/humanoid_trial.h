// A smooth multi-sine trial of the humanoid for the dynamics tests: its loads are the root wrench
// that `truth` needs for the true motion, 60/40 on the two feet, so the true coordinates of the
// true model leave no residual. The returned coordinates carry a slow error of `error_deg` on the
// trunk and hip joints (coordinates 3 .. 8).
#pragma once

#include <cmath>
#include <random>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/dynamics/residual_reduction.h"

namespace motid::testing {

inline ResidualReductionInput HumanoidTrial(const Model& truth, const Model& model, int T,
                                            double error_deg, unsigned seed) {
  const int nv = model.nv();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorX amp(nv), freq(nv), phase(nv);
  for (int j = 0; j < nv; ++j) {
    amp[j] = j < 3 ? 0.03 : 0.4 * u(rng);
    freq[j] = 2.0 * M_PI * (0.5 + 0.5 * std::abs(u(rng)));
    phase[j] = M_PI * u(rng);
  }
  ResidualReductionInput in;
  in.time.resize(T);
  in.q.resize(T, nv);
  in.qd.resize(T, nv);
  in.qdd.resize(T, nv);
  in.rotational.assign(static_cast<std::size_t>(nv), true);
  for (int j = 0; j < 3; ++j) in.rotational[static_cast<std::size_t>(j)] = false;
  const int foot_l = model.FindLink("left_leg_link6"), foot_r = model.FindLink("right_leg_link6");
  Data d(truth);
  for (int f = 0; f < T; ++f) {
    const double t = 0.01 * f;
    in.time[f] = t;
    VectorX q(nv), qd(nv), qdd(nv);
    for (int j = 0; j < nv; ++j) {
      const double s = freq[j] * t + phase[j];
      q[j] = amp[j] * std::sin(s);
      qd[j] = amp[j] * freq[j] * std::cos(s);
      qdd[j] = -amp[j] * freq[j] * freq[j] * std::sin(s);
    }
    q[2] += 0.95;
    const VectorX tau = ComputeInverseDynamics(truth, q, qd, qdd, {}, &d);
    const Transform A = d.pose[0];
    const Vector3 force = A.R * tau.head<3>(), moment = A.R * tau.segment<3>(3);
    std::vector<ExternalWrench> loads(2);
    for (int side = 0; side < 2; ++side) {
      ExternalWrench& w = loads[static_cast<std::size_t>(side)];
      w.link = side == 0 ? foot_l : foot_r;
      w.point = d.pose[w.link].p;
      const double share = side == 0 ? 0.6 : 0.4;
      w.force = share * force;
      w.moment = share * (moment - (w.point - A.p).cross(force));
    }
    in.loads.push_back(loads);
    const double a = error_deg * M_PI / 180.0, w0 = 2.0 * M_PI * 1.2;
    for (int j = 3; j < 9; ++j) {
      q[j] += a * std::sin(w0 * t + 0.3);
      qd[j] += a * w0 * std::cos(w0 * t + 0.3);
      qdd[j] -= a * w0 * w0 * std::sin(w0 * t + 0.3);
    }
    in.q.row(f) = q.transpose();
    in.qd.row(f) = qd.transpose();
    in.qdd.row(f) = qdd.transpose();
  }
  return in;
}

}  // namespace motid::testing
