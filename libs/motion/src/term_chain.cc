// The quantities of the terms and the chain of their derivatives into a sample's coordinates.
#include <algorithm>
#include <cmath>

#include "motid/cmtm/jacobians.h"
#include "motid/spatial/so3.h"
#include "problem_internal.h"

namespace motid::internal {

Eigen::Matrix<double, 6, 1> TermQuantity(const Term& term, const Data& d, const MotionWorkspace& w,
                                         Vector3* e_orient_out) {
  // The quantity y.
  Eigen::Matrix<double, 6, 1> y = Eigen::Matrix<double, 6, 1>::Zero();
  const int link = term.point.link;
  const Vector3& o = term.point.offset;
  Vector3& e_orient = *e_orient_out;
  e_orient.setZero();
  switch (term.quantity) {
    case Quantity::kJointPosition:
      y[0] = w.q[term.coordinate];
      break;
    case Quantity::kJointVelocity:
      y[0] = w.qd[term.coordinate];
      break;
    case Quantity::kJointAcceleration:
      y[0] = w.qdd[term.coordinate];
      break;
    case Quantity::kJointTorque:
      y[0] = d.tau[term.coordinate];
      break;
    case Quantity::kJointForce:
      y = d.f_joint[link];
      break;
    case Quantity::kPointPosition:
      y.head<3>() = d.pose[link].p + d.pose[link].R * o;
      break;
    case Quantity::kPointVelocity: {
      const Vector6& v = d.v[link];
      y.head<3>() = d.pose[link].R * (v.head<3>() + v.tail<3>().cross(o));
      break;
    }
    case Quantity::kPointAcceleration: {
      const Vector6& v = d.v[link];
      const Vector6& a = d.vdot[link];
      const Vector3 u = v.head<3>() + v.tail<3>().cross(o);
      y.head<3>() = d.pose[link].R * (a.head<3>() + a.tail<3>().cross(o) + v.tail<3>().cross(u));
      break;
    }
    case Quantity::kLinkOrientation:
      e_orient = LogSO3(term.target_rotation.transpose() * d.pose[link].R);
      y.head<3>() = e_orient;
      break;
    case Quantity::kLinkAngularVelocity:
      y.head<3>() = d.pose[link].R * d.v[link].tail<3>();
      break;
    case Quantity::kLinkAngularAcceleration:
      y.head<3>() = d.pose[link].R * d.vdot[link].tail<3>();
      break;
    case Quantity::kPointDistance: {
      const Vector3 pa = d.pose[link].p + d.pose[link].R * o;
      const Vector3 pb = d.pose[term.other.link].p + d.pose[term.other.link].R * term.other.offset;
      y[0] = (pa - pb).norm();
      break;
    }
  }
  return y;
}

bool ChainTermGradient(const Model& model, const Term& term, const Data& d,
                       const Eigen::Matrix<double, 6, 1>& gy, const Vector3& e_orient,
                       MotionWorkspace* w) {
  const int nv = model.nv();
  const int link = term.point.link;
  const Vector3& o = term.point.offset;
  bool any_tau = false;
  // Chain dc/dy into dc/dx (coordinates) or into per-link link-motion weights.
  auto& wl = NeedsTrueAcceleration(term.quantity) ? w->w_kin : w->w_dyn;
  // Joint quantities have no link (link = -1): R and G serve the link quantities only.
  const Matrix3 R = link >= 0 ? d.pose[link].R : Matrix3::Identity();
  const Vector3 G = R.transpose() * gy.head<3>();  // dc/dy in the link frame
  switch (term.quantity) {
    case Quantity::kJointPosition:
      w->g_x[term.coordinate] += gy[0];
      break;
    case Quantity::kJointVelocity:
      w->g_x[nv + term.coordinate] += gy[0];
      break;
    case Quantity::kJointAcceleration:
      w->g_x[2 * nv + term.coordinate] += gy[0];
      break;
    case Quantity::kJointTorque:
      w->g_tau[term.coordinate] += gy[0];
      any_tau = true;
      break;
    case Quantity::kJointForce:
      GetJointForceJacobian(model, d, link, JacobianVariables::kCoordinates, w->N);
      w->g_x.noalias() += w->N.transpose() * gy;
      break;
    case Quantity::kPointPosition:  // dp = R (dalpha_lin + dalpha_ang x o)
      wl[link].segment<3>(0) += G;
      wl[link].segment<3>(3) += o.cross(G);
      break;
    case Quantity::kPointVelocity: {  // R (v + w x o)
      const Vector6& v = d.v[link];
      const Vector3 u = v.head<3>() + v.tail<3>().cross(o);
      wl[link].segment<3>(3) += u.cross(G);
      wl[link].segment<3>(6) += G;
      wl[link].segment<3>(9) += o.cross(G);
      break;
    }
    case Quantity::kPointAcceleration: {  // R (a + wdot x o + w x (v + w x o))
      const Vector6& v = d.v[link];
      const Vector6& a = d.vdot[link];
      const Vector3 om = v.tail<3>();
      const Vector3 u = v.head<3>() + om.cross(o);
      const Vector3 acc = a.head<3>() + a.tail<3>().cross(o) + om.cross(u);
      wl[link].segment<3>(3) += acc.cross(G);
      wl[link].segment<3>(6) += -om.cross(G);
      wl[link].segment<3>(9) += u.cross(G) - o.cross(om.cross(G));
      wl[link].segment<3>(12) += G;
      wl[link].segment<3>(15) += o.cross(G);
      break;
    }
    case Quantity::kLinkOrientation:  // de = J_r(e)^-1 dalpha_ang
      wl[link].segment<3>(3) += RightJacobianSO3(e_orient).transpose().inverse() * gy.head<3>();
      break;
    case Quantity::kLinkAngularVelocity:  // R w
      wl[link].segment<3>(3) += d.v[link].tail<3>().cross(G);
      wl[link].segment<3>(9) += G;
      break;
    case Quantity::kLinkAngularAcceleration:  // R wdot
      wl[link].segment<3>(3) += d.vdot[link].tail<3>().cross(G);
      wl[link].segment<3>(15) += G;
      break;
    case Quantity::kPointDistance: {
      const int lb = term.other.link;
      const Vector3 pa = d.pose[link].p + R * o;
      const Vector3 pb = d.pose[lb].p + d.pose[lb].R * term.other.offset;
      const double dist = std::max((pa - pb).norm(), 1e-12);
      const Vector3 ga = gy[0] * (pa - pb) / dist;
      const Vector3 Ga = R.transpose() * ga, Gb = -(d.pose[lb].R.transpose() * ga);
      wl[link].segment<3>(0) += Ga;
      wl[link].segment<3>(3) += o.cross(Ga);
      wl[lb].segment<3>(0) += Gb;
      wl[lb].segment<3>(3) += term.other.offset.cross(Gb);
      break;
    }
  }
  return any_tau;
}

}  // namespace motid::internal
