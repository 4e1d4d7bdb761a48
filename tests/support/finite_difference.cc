#include "motid/testing/finite_difference.h"

#include <algorithm>

namespace motid::testing {

MatrixX CentralDifference(const std::function<VectorX(const VectorX&)>& f, const VectorX& x,
                          double h) {
  const VectorX f0 = f(x);
  MatrixX J(f0.size(), x.size());
  VectorX xp = x, xm = x;
  for (int j = 0; j < x.size(); ++j) {
    xp[j] = x[j] + h;
    xm[j] = x[j] - h;
    J.col(j) = (f(xp) - f(xm)) / (2.0 * h);
    xp[j] = xm[j] = x[j];
  }
  return J;
}

double MaxError(const MatrixX& a, const MatrixX& b) {
  if (a.size() == 0) return 0.0;
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace motid::testing
