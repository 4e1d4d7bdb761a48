#include "motid/ident/natural_spline.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "motid/core/error.h"

namespace motid {
namespace {

// k! / (k - j)!: the factor of the j-th derivative of s^k at s = 1.
double FallingFactorial(int k, int j) {
  double f = 1.0;
  for (int i = 0; i < j; ++i) f *= k - i;
  return f;
}

}  // namespace

NaturalSpline::NaturalSpline(int degree, const Eigen::Ref<const VectorX>& t,
                             const Eigen::Ref<const MatrixX>& y)
    : degree_(degree), t_(t) {
  if (degree != 1 && degree != 3 && degree != 5 && degree != 7)
    throw Error("natural spline: degree " + std::to_string(degree) + " is not 1, 3, 5 or 7");
  const int n = static_cast<int>(t.size());
  const int needed = degree == 1 ? 2 : degree + 1;
  if (n < needed)
    throw Error("natural spline: " + std::to_string(n) + " samples, degree " +
                std::to_string(degree) + " needs at least " + std::to_string(needed));
  if (y.rows() != n)
    throw Error("natural spline: " + std::to_string(y.rows()) + " values for " + std::to_string(n) +
                " times");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]))
      throw Error("natural spline: time " + std::to_string(i) + " is not finite");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw Error("natural spline: times do not increase at sample " + std::to_string(i));
  }
  if (!y.allFinite()) throw Error("natural spline: a value is not finite");

  const int p = degree + 1, m = p / 2, intervals = n - 1, unknowns = p * intervals;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(unknowns) * static_cast<std::size_t>(p));
  MatrixX rhs = MatrixX::Zero(unknowns, y.cols());
  int row = 0;
  auto at = [&](int interval, int k) { return p * interval + k; };
  for (int i = 0; i < intervals; ++i) {
    // Interpolation at both ends of the interval.
    entries.emplace_back(row, at(i, 0), 1.0);
    rhs.row(row++) = y.row(i);
    for (int k = 0; k < p; ++k) entries.emplace_back(row, at(i, k), 1.0);
    rhs.row(row++) = y.row(i + 1);
    if (i + 1 == intervals) break;
    // Derivatives 1 .. degree - 1 continuous at the knot t_{i+1}, scaled by h_i^j.
    const double ratio = (t[i + 1] - t[i]) / (t[i + 2] - t[i + 1]);
    for (int j = 1; j < degree; ++j) {
      for (int k = j; k < p; ++k) entries.emplace_back(row, at(i, k), FallingFactorial(k, j));
      entries.emplace_back(row, at(i + 1, j), -std::pow(ratio, j) * FallingFactorial(j, j));
      ++row;
    }
  }
  // Natural ends: derivatives m .. degree - 1 vanish at both ends.
  for (int j = m; j < degree; ++j) {
    entries.emplace_back(row++, at(0, j), 1.0);
    for (int k = j; k < p; ++k)
      entries.emplace_back(row, at(intervals - 1, k), FallingFactorial(k, j));
    ++row;
  }
  if (row != unknowns) throw Error("natural spline: internal count mismatch");

  Eigen::SparseMatrix<double> A(unknowns, unknowns);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success)
    throw Error("natural spline: the interpolation system is singular (" + lu.lastErrorMessage() +
                ")");
  coefficients_ = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !coefficients_.allFinite())
    throw Error("natural spline: solving the interpolation system failed");
}

void NaturalSpline::Evaluate(double x, int derivative, Eigen::Ref<VectorX> out) const {
  const int p = degree_ + 1;
  const Eigen::Index n = t_.size();
  x = std::clamp(x, t_[0], t_[n - 1]);
  const double* begin = t_.data();
  Eigen::Index i = std::upper_bound(begin, begin + n, x) - begin - 1;
  i = std::clamp<Eigen::Index>(i, 0, n - 2);
  const double h = t_[i + 1] - t_[i], s = (x - t_[i]) / h;
  out.setZero();
  if (derivative > degree_) return;
  // Horner on the derivative's polynomial in s.
  for (int k = degree_; k >= derivative; --k) {
    out = out * s;
    out += FallingFactorial(k, derivative) * coefficients_.row(p * i + k).transpose();
  }
  out /= std::pow(h, derivative);
}

}  // namespace motid
