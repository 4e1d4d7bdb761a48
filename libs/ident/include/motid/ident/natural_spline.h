// The natural interpolating spline of odd degree 2m - 1 through samples (t_i, y_i): the function
// that passes through every sample and minimises the integral of its m-th derivative squared.
// It is a piecewise polynomial of degree 2m - 1, 2m - 2 times continuously differentiable, whose
// derivatives of orders m .. 2m - 2 vanish at both ends. Degree 5 (m = 3) is what OpenSim's
// GCVSpline fits with zero error variance, the spline its inverse-dynamics tool differentiates
// coordinates with; degree 3 is the classical natural cubic spline.
#pragma once

#include <Eigen/Core>

#include "motid/spatial/types.h"

namespace motid {

class NaturalSpline {
 public:
  NaturalSpline() = default;
  /// Fits the spline of `degree` (1, 3, 5 or 7) through (t, y); t strictly increasing, at
  /// least degree + 1 samples (2 for degree 1). Several signals at once: one column of `y` each.
  /// @throws motid::Error on a bad degree, too few samples, times that do not increase, or
  /// non-finite values.
  NaturalSpline(int degree, const Eigen::Ref<const VectorX>& t, const Eigen::Ref<const MatrixX>& y);

  int degree() const { return degree_; }
  int num_signals() const { return static_cast<int>(coefficients_.cols()); }
  double first_time() const { return t_[0]; }
  double last_time() const { return t_[t_.size() - 1]; }

  /// The `derivative`-th derivative (0 = value) of every signal at time `x`, clamped to the
  /// fitted range.
  /// @param[out] out  num_signals() values.
  void Evaluate(double x, int derivative, Eigen::Ref<VectorX> out) const;

 private:
  int degree_ = 0;
  VectorX t_;
  // Row 6 (degree + 1) * interval + k holds the coefficient of s^k on that interval, with
  // s = (x - t_i) / h_i in [0, 1]; one column per signal.
  MatrixX coefficients_;
};

}  // namespace motid
