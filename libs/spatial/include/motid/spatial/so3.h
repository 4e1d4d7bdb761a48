// Rotation-vector maps of SO(3) used by spherical and free joints (paper Eq. 36 with q a rotation
// vector). All series near |q| = 0 follow docs/errata.md (Horner series below |q| = 1).
#pragma once

#include "motid/spatial/types.h"

namespace motid {

/// exp([q x]) by Rodrigues' formula.
Matrix3 ExpSO3(const Vector3& q);

/// Rotation vector of R with |q| <= pi (the inverse of ExpSO3 on that ball).
Vector3 LogSO3(const Matrix3& R);

/// Scalar coefficients of the right Jacobian and of its derivatives, as functions of t = |q|:
/// a = (1-cos t)/t^2, b = (t-sin t)/t^3, c1 = a'/t, c2 = b'/t, d1 = c1'/t, d2 = c2'/t.
struct So3Coefficients {
  double a, b, c1, c2, d1, d2;
};
So3Coefficients ComputeSo3Coefficients(double t);

/// The coefficients of first order only, with s = sin(t)/t (the factor of [q x] in exp([q x])),
/// from t^2 = |q|^2: one sin/cos pair for t >= 1, the series (no trigonometry) below.
struct So3FirstOrder {
  double s, a, b, c1, c2;
};
So3FirstOrder ComputeSo3FirstOrder(double t2);

/// What a forward recursion needs of a rotation-vector joint, from one evaluation of the
/// coefficients: R = exp([q x]), psi = J_r(q) qd and psidot = J_r(q) qdd + Jdot(q, qd) qd
/// (Eq. 37), with vector operations only. Any output pointer may be null.
void ComputeSo3Motion(const Vector3& q, const Vector3& qd, const Vector3& qdd, Matrix3* R,
                      Vector3* psi, Vector3* psidot);

/// Right Jacobian J_r(q) = I - a [q x] + b [q x]^2 with exp([q+dq x]) = exp([q x]) exp([J_r dq x]).
Matrix3 RightJacobianSO3(const Vector3& q);

/// Jacobians of the rotation-vector maps, for q and vectors u (docs/errata.md, Part 4):
///  W(q, u)      = d(J_r(q) u)/dq
///  Jdot(q, u)   = sum_i dJ_r/dq_i u_i  (the time derivative of J_r along qd = u)
///  Z(q, u)      = d(Jdot(q, u) u)/dq with u held fixed.
struct So3Derivatives {
  Matrix3 Jr;     ///< J_r(q)
  Matrix3 W_qd;   ///< W(q, qd)
  Matrix3 W_qdd;  ///< W(q, qdd)
  Matrix3 Jdot;   ///< Jdot(q, qd)
  Matrix3 Z_qd;   ///< Z(q, qd)
};

/// J_r(q) and, along (qd, qdd), the matrices the coordinate map Q of a spherical joint needs.
So3Derivatives ComputeSo3Derivatives(const Vector3& q, const Vector3& qd, const Vector3& qdd);

/// ComputeSo3Motion and ComputeSo3Derivatives from one evaluation of the coefficients (the
/// Jacobian pass of a spherical or free joint); R, psi, psidot may be null.
void ComputeSo3MotionAndDerivatives(const Vector3& q, const Vector3& qd, const Vector3& qdd,
                                    Matrix3* R, Vector3* psi, Vector3* psidot,
                                    So3Derivatives* derivatives);

/// J_r(q) and Jdot(q, qd) only (enough for psi = J_r qd and psidot = J_r qdd + Jdot qd).
void ComputeRightJacobianAndRate(const Vector3& q, const Vector3& qd, Matrix3* Jr, Matrix3* Jdot);

}  // namespace motid
