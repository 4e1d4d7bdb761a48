// Signal processing for logged identification data (docs/identification.md): zero-phase
// Butterworth low-pass filtering, numerical differentiation, resampling, decimation and trimming.
// Matrices hold one signal per column, one sample per row.
#pragma once

#include <vector>

#include "motid/spatial/types.h"

namespace motid {

/// y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) x; a first-order section has b2 = a2 = 0.
struct SecondOrderSection {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

/// Digital Butterworth low-pass of `order` (1..20) with -3 dB at `cutoff_hz`, by the bilinear
/// transform with pre-warping, as a cascade of second-order sections with unit gain at DC.
/// Throws motid::Error unless 0 < cutoff_hz < sample_rate_hz / 2.
std::vector<SecondOrderSection> DesignButterworthLowPass(int order, double cutoff_hz,
                                                         double sample_rate_hz);

/// Causal filtering of each column, the sections' states started at the steady state of the first
/// sample (so a constant signal passes unchanged).
MatrixX FilterForward(const std::vector<SecondOrderSection>& sections,
                      const Eigen::Ref<const MatrixX>& x);

/// Zero-phase filtering of each column: forward, then backward (gain |H|^2, no phase shift), after
/// odd reflection of 3 (2 sections + 1) samples at each end against the start-up transient.
MatrixX FilterZeroPhase(const std::vector<SecondOrderSection>& sections,
                        const Eigen::Ref<const MatrixX>& x);

/// Derivative of each column with respect to the (strictly increasing, possibly irregular) times
/// `t`: the second-order central difference on three neighbours
/// x'_i = (h-^2 x_{i+1} - h+^2 x_{i-1} + (h+^2 - h-^2) x_i) / (h- h+ (h- + h+)),
/// one-sided second-order differences at both ends. Throws motid::Error for fewer than 3 samples
/// or times that do not increase.
MatrixX Differentiate(const Eigen::Ref<const VectorX>& t, const Eigen::Ref<const MatrixX>& x);

/// Linear interpolation of each column onto the uniform grid t0, t0 + 1/rate, ... <= t_end.
/// @param[out] t_out  the new times.
MatrixX ResampleUniform(const Eigen::Ref<const VectorX>& t, const Eigen::Ref<const MatrixX>& x,
                        double rate_hz, VectorX* t_out);

/// Rows 0, factor, 2 factor, ... (no filtering: low-pass first). factor >= 1.
MatrixX Decimate(const Eigen::Ref<const MatrixX>& x, int factor);

/// The rows without the first `begin` and the last `end` rows. Throws motid::Error if nothing
/// would remain.
MatrixX Trim(const Eigen::Ref<const MatrixX>& x, int begin, int end);

}  // namespace motid
