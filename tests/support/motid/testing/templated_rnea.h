// A scalar-templated copy of the Newton-Euler recursion, for forward-mode automatic
// differentiation with ceres::Jet: the independent reference for the analytical Jacobians.
// It shares no code with libs/cmtm (only the Model's data), so a fault in one shows in the other.
#pragma once

#include <cmath>
#include <vector>

#include <ceres/jet.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "motid/model/model.h"

namespace motid::testing {

namespace rnea_internal {

template <typename T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using M3 = Eigen::Matrix<T, 3, 3>;

template <typename T>
M3<T> SkewT(const V3<T>& x) {
  M3<T> s;
  s << T(0), -x.z(), x.y(), x.z(), T(0), -x.x(), -x.y(), x.x(), T(0);
  return s;
}

// Coefficients a, b, c1, c2 of the right Jacobian as functions of x = |q|^2 (series below 1).
template <typename T>
void Coefficients(const T& x, T* a, T* b, T* c1, T* c2) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x < T(1.0)) {
    T fa(0.5), fb(1.0 / 6.0), xn(1.0), xn1(0.0), sign(1.0);
    *a = T(0);
    *b = T(0);
    *c1 = T(0);
    *c2 = T(0);
    for (int n = 0; n < 16; ++n) {
      *a += sign * xn * fa;
      *b += sign * xn * fb;
      if (n >= 1) {
        *c1 += sign * T(2.0 * n) * xn1 * fa;
        *c2 += sign * T(2.0 * n) * xn1 * fb;
      }
      xn1 = xn;
      xn *= x;
      fa /= T((2.0 * n + 3.0) * (2.0 * n + 4.0));
      fb /= T((2.0 * n + 4.0) * (2.0 * n + 5.0));
      sign = -sign;
    }
    return;
  }
  const T t = sqrt(x), s = sin(t), c = cos(t);
  *a = (T(1) - c) / x;
  *b = (t - s) / (x * t);
  *c1 = (t * s - T(2) * (T(1) - c)) / (x * x);
  *c2 = (T(3) * s - T(2) * t - t * c) / (x * x * t);
}

template <typename T>
M3<T> Exp(const V3<T>& q) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T x = q.squaredNorm();
  T sinc, cosc;
  if (x < T(1e-6)) {
    sinc = T(1) - x / T(6) + x * x / T(120);
    cosc = T(0.5) - x / T(24) + x * x / T(720);
  } else {
    const T t = sqrt(x);
    sinc = sin(t) / t;
    cosc = (T(1) - cos(t)) / x;
  }
  const M3<T> qx = SkewT(q);
  return M3<T>::Identity() + sinc * qx + cosc * qx * qx;
}

template <typename T>
struct Motion {  // [linear; angular]
  V3<T> l, a;
};

template <typename T>
Motion<T> Cross(const Motion<T>& x, const Motion<T>& y) {  // [x.] y
  return {x.a.cross(y.l) + x.l.cross(y.a), x.a.cross(y.a)};
}

// A coupled joint as the chain of its six elementary axes (translations along parent-side axes,
// then successive rotations), with the chain rule on each axis function: A_J = (RJ, pJ), the
// body twist psi and its derivative psidot. Independent of the K(q) derivatives of libs/model.
template <typename T>
void CoupledChain(const CoupledJoint& joint, const T* q, const T* qd, const T* qdd, M3<T>* RJ,
                  V3<T>* pJ, Motion<T>* psi, Motion<T>* psidot) {
  using std::cos;
  using std::sin;
  T u[6], ud[6], udd[6];
  for (int k = 0; k < 6; ++k) {
    const CoupledAxis& ax = joint.axes[k];
    T f1, f2;
    if (ax.coordinate < 0) {
      ax.function.Evaluate(T(0.0), &u[k], &f1, &f2);
      ud[k] = udd[k] = T(0.0);
    } else {
      const int c = ax.coordinate;
      ax.function.Evaluate(q[c], &u[k], &f1, &f2);
      ud[k] = f1 * qd[c];
      udd[k] = f2 * qd[c] * qd[c] + f1 * qdd[c];
    }
  }
  V3<T> p = V3<T>::Zero(), pd = V3<T>::Zero(), pdd = V3<T>::Zero();
  for (int k = 3; k < 6; ++k) {
    const V3<T> a = joint.axes[k].axis.cast<T>();
    p += u[k] * a;
    pd += ud[k] * a;
    pdd += udd[k] * a;
  }
  M3<T> R = M3<T>::Identity();
  V3<T> w = V3<T>::Zero(), al = V3<T>::Zero();
  for (int k = 0; k < 3; ++k) {
    const V3<T> a = joint.axes[k].axis.cast<T>();
    const T s = sin(u[k]), c = cos(u[k]);
    const M3<T> Rk = c * M3<T>::Identity() + s * SkewT(a) + (T(1) - c) * a * a.transpose();
    const V3<T> w_in = Rk.transpose() * w;
    al = Rk.transpose() * al + w_in.cross(a * ud[k]) + a * udd[k];
    w = w_in + a * ud[k];
    R = R * Rk;
  }
  *RJ = R;
  *pJ = p;
  psi->l = R.transpose() * pd;
  psi->a = w;
  psidot->l = R.transpose() * pdd - w.cross(psi->l);
  psidot->a = al;
}

}  // namespace rnea_internal

/// Joint torques for scalar type T (double or ceres::Jet), same conventions as
/// motid::ComputeInverseDynamics.
template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, 1> InverseDynamicsT(
    const Model& model, const Eigen::Matrix<T, Eigen::Dynamic, 1>& q,
    const Eigen::Matrix<T, Eigen::Dynamic, 1>& qd, const Eigen::Matrix<T, Eigen::Dynamic, 1>& qdd) {
  using namespace rnea_internal;
  using std::cos;
  using std::sin;
  const int n = model.num_links();
  std::vector<M3<T>> R(n);
  std::vector<V3<T>> P(n);
  std::vector<Motion<T>> v(n), a(n), f(n), Kpsi(n);
  Eigen::Matrix<T, Eigen::Dynamic, 1> tau(model.nv());
  const Motion<T> a0{(-model.gravity()).cast<T>(), V3<T>::Zero()};
  for (int i = 0; i < n; ++i) {
    const Link& L = model.link(i);
    const int iv = L.idx_v;
    M3<T> RJ = M3<T>::Identity();
    V3<T> pJ = V3<T>::Zero();
    Motion<T> psi{V3<T>::Zero(), V3<T>::Zero()}, psidot = psi;
    switch (TypeOf(L.joint)) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute: {
        const V3<T> ax = std::get<RevoluteJoint>(L.joint).axis.cast<T>();
        const T s = sin(q[iv]), c = cos(q[iv]);
        RJ = c * M3<T>::Identity() + s * SkewT(ax) + (T(1) - c) * ax * ax.transpose();
        psi.a = ax * qd[iv];
        psidot.a = ax * qdd[iv];
        break;
      }
      case JointType::kPrismatic: {
        const V3<T> ax = std::get<PrismaticJoint>(L.joint).axis.cast<T>();
        pJ = ax * q[iv];
        psi.l = ax * qd[iv];
        psidot.l = ax * qdd[iv];
        break;
      }
      case JointType::kSpherical:
      case JointType::kFree: {
        const bool is_free = TypeOf(L.joint) == JointType::kFree;
        const int r = is_free ? iv + 3 : iv;
        const V3<T> qr = q.template segment<3>(r), wr = qd.template segment<3>(r),
                    ar = qdd.template segment<3>(r);
        RJ = Exp(qr);
        T ca, cb, cc1, cc2;
        Coefficients(qr.squaredNorm(), &ca, &cb, &cc1, &cc2);
        const M3<T> qx = SkewT(qr), wx = SkewT(wr);
        const M3<T> Jr = M3<T>::Identity() - ca * qx + cb * qx * qx;
        const T sq = qr.dot(wr);
        const M3<T> Jdot = -cc1 * sq * qx - ca * wx + cc2 * sq * qx * qx + cb * (wx * qx + qx * wx);
        psi.a = Jr * wr;
        psidot.a = Jr * ar + Jdot * wr;
        if (is_free) {
          pJ = q.template segment<3>(iv);
          const M3<T> Rt = RJ.transpose();
          psi.l = Rt * qd.template segment<3>(iv);
          psidot.l = Rt * qdd.template segment<3>(iv) - psi.a.cross(psi.l);
        }
        break;
      }
      case JointType::kCoupled:
        CoupledChain(std::get<CoupledJoint>(L.joint), q.data() + iv, qd.data() + iv,
                     qdd.data() + iv, &RJ, &pJ, &psi, &psidot);
        break;
    }
    const M3<T> R0 = L.placement.R.cast<T>();
    R[i] = R0 * RJ;
    P[i] = L.placement.p.cast<T>() + R0 * pJ;
    Kpsi[i] = psi;
    // A^-1 x for the relative transform (R, P)
    auto inv = [&](const Motion<T>& x) -> Motion<T> {
      return {R[i].transpose() * (x.l - P[i].cross(x.a)), R[i].transpose() * x.a};
    };
    const int p = L.parent;
    const Motion<T> vp = p < 0 ? Motion<T>{V3<T>::Zero(), V3<T>::Zero()} : inv(v[p]);
    const Motion<T> ap = p < 0 ? inv(a0) : inv(a[p]);
    v[i] = {vp.l + psi.l, vp.a + psi.a};
    const Motion<T> c = Cross(vp, psi);
    a[i] = {ap.l + c.l + psidot.l, ap.a + c.a + psidot.a};
    // f = M a - [v.]^T M v with M from (m, h, Io)
    const T m(L.inertia.mass());
    const V3<T> h = L.inertia.first_moment().cast<T>();
    const M3<T> Io = L.inertia.inertia_origin().cast<T>();
    auto mul = [&](const Motion<T>& x) -> Motion<T> {
      return {m * x.l - h.cross(x.a), h.cross(x.l) + Io * x.a};
    };
    const Motion<T> Ma = mul(a[i]), Mv = mul(v[i]);
    f[i] = {Ma.l + v[i].a.cross(Mv.l), Ma.a + v[i].l.cross(Mv.l) + v[i].a.cross(Mv.a)};
  }
  for (int i = n - 1; i >= 0; --i) {
    const Link& L = model.link(i);
    const int iv = L.idx_v;
    switch (TypeOf(L.joint)) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute:
        tau[iv] = std::get<RevoluteJoint>(L.joint).axis.cast<T>().dot(f[i].a);
        break;
      case JointType::kPrismatic:
        tau[iv] = std::get<PrismaticJoint>(L.joint).axis.cast<T>().dot(f[i].l);
        break;
      case JointType::kSpherical:
        tau.template segment<3>(iv) = f[i].a;
        break;
      case JointType::kFree:
        tau.template segment<3>(iv) = f[i].l;
        tau.template segment<3>(iv + 3) = f[i].a;
        break;
      case JointType::kCoupled: {  // tau_r = K_r^T f, K_r the joint twist for qd = e_r
        const CoupledJoint& cj = std::get<CoupledJoint>(L.joint);
        for (int r = 0; r < L.nv; ++r) {
          Eigen::Matrix<T, 6, 1> e = Eigen::Matrix<T, 6, 1>::Zero();
          e[r] = T(1.0);
          M3<T> RJ;
          V3<T> pJ;
          Motion<T> Kr, unused;
          CoupledChain(cj, q.data() + iv, e.data(), e.data(), &RJ, &pJ, &Kr, &unused);
          tau[iv + r] = Kr.l.dot(f[i].l) + Kr.a.dot(f[i].a);
        }
        break;
      }
    }
    const int p = L.parent;
    if (p >= 0) {  // A^-T f: [R f; R n + P x R f]
      const V3<T> fl = R[i] * f[i].l;
      f[p].l += fl;
      f[p].a += R[i] * f[i].a + P[i].cross(fl);
    }
  }
  return tau;
}

/// dtau/d(q, qd, qdd) (nv x 3nv) by chunked forward-mode automatic differentiation.
template <int kChunk = 8>
MatrixX TorqueJacobianAutoDiff(const Model& model, const VectorX& q, const VectorX& qd,
                               const VectorX& qdd) {
  using J = ceres::Jet<double, kChunk>;
  const int nv = model.nv();
  Eigen::Matrix<J, Eigen::Dynamic, 1> x[3] = {q.cast<J>(), qd.cast<J>(), qdd.cast<J>()};
  MatrixX out(nv, 3 * nv);
  for (int start = 0; start < 3 * nv; start += kChunk) {
    for (int k = 0; k < kChunk && start + k < 3 * nv; ++k)
      x[(start + k) / nv][(start + k) % nv].v[k] = 1.0;
    const Eigen::Matrix<J, Eigen::Dynamic, 1> tau = InverseDynamicsT<J>(model, x[0], x[1], x[2]);
    for (int k = 0; k < kChunk && start + k < 3 * nv; ++k) {
      for (int r = 0; r < nv; ++r) out(r, start + k) = tau[r].v[k];
      x[(start + k) / nv][(start + k) % nv].v[k] = 0.0;
    }
  }
  return out;
}

}  // namespace motid::testing
