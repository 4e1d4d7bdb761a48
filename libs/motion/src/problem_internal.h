// Private pieces of MotionProblem shared by its objective (problem.cc) and its Gauss-Newton
// normal equations (normal_equations.cc): the per-sample workspace, the quantity y of a term and
// the chain of dc/dy into the coordinates x = (q, qd, qdd) of a sample.
#pragma once

#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "motid/cmtm/data.h"
#include "motid/motion/terms.h"

namespace motid::internal {

inline bool NeedsTrueAcceleration(Quantity q) {
  return q == Quantity::kPointAcceleration || q == Quantity::kLinkAngularAcceleration;
}

/// body(c) for c in [0, chunks), on `num_threads` threads (0: all hardware threads).
template <typename Body>
void RunChunks(int num_threads, int chunks, const Body& body) {
  const int threads = num_threads > 0 ? num_threads : tbb::this_task_arena::max_concurrency();
  if (threads <= 1) {
    for (int c = 0; c < chunks; ++c) body(c);
  } else {
    tbb::task_arena arena(threads);
    arena.execute([&] { tbb::parallel_for(0, chunks, body); });
  }
}

/// Per-thread workspace of one sample at a time.
struct MotionWorkspace {
  explicit MotionWorkspace(const Model& m)
      : dyn(m),
        kin(m),
        J(18, 3 * m.nv()),
        N(6, 3 * m.nv()),
        row(3 * m.nv()),
        g_x(3 * m.nv()),
        g_tau(m.nv()),
        w_dyn(m.num_links()),
        w_kin(m.num_links()),
        q(m.nv()),
        qd(m.nv()),
        qdd(m.nv()) {}
  Data dyn, kin;
  MatrixX J, N;
  VectorX row, g_x, g_tau;
  std::vector<Eigen::Matrix<double, 18, 1>> w_dyn, w_kin;  // link-motion gradient weights
  VectorX q, qd, qdd;
  VectorX gradient;
};

/// The quantity y of `term` at the sample held in d and w (components beyond its size are zero);
/// for kLinkOrientation also the orientation error e (= y).
Eigen::Matrix<double, 6, 1> TermQuantity(const Term& term, const Data& d, const MotionWorkspace& w,
                                         Vector3* e_orient);

/// Adds dc/dy = gy of `term` chained to the sample's coordinates: into w->g_x directly, into
/// w->g_tau (to be multiplied by the torque Jacobian) or into the per-link link-motion weights
/// w->w_dyn / w->w_kin (to be multiplied by the link-motion Jacobians). True when g_tau changed.
bool ChainTermGradient(const Model& model, const Term& term, const Data& d,
                       const Eigen::Matrix<double, 6, 1>& gy, const Vector3& e_orient,
                       MotionWorkspace* w);

}  // namespace motid::internal
