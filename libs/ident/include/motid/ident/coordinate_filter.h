// The coordinate processing of OpenSim's inverse-dynamics tool, so that joint moments computed
// by motid from the same inputs agree with OpenSim's: pad, low-pass, fit a quintic spline and
// differentiate it (docs/dynamics.md).
#pragma once

#include <Eigen/Core>

#include "motid/ident/natural_spline.h"
#include "motid/spatial/types.h"

namespace motid {

/// Pads each column with `pad` samples before and after by odd reflection about the end
/// samples (x_{-k} = 2 x_0 - x_k, likewise at the end), which keeps the end values and slopes.
/// Times are padded the same way. 0 <= pad < rows.
/// @throws motid::Error otherwise.
void PadOddReflection(int pad, VectorX* t, MatrixX* x);

/// Third-order Butterworth low-pass by the bilinear transform with pre-warping, run forward and
/// then backward over each column (zero phase, gain |H|^2: 1/2 at `cutoff_hz`). As in OpenSim's
/// Signal::LowpassIIR, each pass starts from the first three samples as they are.
/// @throws motid::Error unless sample_interval > 0, 0 < cutoff_hz < 1 / (2 sample_interval)
/// and the signal has at least 4 rows.
MatrixX LowpassThirdOrderZeroPhase(const Eigen::Ref<const MatrixX>& x, double sample_interval,
                                   double cutoff_hz);

/// Choices for ProcessCoordinates().
struct CoordinateFilterOptions {
  /// [Hz] low-pass cut-off; a negative value disables filtering (OpenSim's convention).
  double cutoff_hz = 6.0;
  int spline_degree = 5;  ///< degree of the interpolating spline (1, 3, 5 or 7)
};

/// q(t) and its first two time derivatives from sampled coordinates, the way OpenSim's ID tool
/// processes its coordinates file: with filtering on, pad by half the number of samples (odd
/// reflection), low-pass (LowpassThirdOrderZeroPhase); then fit the natural interpolating spline
/// through the (padded, filtered) samples. Samples that are not uniformly spaced in time (steps
/// differing by more than 1e-6 relative, such as times rounded to 1 ms) are first resampled
/// linearly at the smallest step, as OpenSim's Storage does before filtering.
/// @throws motid::Error naming the problem (too few samples, non-increasing times, a smallest step
/// below half the mean step,
/// non-finite values, a cut-off at or above the Nyquist frequency).
NaturalSpline ProcessCoordinates(const Eigen::Ref<const VectorX>& t,
                                 const Eigen::Ref<const MatrixX>& q,
                                 const CoordinateFilterOptions& options = {});

}  // namespace motid
