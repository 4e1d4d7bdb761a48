#include "motid/model/coupled_joint.h"

#include <cmath>

#include "dual.h"
#include "motid/core/error.h"

namespace motid {

namespace {

using internal::Dual;

// ---- functions ----

PiecewisePolynomial Polynomial(const std::vector<double>& c_ascending) {
  PiecewisePolynomial p;
  p.degree = static_cast<int>(c_ascending.size()) - 1;
  p.origins = {0.0};
  p.coefficients = c_ascending;
  return p;
}

void CheckKnots(const std::vector<double>& x, const std::vector<double>& y, const char* what) {
  if (x.size() != y.size())
    throw Error(std::string(what) + ": " + std::to_string(x.size()) + " x values but " +
                std::to_string(y.size()) + " y values");
  if (x.size() < 2) throw Error(std::string(what) + ": needs at least two points");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw Error(std::string(what) + ": point " + std::to_string(i) + " is not finite");
    if (i > 0 && !(x[i] > x[i - 1]))
      throw Error(std::string(what) + ": x values are not increasing at point " +
                  std::to_string(i));
  }
}

// Cubic pieces y_k + b_k dx + c_k dx^2 + d_k dx^3 on [x_k, x_k+1], lines y_0 + b_0 (x - x_0) and
// y_n + b_n (x - x_n) beyond the ends.
CoupledFunction CubicPieces(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& b, const std::vector<double>& c,
                            const std::vector<double>& d) {
  const int n = static_cast<int>(x.size());
  PiecewisePolynomial p;
  p.degree = 3;
  p.breaks = x;
  p.origins.push_back(x[0]);
  p.coefficients.insert(p.coefficients.end(), {y[0], b[0], 0.0, 0.0});
  for (int k = 0; k + 1 < n; ++k) {
    p.origins.push_back(x[k]);
    p.coefficients.insert(p.coefficients.end(), {y[k], b[k], c[k], d[k]});
  }
  p.origins.push_back(x[n - 1]);
  p.coefficients.insert(p.coefficients.end(), {y[n - 1], b[n - 1], 0.0, 0.0});
  p.knots_x = x;
  p.knots_y = y;
  CoupledFunction f;
  f.stages.push_back(std::move(p));
  return f;
}

}  // namespace

CoupledFunction ConstantFunction(double value) {
  if (!std::isfinite(value)) throw Error("Constant: value is not finite");
  CoupledFunction f;
  f.stages.push_back(Polynomial({value}));
  return f;
}

CoupledFunction LinearFunction(double slope, double intercept) {
  if (!std::isfinite(slope) || !std::isfinite(intercept))
    throw Error("LinearFunction: coefficients are not finite");
  CoupledFunction f;
  f.stages.push_back(Polynomial({intercept, slope}));
  return f;
}

CoupledFunction PolynomialFunction(const std::vector<double>& coefficients) {
  if (coefficients.empty()) throw Error("PolynomialFunction: no coefficients");
  for (double c : coefficients)
    if (!std::isfinite(c)) throw Error("PolynomialFunction: coefficient is not finite");
  CoupledFunction f;
  f.stages.push_back(Polynomial(std::vector<double>(coefficients.rbegin(), coefficients.rend())));
  return f;
}

CoupledFunction SimmSpline(const std::vector<double>& x, const std::vector<double>& y) {
  CheckKnots(x, y, "SimmSpline");
  const int n = static_cast<int>(x.size());
  std::vector<double> b(n, 0.0), c(n, 0.0), d(n, 0.0);
  if (n == 2) {
    b[0] = b[1] = (y[1] - y[0]) / (x[1] - x[0]);
    CoupledFunction f = CubicPieces(x, y, b, c, d);
    f.stages[0].origin = PiecewisePolynomial::Origin::kSimmSpline;
    return f;
  }
  // Forsythe, Malcolm and Moler, "Computer Methods for Mathematical Computations" (1977): the
  // tridiagonal system for the second derivatives (b diagonal, d off-diagonal, c right-hand
  // side), end conditions matching the third derivative to divided differences.
  const int m = n - 1;
  d[0] = x[1] - x[0];
  c[1] = (y[1] - y[0]) / d[0];
  for (int i = 1; i < m; ++i) {
    d[i] = x[i + 1] - x[i];
    b[i] = 2.0 * (d[i - 1] + d[i]);
    c[i + 1] = (y[i + 1] - y[i]) / d[i];
    c[i] = c[i + 1] - c[i];
  }
  b[0] = -d[0];
  b[m] = -d[m - 1];
  c[0] = c[m] = 0.0;
  if (n > 3) {
    c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0]);
    c[m] = c[m - 1] / (x[m] - x[n - 3]) - c[n - 3] / (x[m - 1] - x[n - 4]);
    c[0] = c[0] * d[0] * d[0] / (x[3] - x[0]);
    c[m] = -c[m] * d[m - 1] * d[m - 1] / (x[m] - x[n - 4]);
  }
  for (int i = 1; i < n; ++i) {
    const double t = d[i - 1] / b[i - 1];
    b[i] -= t * d[i - 1];
    c[i] -= t * c[i - 1];
  }
  c[m] /= b[m];
  for (int i = m - 1; i >= 0; --i) c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
  b[m] = (y[m] - y[m - 1]) / d[m - 1] + d[m - 1] * (c[m - 1] + 2.0 * c[m]);
  for (int i = 0; i < m; ++i) {
    b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] *= 3.0;
  }
  c[m] *= 3.0;
  CoupledFunction f = CubicPieces(x, y, b, c, d);
  f.stages[0].origin = PiecewisePolynomial::Origin::kSimmSpline;
  return f;
}

CoupledFunction NaturalCubicSpline(const std::vector<double>& x, const std::vector<double>& y) {
  CheckKnots(x, y, "NaturalCubicSpline");
  const int n = static_cast<int>(x.size());
  // Second derivatives s with s_0 = s_{n-1} = 0 (Thomas algorithm on the interior rows).
  std::vector<double> s(n, 0.0), diag(n, 1.0), rhs(n, 0.0), h(n - 1);
  for (int i = 0; i + 1 < n; ++i) h[i] = x[i + 1] - x[i];
  std::vector<double> upper(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) {
    const double lower = h[i - 1];
    diag[i] = 2.0 * (h[i - 1] + h[i]) - lower * upper[i - 1];
    upper[i] = h[i] / diag[i];
    rhs[i] =
        (6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]) - lower * rhs[i - 1]) /
        diag[i];
  }
  for (int i = n - 2; i >= 1; --i) s[i] = rhs[i] - upper[i] * s[i + 1];
  std::vector<double> b(n), c(n), d(n);
  for (int i = 0; i + 1 < n; ++i) {
    b[i] = (y[i + 1] - y[i]) / h[i] - h[i] * (2.0 * s[i] + s[i + 1]) / 6.0;
    c[i] = 0.5 * s[i];
    d[i] = (s[i + 1] - s[i]) / (6.0 * h[i]);
  }
  b[n - 1] = b[n - 2] + 2.0 * c[n - 2] * h[n - 2] + 3.0 * d[n - 2] * h[n - 2] * h[n - 2];
  c[n - 1] = d[n - 1] = 0.0;
  CoupledFunction f = CubicPieces(x, y, b, c, d);
  f.stages[0].origin = PiecewisePolynomial::Origin::kNaturalCubicSpline;
  return f;
}

CoupledFunction Multiplied(const CoupledFunction& f, double scale) {
  if (!std::isfinite(scale)) throw Error("MultiplierFunction: scale is not finite");
  CoupledFunction g = f;
  g.scale *= scale;
  return g;
}

CoupledFunction Composed(const CoupledFunction& outer, const CoupledFunction& inner) {
  CoupledFunction g = inner;
  if (g.scale != 1.0) {  // fold the inner scale into the first outer stage's argument
    PiecewisePolynomial s = Polynomial({0.0, g.scale});
    g.stages.push_back(std::move(s));
    g.scale = 1.0;
  }
  g.stages.insert(g.stages.end(), outer.stages.begin(), outer.stages.end());
  g.scale = outer.scale;
  return g;
}

// ---- kinematics ----

namespace {

template <typename T>
using M3 = std::array<T, 9>;  // row-major
template <typename T>
using V3 = std::array<T, 3>;

// exp(phi [a x]) for a unit axis a.
template <typename T>
M3<T> AxisRotation(const Vector3& a, const T& phi) {
  using std::cos;
  using std::sin;
  const T s = sin(phi), c = cos(phi), t = 1.0 - c;
  return {t * (a.x() * a.x()) + c,         t * (a.x() * a.y()) - s * a.z(),
          t * (a.x() * a.z()) + s * a.y(), t * (a.x() * a.y()) + s * a.z(),
          t * (a.y() * a.y()) + c,         t * (a.y() * a.z()) - s * a.x(),
          t * (a.x() * a.z()) - s * a.y(), t * (a.y() * a.z()) + s * a.x(),
          t * (a.z() * a.z()) + c};
}

template <typename T>
M3<T> Mul(const M3<T>& A, const M3<T>& B) {
  M3<T> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      C[3 * r + c] = A[3 * r] * B[c] + A[3 * r + 1] * B[3 + c] + A[3 * r + 2] * B[6 + c];
  return C;
}

// M^T a for a constant vector a.
template <typename T>
V3<T> MulTranspose(const M3<T>& M, const Vector3& a) {
  V3<T> out;
  for (int c = 0; c < 3; ++c) out[c] = a.x() * M[c] + a.y() * M[3 + c] + a.z() * M[6 + c];
  return out;
}

// Pose (R, p) and K(q) (6 x n, row-major K[r][c]) for any scalar type.
template <typename T>
void JointKinematics(const CoupledJoint& joint, const T* q, M3<T>* R, V3<T>* p, T K[6][6]) {
  T f[6], f1[6];
  for (int k = 0; k < 6; ++k) {
    const CoupledAxis& ax = joint.axes[k];
    T f2;
    if (ax.coordinate < 0) {
      ax.function.Evaluate(T(0.0), &f[k], &f1[k], &f2);
      f1[k] = T(0.0);
    } else {
      ax.function.Evaluate(q[ax.coordinate], &f[k], &f1[k], &f2);
    }
  }
  const M3<T> R1 = AxisRotation(joint.axes[0].axis, f[0]);
  const M3<T> R2 = AxisRotation(joint.axes[1].axis, f[1]);
  const M3<T> R3 = AxisRotation(joint.axes[2].axis, f[2]);
  const M3<T> R23 = Mul(R2, R3);
  *R = Mul(R1, R23);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) K[r][c] = T(0.0);
  // Body angular velocity sum_i (R_{i+1} .. R_3)^T a_i fdot_i.
  const V3<T> w[3] = {
      MulTranspose(R23, joint.axes[0].axis), MulTranspose(R3, joint.axes[1].axis),
      V3<T>{T(joint.axes[2].axis.x()), T(joint.axes[2].axis.y()), T(joint.axes[2].axis.z())}};
  for (int i = 0; i < 3; ++i) {
    const int c = joint.axes[i].coordinate;
    if (c < 0) continue;
    for (int r = 0; r < 3; ++r) K[3 + r][c] += f1[i] * w[i][r];
  }
  // Linear body velocity R^T pdot, pdot = sum_i a_i fdot_i (parent-side axes).
  *p = {T(0.0), T(0.0), T(0.0)};
  for (int i = 3; i < 6; ++i) {
    const Vector3& a = joint.axes[i].axis;
    for (int r = 0; r < 3; ++r) (*p)[r] += f[i] * a[r];
    const int c = joint.axes[i].coordinate;
    if (c < 0) continue;
    const V3<T> l = MulTranspose(*R, a);
    for (int r = 0; r < 3; ++r) K[r][c] += f1[i] * l[r];
  }
}

}  // namespace

namespace {

// Pose and K(q) at q, in Eigen types.
void Evaluate(const CoupledJoint& joint, const double* q, Transform* T, Matrix6* K) {
  M3<double> R;
  V3<double> p;
  double k[6][6];
  JointKinematics(joint, q, &R, &p, k);
  for (int r = 0; r < 3; ++r) {
    T->p[r] = p[r];
    for (int c = 0; c < 3; ++c) T->R(r, c) = R[3 * r + c];
  }
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) (*K)(r, c) = k[r][c];
}

}  // namespace

Transform CoupledJointTransform(const CoupledJoint& joint, const double* q) {
  Transform T;
  Matrix6 K;
  Evaluate(joint, q, &T, &K);
  return T;
}

Matrix6 CoupledJointSubspace(const CoupledJoint& joint, const double* q) {
  Transform T;
  Matrix6 K;
  Evaluate(joint, q, &T, &K);
  return K;
}

void ComputeCoupledJointMotion(const CoupledJoint& joint, const double* q, const double* qd,
                               const double* qdd, CoupledJointMotion* out) {
  // Inner partials: d/dq_m; outer partial: d/dt along q(t) = q + t qd.
  using Inner = Dual<double, 6>;
  using T = Dual<Inner, 1>;
  const int n = joint.num_coordinates;
  T qt[6];
  for (int m = 0; m < n; ++m) {
    qt[m].a = Inner(q[m], m);
    qt[m].v[0] = Inner(qd[m]);
  }
  M3<T> R;
  V3<T> p;
  T K[6][6];
  JointKinematics(joint, qt, &R, &p, K);
  for (int r = 0; r < 3; ++r) {
    out->transform.p[r] = p[r].a.a;
    for (int c = 0; c < 3; ++c) out->transform.R(r, c) = R[3 * r + c].a.a;
  }
  Eigen::Matrix<double, 6, 6> dKdot[6];
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      out->K(r, c) = K[r][c].a.a;
      out->Kdot(r, c) = K[r][c].v[0].a;
      for (int m = 0; m < 6; ++m) {
        out->dK[m](r, c) = K[r][c].a.v[m];
        dKdot[m](r, c) = K[r][c].v[0].v[m];
      }
    }
  }
  Vector6 qd6 = Vector6::Zero(), qdd6 = Vector6::Zero();
  for (int m = 0; m < n; ++m) {
    qd6[m] = qd[m];
    qdd6[m] = qdd[m];
  }
  out->v_rel.noalias() = out->K * qd6;
  out->vdot_rel.noalias() = out->K * qdd6 + out->Kdot * qd6;
  out->B.setZero();
  out->C.setZero();
  out->D.setZero();
  for (int m = 0; m < n; ++m) {
    out->B.col(m).noalias() = out->dK[m] * qd6;
    out->C.col(m).noalias() = out->dK[m] * qdd6 + dKdot[m] * qd6;
    out->D.col(m) = out->B.col(m) + out->Kdot.col(m);
  }
}

void ValidateCoupledJoint(const CoupledJoint& joint, const std::string& where) {
  const int n = joint.num_coordinates;
  if (n < 1 || n > 6)
    throw Error(where + ": a coupled joint needs 1 to 6 coordinates, not " + std::to_string(n));
  bool used[6] = {};
  for (int k = 0; k < 6; ++k) {
    const CoupledAxis& ax = joint.axes[k];
    const double norm = ax.axis.norm();
    if (!(norm > 1e-12) || !std::isfinite(norm) || std::abs(norm - 1.0) > 1e-9)
      throw Error(where + ": axis " + std::to_string(k + 1) + " is not a unit vector");
    if (ax.coordinate < -1 || ax.coordinate >= n)
      throw Error(where + ": axis " + std::to_string(k + 1) + " names coordinate " +
                  std::to_string(ax.coordinate) + " of " + std::to_string(n));
    if (ax.coordinate >= 0) used[ax.coordinate] = true;
    for (const PiecewisePolynomial& p : ax.function.stages) {
      if (p.degree < 0 || p.num_pieces() != static_cast<int>(p.breaks.size()) + 1 ||
          static_cast<int>(p.coefficients.size()) != p.num_pieces() * (p.degree + 1))
        throw Error(where + ": axis " + std::to_string(k + 1) + " has a malformed function");
    }
  }
  for (int c = 0; c < n; ++c)
    if (!used[c]) throw Error(where + ": coordinate " + std::to_string(c) + " drives no axis");
}

}  // namespace motid
