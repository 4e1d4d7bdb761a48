#include "motid/cmtm/classical_derivatives.h"

#include "kinematic_pass.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/core/error.h"

namespace motid {

ClassicalDerivativesWorkspace::ClassicalDerivativesWorkspace(const Model& model)
    : dv(model.num_links(), Vector6::Zero()),
      dvdot(model.num_links(), Vector6::Zero()),
      dF(model.num_links(), Vector6::Zero()),
      in_subtree(model.num_links(), 0),
      column(VectorX::Zero(model.nv())) {}

namespace {

enum class Variable { kQ, kQd, kQdd };

// Directional derivative of all torques with respect to variable `var` of the 1-DOF joint of
// link k, written to column `out` (size nv).
template <typename Out>
void DifferentiateOneVariable(const Model& model, const Data& d, int k, Variable var,
                              ClassicalDerivativesWorkspace* w, Out&& out) {
  const int n = model.num_links();
  const Vector6 K = model.K(k).col(0);
  // Forward: only the subtree of k moves.
  w->in_subtree[k] = 1;
  for (int i = k; i < n; ++i) {
    const int p = model.parent(i);
    if (i > k) w->in_subtree[i] = p >= k && w->in_subtree[p];
    if (!w->in_subtree[i]) continue;
    const Transform& A = d.pose_rel[i];
    Vector6 dv = Vector6::Zero(), dvdot = Vector6::Zero();
    if (i == k) {
      const Vector6 x = d.v[i] - d.v_rel[i];  // A^-1 v_p
      const Vector6 y =
          p < 0 ? A.ActInverse(internal::GravityBaseAcceleration(model)) : A.ActInverse(d.vdot[p]);
      switch (var) {
        case Variable::kQ:  // d(A^-1 x)/dq = -[K.] A^-1 x
          dv = MotionCross(x, K);
          dvdot = MotionCross(y, K) + MotionCross(dv, d.v_rel[i]);
          break;
        case Variable::kQd:
          dv = K;
          dvdot = MotionCross(x, K);
          break;
        case Variable::kQdd:
          dv.setZero();
          dvdot = K;
          break;
      }
    } else {
      const Vector6 dvp = A.ActInverse(w->dv[p]);
      dv = dvp;
      dvdot = A.ActInverse(w->dvdot[p]) + MotionCross(dvp, d.v_rel[i]);
    }
    w->dv[i] = dv;
    w->dvdot[i] = dvdot;
    // d(M vdot - [v.]^T M v)
    const SpatialInertia& M = model.link(i).inertia;
    w->dF[i] =
        M * dvdot - MotionCrossTranspose(dv, M * d.v[i]) - MotionCrossTranspose(d.v[i], M * dv);
  }
  // Backward over the subtree (children before parents) ...
  for (int i = n - 1; i > k; --i) {
    if (!w->in_subtree[i]) continue;
    w->dF[model.parent(i)] += d.pose_rel[i].ActForce(w->dF[i]);
    internal::ApplyKTranspose(model, i, w->dF[i], &out[model.link(i).idx_v]);
  }
  // ... then up the path to the root: only the child on the path varies.
  Vector6 dF = w->dF[k];
  for (int i = k; i >= 0; i = model.parent(i)) {
    internal::ApplyKTranspose(model, i, dF, &out[model.link(i).idx_v]);
    if (model.parent(i) < 0) break;
    Vector6 up = d.pose_rel[i].ActForce(dF);
    if (i == k && var == Variable::kQ)  // d(A^-T) f = -A^-T [K.]^T f (Eq. 74, corrected)
      up -= d.pose_rel[i].ActForce(MotionCrossTranspose(K, d.f_joint[i]));
    dF = up;
  }
}

void CheckOneDof(const Model& model) {
  for (int i = 0; i < model.num_links(); ++i) {
    const JointType t = model.joint_type(i);
    if (t == JointType::kSpherical || t == JointType::kFree || t == JointType::kCoupled)
      throw Error("classical torque derivatives: joint '" + model.link(i).joint_name +
                  "' is not a 1-DOF joint");
  }
}

}  // namespace

void ComputeTorqueJacobianClassical(const Model& model, const Eigen::Ref<const VectorX>& q,
                                    const Eigen::Ref<const VectorX>& qd,
                                    const Eigen::Ref<const VectorX>& qdd, Data* data,
                                    ClassicalDerivativesWorkspace* work, Eigen::Ref<MatrixX> dtau) {
  CheckOneDof(model);
  const int nv = model.nv();
  ComputeInverseDynamics(model, q, qd, qdd, data);
  dtau.setZero();
  for (int k = 0; k < model.num_links(); ++k) {
    if (model.link(k).nv == 0) continue;
    const int c = model.link(k).idx_v;
    DifferentiateOneVariable(model, *data, k, Variable::kQ, work, dtau.col(c));
    DifferentiateOneVariable(model, *data, k, Variable::kQd, work, dtau.col(nv + c));
    DifferentiateOneVariable(model, *data, k, Variable::kQdd, work, dtau.col(2 * nv + c));
  }
}

void ComputeTorqueJacobianRowClassical(const Model& model, const Eigen::Ref<const VectorX>& q,
                                       const Eigen::Ref<const VectorX>& qd,
                                       const Eigen::Ref<const VectorX>& qdd, int row, Data* data,
                                       ClassicalDerivativesWorkspace* work,
                                       Eigen::Ref<Eigen::RowVectorXd> dtau_row) {
  CheckOneDof(model);
  const int nv = model.nv();
  ComputeInverseDynamics(model, q, qd, qdd, data);
  dtau_row.setZero();
  VectorX& column = work->column;
  for (int k = 0; k < model.num_links(); ++k) {
    if (model.link(k).nv == 0) continue;
    const int c = model.link(k).idx_v;
    const Variable vars[3] = {Variable::kQ, Variable::kQd, Variable::kQdd};
    for (int b = 0; b < 3; ++b) {
      column.setZero();
      DifferentiateOneVariable(model, *data, k, vars[b], work, column);
      dtau_row(b * nv + c) = column(row);
    }
  }
}

}  // namespace motid
