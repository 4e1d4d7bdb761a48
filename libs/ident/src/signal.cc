#include "motid/ident/signal.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "motid/core/error.h"

namespace motid {

std::vector<SecondOrderSection> DesignButterworthLowPass(int order, double cutoff_hz,
                                                         double sample_rate_hz) {
  if (order < 1 || order > 20)
    throw Error("Butterworth filter: order " + std::to_string(order) + " is not in 1..20");
  if (!(sample_rate_hz > 0.0) || !(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz) ||
      !std::isfinite(sample_rate_hz))
    throw Error("Butterworth filter: the cutoff " + std::to_string(cutoff_hz) +
                " Hz must lie between 0 and half the sampling rate " +
                std::to_string(sample_rate_hz) + " Hz");
  const double fs2 = 2.0 * sample_rate_hz;
  const double wc = fs2 * std::tan(M_PI * cutoff_hz / sample_rate_hz);  // pre-warped
  std::vector<SecondOrderSection> sections;
  // Analog poles wc exp(i pi (2k + n + 1) / (2n)); the upper half-plane ones k < n/2 with their
  // conjugates make the biquads, a real pole (odd n) a first-order section.
  for (int k = 0; k < order / 2; ++k) {
    const std::complex<double> s =
        wc * std::exp(std::complex<double>(0.0, M_PI * (2.0 * k + order + 1) / (2.0 * order)));
    const std::complex<double> z = (fs2 + s) / (fs2 - s);
    SecondOrderSection q;
    q.a1 = -2.0 * z.real();
    q.a2 = std::norm(z);
    const double g = (1.0 + q.a1 + q.a2) / 4.0;  // unit gain at z = 1
    q.b0 = g;
    q.b1 = 2.0 * g;
    q.b2 = g;
    sections.push_back(q);
  }
  if (order % 2 == 1) {
    const double z = (fs2 - wc) / (fs2 + wc);
    SecondOrderSection q;
    q.a1 = -z;
    const double g = (1.0 - z) / 2.0;
    q.b0 = g;
    q.b1 = g;
    sections.push_back(q);
  }
  return sections;
}

namespace {

// One column through the cascade (transposed direct form II), started in the steady state of
// x[0].
void FilterColumn(const std::vector<SecondOrderSection>& sections, Eigen::Ref<VectorX> x) {
  const Eigen::Index n = x.size();
  if (n == 0) return;
  for (const SecondOrderSection& q : sections) {
    const double x0 = x[0];
    double s2 = (q.b2 - q.a2) * x0;
    double s1 = (1.0 - q.b0) * x0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double in = x[i];
      const double y = q.b0 * in + s1;
      s1 = q.b1 * in - q.a1 * y + s2;
      s2 = q.b2 * in - q.a2 * y;
      x[i] = y;
    }
  }
}

}  // namespace

MatrixX FilterForward(const std::vector<SecondOrderSection>& sections,
                      const Eigen::Ref<const MatrixX>& x) {
  MatrixX y = x;
  for (Eigen::Index c = 0; c < y.cols(); ++c) FilterColumn(sections, y.col(c));
  return y;
}

MatrixX FilterZeroPhase(const std::vector<SecondOrderSection>& sections,
                        const Eigen::Ref<const MatrixX>& x) {
  const Eigen::Index n = x.rows();
  const Eigen::Index pad =
      std::min<Eigen::Index>(n - 1, 3 * (2 * static_cast<Eigen::Index>(sections.size()) + 1));
  MatrixX y(x.rows(), x.cols());
  VectorX ext(n + 2 * std::max<Eigen::Index>(pad, 0));
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    if (n == 0) break;
    const auto col = x.col(c);
    // Odd reflection about the end values keeps value and slope continuous.
    for (Eigen::Index i = 0; i < pad; ++i) {
      ext[i] = 2.0 * col[0] - col[pad - i];
      ext[pad + n + i] = 2.0 * col[n - 1] - col[n - 2 - i];
    }
    ext.segment(pad, n) = col;
    FilterColumn(sections, ext);
    ext.reverseInPlace();
    FilterColumn(sections, ext);
    ext.reverseInPlace();
    y.col(c) = ext.segment(pad, n);
  }
  return y;
}

MatrixX Differentiate(const Eigen::Ref<const VectorX>& t, const Eigen::Ref<const MatrixX>& x) {
  const Eigen::Index n = t.size();
  if (n < 3 || x.rows() != n)
    throw Error("differentiation needs at least 3 samples and one time per sample (got " +
                std::to_string(n) + " times, " + std::to_string(x.rows()) + " samples)");
  for (Eigen::Index i = 1; i < n; ++i)
    if (!(t[i] > t[i - 1]))
      throw Error("differentiation: time does not increase at sample " + std::to_string(i) +
                  " (t = " + std::to_string(t[i]) + " s after " + std::to_string(t[i - 1]) + " s)");
  MatrixX d(n, x.cols());
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    const double hm = t[i] - t[i - 1], hp = t[i + 1] - t[i];
    d.row(i) = (hm * hm * x.row(i + 1) - hp * hp * x.row(i - 1) + (hp * hp - hm * hm) * x.row(i)) /
               (hm * hp * (hm + hp));
  }
  // One-sided, second order: the derivative at the end of the parabola through 3 samples.
  {
    const double h1 = t[1] - t[0], h2 = t[2] - t[1];
    d.row(0) = (-(2.0 * h1 + h2) / (h1 * (h1 + h2))) * x.row(0) +
               ((h1 + h2) / (h1 * h2)) * x.row(1) - (h1 / (h2 * (h1 + h2))) * x.row(2);
  }
  {
    const double h1 = t[n - 2] - t[n - 3], h2 = t[n - 1] - t[n - 2];
    d.row(n - 1) = (h2 / (h1 * (h1 + h2))) * x.row(n - 3) - ((h1 + h2) / (h1 * h2)) * x.row(n - 2) +
                   ((2.0 * h2 + h1) / (h2 * (h1 + h2))) * x.row(n - 1);
  }
  return d;
}

MatrixX ResampleUniform(const Eigen::Ref<const VectorX>& t, const Eigen::Ref<const MatrixX>& x,
                        double rate_hz, VectorX* t_out) {
  const Eigen::Index n = t.size();
  if (n < 2 || x.rows() != n || !(rate_hz > 0.0))
    throw Error("resampling needs at least 2 samples, one time per sample and a positive rate");
  for (Eigen::Index i = 1; i < n; ++i)
    if (!(t[i] > t[i - 1]))
      throw Error("resampling: time does not increase at sample " + std::to_string(i));
  const double dt = 1.0 / rate_hz;
  const Eigen::Index m = static_cast<Eigen::Index>(std::floor((t[n - 1] - t[0]) / dt + 1e-9)) + 1;
  t_out->resize(m);
  MatrixX y(m, x.cols());
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double ti = t[0] + static_cast<double>(i) * dt;
    (*t_out)[i] = ti;
    while (k + 2 < n && t[k + 1] < ti) ++k;
    const double u = std::clamp((ti - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0);
    y.row(i) = (1.0 - u) * x.row(k) + u * x.row(k + 1);
  }
  return y;
}

MatrixX Decimate(const Eigen::Ref<const MatrixX>& x, int factor) {
  if (factor < 1) throw Error("decimation factor " + std::to_string(factor) + " is below 1");
  const Eigen::Index m = (x.rows() + factor - 1) / factor;
  MatrixX y(m, x.cols());
  for (Eigen::Index i = 0; i < m; ++i) y.row(i) = x.row(i * factor);
  return y;
}

MatrixX Trim(const Eigen::Ref<const MatrixX>& x, int begin, int end) {
  if (begin < 0 || end < 0 || begin + end >= x.rows())
    throw Error("trimming " + std::to_string(begin) + " + " + std::to_string(end) + " of " +
                std::to_string(x.rows()) + " samples leaves nothing");
  return x.middleRows(begin, x.rows() - begin - end);
}

}  // namespace motid
