// The coupled joint of OpenSim models (CustomJoint): a joint transform that is a smooth function
// of the joint's coordinates (docs/design/coupled_joint.md).
//
// A SpatialTransform of three rotation axes and three translation axes. The joint motion is
//   A_J(q) = A(p(q), R(q)),  R = exp(f_1 [a_1 x]) exp(f_2 [a_2 x]) exp(f_3 [a_3 x]),
//   p = f_4 a_4 + f_5 a_5 + f_6 a_6,
// the rotations successive (each axis in the frame left by the previous rotation) and the
// translations along axes of the parent-side joint frame, each f_k = f_k(q_{c_k}) a function of one
// coordinate of the joint (or a constant). Its motion subspace K(q) (v_rel = K(q) qd, the body
// twist of the joint) depends on q; the algorithms use it and its derivatives through
// ComputeCoupledJointMotion().
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/spatial/transform.h"
#include "motid/spatial/types.h"

namespace motid {

/// A polynomial on each interval of sorted break points, p(x) = sum_j c_j (x - x_k)^j on piece k:
/// piece 0 for x < breaks[0], piece k for breaks[k-1] <= x < breaks[k], the last one beyond.
/// Constant, LinearFunction, PolynomialFunction, SimmSpline and NaturalCubicSpline (with OpenSim's
/// linear extrapolation) and MultiplierFunction (a scaled one) are all of this form.
struct PiecewisePolynomial {
  std::vector<double> breaks;        ///< m sorted break points (m >= 0)
  std::vector<double> origins;       ///< m + 1 expansion points x_k
  std::vector<double> coefficients;  ///< (m + 1) x (degree + 1), row k = c_0 .. c_degree of piece k
  int degree = 0;
  /// How it was defined, so that a writer can give the same definition back.
  enum class Origin { kPolynomial, kSimmSpline, kNaturalCubicSpline };
  Origin origin = Origin::kPolynomial;
  std::vector<double> knots_x, knots_y;  ///< the spline's points (splines only)

  int num_pieces() const { return static_cast<int>(origins.size()); }
  /// The piece holding x (comparisons only, so it works for any scalar with operator<).
  template <typename T>
  int Piece(const T& x) const {
    int lo = 0, hi = static_cast<int>(breaks.size());  // answer in [lo, hi]
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (x < breaks[mid])
        hi = mid;
      else
        lo = mid + 1;
    }
    return lo;
  }
  /// Value, first and second derivative at x, for any scalar type T (double or dual numbers).
  template <typename T>
  void Evaluate(const T& x, T* f, T* f1, T* f2) const {
    const int k = Piece(x);
    const double* c = coefficients.data() + k * (degree + 1);
    const T dx = x - origins[k];
    T v = T(c[degree]), d1 = T(0.0), d2 = T(0.0);
    for (int j = degree - 1; j >= 0; --j) {  // Horner, with the derivatives
      d2 = d2 * dx + 2.0 * d1;
      d1 = d1 * dx + v;
      v = v * dx + c[j];
    }
    *f = v;
    *f1 = d1;
    *f2 = d2;
  }
};

/// A function of one coordinate: a composition p_k(...p_1(x)) of piecewise polynomials (more
/// than one stage where a CoordinateCouplerConstraint makes the driving coordinate a function of
/// another), times `scale`.
struct CoupledFunction {
  std::vector<PiecewisePolynomial> stages;  ///< applied first to last; empty: the identity
  double scale = 1.0;

  /// Value, first and second derivative at x.
  template <typename T>
  void Evaluate(const T& x, T* f, T* f1, T* f2) const {
    T v = x, d1 = T(1.0), d2 = T(0.0);
    for (const PiecewisePolynomial& p : stages) {
      T g, g1, g2;
      p.Evaluate(v, &g, &g1, &g2);
      d2 = g2 * d1 * d1 + g1 * d2;  // (g o h)'' = g''(h) h'^2 + g'(h) h''
      d1 = g1 * d1;
      v = g;
    }
    *f = scale * v;
    *f1 = scale * d1;
    *f2 = scale * d2;
  }
  double operator()(double x) const {
    double f, f1, f2;
    Evaluate(x, &f, &f1, &f2);
    return f;
  }
};

/// Function builders with OpenSim's definitions. Throw motid::Error on invalid data.
CoupledFunction ConstantFunction(double value);
/// f(x) = slope x + intercept (OpenSim LinearFunction "slope intercept").
CoupledFunction LinearFunction(double slope, double intercept);
/// f(x) = c[0] x^n + ... + c[n] (OpenSim PolynomialFunction: highest power first).
CoupledFunction PolynomialFunction(const std::vector<double>& coefficients);
/// OpenSim's SimmSpline: the cubic spline of Forsythe, Malcolm and Moler (end third derivatives
/// from divided differences), linear beyond the end points.
CoupledFunction SimmSpline(const std::vector<double>& x, const std::vector<double>& y);
/// OpenSim's NaturalCubicSpline: zero second derivative at the ends, linear beyond them.
CoupledFunction NaturalCubicSpline(const std::vector<double>& x, const std::vector<double>& y);
/// scale * f (OpenSim MultiplierFunction).
CoupledFunction Multiplied(const CoupledFunction& f, double scale);
/// outer(inner(x)).
CoupledFunction Composed(const CoupledFunction& outer, const CoupledFunction& inner);

/// One axis of the spatial transform.
struct CoupledAxis {
  Vector3 axis = Vector3::UnitZ();  ///< unit direction (joint frame)
  int coordinate = -1;              ///< index in the joint's coordinates, -1: constant
  CoupledFunction function = ConstantFunction(0.0);
};

/// OpenSim's CustomJoint with `num_coordinates` coordinates (1 .. 6): axes 0-2 rotations,
/// 3-5 translations.
struct CoupledJoint {
  int num_coordinates = 1;
  std::array<CoupledAxis, 6> axes;
};

/// The joint's motion and its derivatives at one state, all in the child (link) frame:
/// v_rel = K qd, vdot_rel = K qdd + Kdot qd, and per coordinate m (column m)
/// B_m = dv_rel/dq_m, C_m = dvdot_rel/dq_m, D_m = dvdot_rel/dqd_m; dK[m] = dK/dq_m.
/// Only the first num_coordinates columns are used.
struct CoupledJointMotion {
  Transform transform;  ///< A_J(q)
  Matrix6 K = Matrix6::Zero(), Kdot = Matrix6::Zero();
  Matrix6 B = Matrix6::Zero(), C = Matrix6::Zero(), D = Matrix6::Zero();
  std::array<Matrix6, 6> dK;
  Vector6 v_rel = Vector6::Zero(), vdot_rel = Vector6::Zero();
};

/// A_J(q) alone.
Transform CoupledJointTransform(const CoupledJoint& joint, const double* q);
/// K(q) alone (6 x n in the first n columns).
Matrix6 CoupledJointSubspace(const CoupledJoint& joint, const double* q);
/// Everything of CoupledJointMotion, allocation free (forward-mode dual numbers, second order).
void ComputeCoupledJointMotion(const CoupledJoint& joint, const double* q, const double* qd,
                               const double* qdd, CoupledJointMotion* out);

/// Throws motid::Error (naming `where`) if the joint is malformed: coordinate indices out of
/// range or unused, zero axes, empty functions.
void ValidateCoupledJoint(const CoupledJoint& joint, const std::string& where);

}  // namespace motid
