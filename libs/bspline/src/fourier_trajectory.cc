#include "motid/bspline/fourier_trajectory.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/SVD>

#include "motid/core/error.h"

namespace motid {

namespace {

// Spans within this relative distance of a whole number of periods are periodic: the end
// conditions then repeat the start ones up to sin(2 pi k l) rounding. Any other span gets all four
// conditions; their null space from the SVD satisfies them to rounding even when the end rows are
// nearly dependent on the start rows (a span just off whole periods).
constexpr double kPeriodicTolerance = 1e-13;

// The rest conditions on c = [a_1 .. a_L, b_1 .. b_L]: rows qd(t_start), qdd(t_start) and, unless
// the span is a whole number of periods (then they repeat the first two), qd(t_end), qdd(t_end).
// Rows are normalised so that the rank test does not depend on w_f.
MatrixX RestConditions(int L, double w, double span, bool* periodic) {
  const double cycles = w * span / (2.0 * std::numbers::pi);
  const double whole = std::round(cycles);
  *periodic = whole >= 1.0 && std::abs(cycles - whole) <= kPeriodicTolerance * whole;
  MatrixX C = MatrixX::Zero(*periodic ? 2 : 4, 2 * L);
  for (int l = 1; l <= L; ++l) {
    const double lw = l * w;
    C(0, l - 1) = 1.0;
    C(1, L + l - 1) = lw;
    if (!*periodic) {
      const double s = std::sin(lw * span), c = std::cos(lw * span);
      C(2, l - 1) = c;
      C(2, L + l - 1) = s;
      C(3, l - 1) = -lw * s;
      C(3, L + l - 1) = lw * c;
    }
  }
  for (int r = 0; r < C.rows(); ++r) C.row(r).normalize();
  return C;
}

}  // namespace

bool FourierOptions::IsValid(std::string* error) const {
  std::string local;
  std::string* e = error != nullptr ? error : &local;
  if (dof < 1) {
    *e = "dof must be >= 1, got " + std::to_string(dof);
    return false;
  }
  if (num_harmonics < 1) {
    *e = "num_harmonics must be >= 1, got " + std::to_string(num_harmonics);
    return false;
  }
  if (!std::isfinite(base_frequency) || !(base_frequency > 0.0)) {
    *e = "base_frequency must be finite and > 0 rad/s, got " + std::to_string(base_frequency);
    return false;
  }
  if (!std::isfinite(t_start) || !std::isfinite(t_end) || !(t_end > t_start)) {
    *e = "need finite t_start < t_end, got [" + std::to_string(t_start) + ", " +
         std::to_string(t_end) + "] s";
    return false;
  }
  if (!rest_at_ends) return true;
  if (start_position.size() != dof) {
    *e = "start_position has size " + std::to_string(start_position.size()) + ", expected dof " +
         std::to_string(dof);
    return false;
  }
  if (!start_position.allFinite()) {
    *e = "start_position is not finite";
    return false;
  }
  bool periodic = false;
  const MatrixX C = RestConditions(num_harmonics, base_frequency, t_end - t_start, &periodic);
  if (2 * num_harmonics <= C.rows()) {
    *e = std::string("rest at both ends needs num_harmonics >= ") + (periodic ? "2" : "3") +
         (periodic ? " for a span of whole periods" : " for a span that is not whole periods") +
         ", got " + std::to_string(num_harmonics);
    return false;
  }
  return true;
}

namespace {

int ParametersPerJoint(const FourierOptions& o) {
  if (!o.rest_at_ends) return 2 * o.num_harmonics + 1;
  bool periodic = false;
  const MatrixX C =
      RestConditions(o.num_harmonics, o.base_frequency, o.t_end - o.t_start, &periodic);
  return 2 * o.num_harmonics - static_cast<int>(C.rows());
}

// Throws on bad options; the anchor is the rest posture.
MatrixX ValidatedAnchors(const FourierOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw Error("FourierTrajectory: " + error);
  if (!o.rest_at_ends) return MatrixX(o.dof, 0);
  return o.start_position;
}

}  // namespace

FourierTrajectory::FourierTrajectory(const FourierOptions& o)
    : JointTrajectory(o.dof, ParametersPerJoint(o), ParametersPerJoint(o), o.t_start, o.t_end,
                      ValidatedAnchors(o)),
      num_harmonics_(o.num_harmonics),
      base_frequency_(o.base_frequency),
      rest_at_ends_(o.rest_at_ends),
      periodic_span_(false) {
  bool periodic = false;
  const MatrixX C = RestConditions(num_harmonics_, base_frequency_, o.t_end - o.t_start, &periodic);
  periodic_span_ = periodic;
  if (!rest_at_ends_) return;
  Eigen::JacobiSVD<MatrixX> svd(C, Eigen::ComputeFullV);
  null_space_ = svd.matrixV().rightCols(parameters_per_joint());
}

void FourierTrajectory::ComputeSampleWeights(double t, SampleWeights* w) const {
  const double tau = CheckedTime(t) - t_start();
  ResetSampleWeights(w);
  const int L = num_harmonics_;
  if (!rest_at_ends_) {
    w->weights(0, 0) = 1.0;
    for (int l = 1; l <= L; ++l) {
      const double lw = l * base_frequency_;
      const double s = std::sin(lw * tau), c = std::cos(lw * tau);
      w->weights.row(l) << s / lw, c, -lw * s;
      w->weights.row(L + l) << -c / lw, s, lw * c;
    }
    return;
  }
  // q0 = start + sum b_l / (l w_f) folds into the b weights as (1 - cos) / (l w_f).
  w->anchors(0, 0) = 1.0;
  for (int l = 1; l <= L; ++l) {
    const double lw = l * base_frequency_;
    const double s = std::sin(lw * tau), c = std::cos(lw * tau);
    const Eigen::RowVector3d wa(s / lw, c, -lw * s);
    const Eigen::RowVector3d wb((1.0 - c) / lw, s, lw * c);
    for (int m = 0; m < parameters_per_joint(); ++m)
      w->weights.row(m) += null_space_(l - 1, m) * wa + null_space_(L + l - 1, m) * wb;
  }
}

MatrixX FourierTrajectory::Coefficients(const Eigen::Ref<const VectorX>& params) const {
  if (params.size() != num_parameters())
    throw Error("FourierTrajectory::Coefficients: params has size " +
                std::to_string(params.size()) + ", expected " + std::to_string(num_parameters()));
  const int L = num_harmonics_;
  const int npj = parameters_per_joint();
  MatrixX coefficients(dof(), 2 * L + 1);
  for (int j = 0; j < dof(); ++j) {
    if (!rest_at_ends_) {
      coefficients.row(j) = params.segment(j * npj, npj).transpose();
      continue;
    }
    const VectorX ab = null_space_ * params.segment(j * npj, npj);
    double q0 = anchor_values()(j, 0);
    for (int l = 1; l <= L; ++l) q0 += ab[L + l - 1] / (l * base_frequency_);
    coefficients(j, 0) = q0;
    coefficients.row(j).tail(2 * L) = ab.transpose();
  }
  return coefficients;
}

VectorX FourierTrajectory::ParametersFromCoefficients(
    const Eigen::Ref<const MatrixX>& coefficients) const {
  const int L = num_harmonics_;
  if (coefficients.rows() != dof() || coefficients.cols() != 2 * L + 1)
    throw Error("FourierTrajectory::ParametersFromCoefficients: coefficients are " +
                std::to_string(coefficients.rows()) + " x " + std::to_string(coefficients.cols()) +
                ", expected " + std::to_string(dof()) + " x " + std::to_string(2 * L + 1));
  const int npj = parameters_per_joint();
  VectorX params(num_parameters());
  for (int j = 0; j < dof(); ++j) {
    if (rest_at_ends_) {
      params.segment(j * npj, npj) =
          null_space_.transpose() * coefficients.row(j).tail(2 * L).transpose();
    } else {
      params.segment(j * npj, npj) = coefficients.row(j).transpose();
    }
  }
  return params;
}

}  // namespace motid
