#include "motid/ident/coordinate_filter.h"

#include <cmath>
#include <string>

#include "motid/core/error.h"

namespace motid {

void PadOddReflection(int pad, VectorX* t, MatrixX* x) {
  const Eigen::Index n = x->rows();
  if (t->size() != n)
    throw Error("padding: " + std::to_string(t->size()) + " times for " + std::to_string(n) +
                " samples");
  if (pad < 0 || pad >= n)
    throw Error("padding: " + std::to_string(pad) + " samples, must be >= 0 and below the " +
                std::to_string(n) + " samples of the signal");
  if (pad == 0) return;
  VectorX tp(n + 2 * pad);
  MatrixX xp(n + 2 * pad, x->cols());
  tp.segment(pad, n) = *t;
  xp.middleRows(pad, n) = *x;
  for (int k = 1; k <= pad; ++k) {
    tp[pad - k] = 2.0 * (*t)[0] - (*t)[k];
    xp.row(pad - k) = 2.0 * x->row(0) - x->row(k);
    tp[pad + n - 1 + k] = 2.0 * (*t)[n - 1] - (*t)[n - 1 - k];
    xp.row(pad + n - 1 + k) = 2.0 * x->row(n - 1) - x->row(n - 1 - k);
  }
  *t = std::move(tp);
  *x = std::move(xp);
}

MatrixX LowpassThirdOrderZeroPhase(const Eigen::Ref<const MatrixX>& x, double sample_interval,
                                   double cutoff_hz) {
  const double T = sample_interval;
  if (!(T > 0.0) || !std::isfinite(T))
    throw Error("low-pass: the sample interval must be positive (got " + std::to_string(T) + ")");
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 / T))
    throw Error("low-pass: cut-off " + std::to_string(cutoff_hz) +
                " Hz must be positive and below half the sample rate (" + std::to_string(0.5 / T) +
                " Hz)");
  const Eigen::Index n = x.rows();
  if (n < 4) throw Error("low-pass: " + std::to_string(n) + " samples, at least 4 are needed");
  // H(s) = 1 / ((s + 1)(s^2 + s + 1)) at s = (z - 1) / (w (z + 1)), w = tan(pi fc T).
  const double w = std::tan(M_PI * cutoff_hz * T), w2 = w * w, w3 = w2 * w;
  const double d = (w + 1.0) * (w2 + w + 1.0);
  const double b[4] = {w3 / d, 3.0 * w3 / d, 3.0 * w3 / d, w3 / d};
  const double a[4] = {1.0, (3.0 * w3 + 2.0 * w2 - 2.0 * w - 3.0) / d,
                       (3.0 * w3 - 2.0 * w2 - 2.0 * w + 3.0) / d, (w - 1.0) * (w2 - w + 1.0) / d};
  MatrixX y(n, x.cols());
  VectorX in(n), out(n);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    in = x.col(c);
    for (int pass = 0; pass < 2; ++pass) {
      for (Eigen::Index i = 0; i < 3; ++i) out[i] = in[i];
      for (Eigen::Index i = 3; i < n; ++i)
        out[i] = b[0] * in[i] + b[1] * in[i - 1] + b[2] * in[i - 2] + b[3] * in[i - 3] -
                 a[1] * out[i - 1] - a[2] * out[i - 2] - a[3] * out[i - 3];
      in = out.reverse();
    }
    y.col(c) = in;  // reversed twice: original order
  }
  return y;
}

NaturalSpline ProcessCoordinates(const Eigen::Ref<const VectorX>& t,
                                 const Eigen::Ref<const MatrixX>& q,
                                 const CoordinateFilterOptions& options) {
  const Eigen::Index n = t.size();
  if (q.rows() != n)
    throw Error("coordinates: " + std::to_string(q.rows()) + " rows for " + std::to_string(n) +
                " times");
  if (options.cutoff_hz < 0.0) return NaturalSpline(options.spline_degree, t, q);
  if (n < 4) throw Error("coordinates: " + std::to_string(n) + " samples, at least 4 to filter");
  const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  for (Eigen::Index i = 1; i < n; ++i)
    if (!(std::abs((t[i] - t[i - 1]) - dt) <= 1e-6 * dt))
      throw Error("coordinates: samples are not uniformly spaced in time (step " +
                  std::to_string(t[i] - t[i - 1]) + " s at sample " + std::to_string(i) +
                  ", mean " + std::to_string(dt) + " s); filtering needs a uniform rate");
  VectorX tp = t;
  MatrixX qp = q;
  PadOddReflection(static_cast<int>(n / 2), &tp, &qp);
  return NaturalSpline(options.spline_degree, tp,
                       LowpassThirdOrderZeroPhase(qp, dt, options.cutoff_hz));
}

}  // namespace motid
