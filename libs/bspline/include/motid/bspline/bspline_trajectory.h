// Uniform B-spline joint trajectories of any degree with clamped (rest at a given position) or
// free ends, and their sparse derivative with respect to the control points (paper Eq. 2).
#pragma once

#include <string>

#include <Eigen/Core>

#include "motid/bspline/joint_trajectory.h"
#include "motid/spatial/types.h"

namespace motid {

/// What a trajectory end imposes.
enum class BoundaryCondition {
  kFree,     ///< nothing
  kClamped,  ///< q = the given position, qd = 0, qdd = 0
};

/// A uniform B-spline q_j(t) = sum_i c_ji B_i(t), i = 0 .. n-1, of degree p with knot spacing h.
///
/// Knots and span: knots are tau_k = t_start + (k - p) h, k = 0 .. n + p; B_i is supported on
/// [tau_i, tau_{i+p+1}] and centred at t_start + (i - p + (p + 1) / 2) h. The trajectory is
/// defined on the full-support interval [tau_p, tau_n] = [t_start, t_start + (n - p) h], where the
/// bases sum to one; p knots lie before t_start and p after t_end.
///
/// The paper's example (24 bases, 0.1 s apart, a 2 s motion, Sec. V) is the quartic case:
/// p = 4, n = 24, h = 0.1 s gives 20 spans covering [0, 2] s exactly, knots from -0.4 s to 2.4 s
/// and basis centres from -0.15 s to 2.15 s, 0.1 s apart and symmetric about 1 s. These are the
/// defaults of BSplineOptions. Other degrees need n = 20 + p bases for the same interval
/// (BSplineNumBases()); 24 cubic bases would cover 2.1 s.
struct BSplineOptions {
  int dof = 1;           ///< number of joint coordinates
  int degree = 4;        ///< p in [1, 15]; p >= 3 when an end is clamped (continuous qdd)
  int num_bases = 24;    ///< n >= p + 1 (see IsValid for clamped ends)
  double spacing = 0.1;  ///< knot spacing h [s] > 0
  double t_start = 0.0;  ///< [s]
  BoundaryCondition start = BoundaryCondition::kFree;
  BoundaryCondition end = BoundaryCondition::kFree;
  VectorX start_position;  ///< dof, [rad or m]; required when start is kClamped
  VectorX end_position;    ///< dof, [rad or m]; required when end is kClamped

  /// True if the options describe a valid spline; otherwise false with the reason in *error.
  /// Clamped ends need p >= 3 and at least one free control point per joint; with both ends
  /// clamped, n >= max(p + 3, 7) so that the two ends' conditions do not share eliminated points.
  bool IsValid(std::string* error) const;
};

/// Number of bases n = (t_end - t_start) / spacing + degree that makes a degree-`degree` spline
/// cover [t_start, t_end] exactly (24 for 4, 0, 2, 0.1). Throws motid::Error unless the interval
/// is a whole number (within 1e-9) of spacings and the arguments are finite and positive.
int BSplineNumBases(int degree, double t_start, double t_end, double spacing);

/// Parameters: joint-major; joint j's block holds its free control points in order,
///   params[j * npj + m] = c_{j, m + e0},  npj = n - e0 - e1,
/// where e0 = 3 if the start is clamped (c_j0, c_j1, c_j2 are eliminated) and 0 otherwise, and
/// e1 = 3 if the end is clamped (the last three are eliminated) and 0 otherwise. The eliminated
/// control points are the affine functions of the free ones and of the end positions that make the
/// clamped conditions hold exactly (see Coefficients()). The anchors are [start_position,
/// end_position], for the clamped ends only.
///
/// Per time instant at most p + 1 parameters of each joint are non-zero (support_width()).
class BSplineTrajectory final : public JointTrajectory {
 public:
  /// Throws motid::Error with the reason if !options.IsValid().
  explicit BSplineTrajectory(const BSplineOptions& options);

  int degree() const { return degree_; }
  int num_bases() const { return num_bases_; }
  double spacing() const { return spacing_; }
  BoundaryCondition start_condition() const { return start_; }
  BoundaryCondition end_condition() const { return end_; }
  /// Knot tau_k [s], k = 0 .. n + p.
  double knot(int k) const;
  /// Centre of basis i [s], i = 0 .. n - 1.
  double basis_center(int i) const;

  void ComputeSampleWeights(double t, SampleWeights* w) const override;

  /// All control points, dof x n (row j: c_j0 .. c_j,n-1), eliminated ones included.
  MatrixX Coefficients(const Eigen::Ref<const VectorX>& params) const;
  /// The parameters holding the free control points of `coefficients` (dof x n); the eliminated
  /// ones are ignored, so this inverts Coefficients() for control points meeting the conditions.
  VectorX ParametersFromCoefficients(const Eigen::Ref<const MatrixX>& coefficients) const;

 private:
  // The tables are kept in extended precision so that the eliminated points cancel the free ones
  // at the clamped ends to double rounding (qd, qdd there are sums of terms of size 1/h, 1/h^2).
  using Real = long double;
  using RealMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
  using RowMajorMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// Row of the elimination tables for raw control point i, or -1 if i is free.
  int EliminatedRow(int i) const;

  int degree_;
  int num_bases_;
  double spacing_;
  BoundaryCondition start_;
  BoundaryCondition end_;
  int num_start_eliminated_;  // e0
  int num_spans_;
  // Polynomial pieces in the local coordinate u in [0, 1] of a span: row r is the weight of basis
  // s + r on span s, columns the coefficients of u^0 .. u^p; then its first and second
  // derivatives in time (divided by h and h^2).
  RowMajorMatrix piece_, piece_d1_, piece_d2_;
  // Eliminated control points: c_ji = elim_params_.row(row) . a_j + elim_anchors_.row(row) . P_j.
  RealMatrix elim_params_;   // (e0 + e1) x npj
  RealMatrix elim_anchors_;  // (e0 + e1) x num_anchors
};

}  // namespace motid
