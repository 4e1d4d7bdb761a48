#include "motid/ident/coordinate_filter.h"

#include <cmath>
#include <string>

#include "motid/core/error.h"
#include "motid/core/format.h"
#include "motid/ident/signal.h"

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
  // OpenSim's Storage resamples linearly at its smallest step when the steps are not uniform
  // (times written rounded to 1 ms, as in many TRC and MOT files), then filters.
  const double mean_step = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  double min_step = mean_step;
  Eigen::Index min_at = 1;
  bool uniform = true;
  for (Eigen::Index i = 1; i < n; ++i) {
    const double step = t[i] - t[i - 1];
    if (!(step > 0.0))
      throw Error("coordinates: time does not increase at sample " + std::to_string(i) + " (" +
                  FormatShortest(t[i - 1]) + " s, then " + FormatShortest(t[i]) + " s)");
    uniform = uniform && std::abs(step - mean_step) <= 1e-6 * mean_step;
    if (step < min_step) {
      min_step = step;
      min_at = i;
    }
  }
  VectorX tp = t;
  MatrixX qp = q;
  if (!uniform) {
    if (min_step < 0.5 * mean_step)
      throw Error(
          "coordinates: samples are too irregular in time to resample for filtering (step " +
          FormatShortest(min_step) + " s at sample " + std::to_string(min_at) +
          ", below half the mean step " + FormatShortest(mean_step) + " s)");
    qp = ResampleUniform(t, q, 1.0 / min_step, &tp);
  }
  const double dt = uniform ? mean_step : min_step;
  PadOddReflection(static_cast<int>(tp.size() / 2), &tp, &qp);
  return NaturalSpline(options.spline_degree, tp,
                       LowpassThirdOrderZeroPhase(qp, dt, options.cutoff_hz));
}

}  // namespace motid
