#include "motid/bspline/bspline_trajectory.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "motid/core/error.h"

namespace motid {

namespace {

// Above this degree the power-basis pieces on [0, 1] lose more than ~1e-9 to cancellation.
constexpr int kMaxDegree = 15;
constexpr int kNumEndConditions = 3;  // q, qd, qdd

bool Clamped(BoundaryCondition c) { return c == BoundaryCondition::kClamped; }

int NumStartEliminated(const BSplineOptions& o) { return Clamped(o.start) ? kNumEndConditions : 0; }
int NumEndEliminated(const BSplineOptions& o) { return Clamped(o.end) ? kNumEndConditions : 0; }
int NumFree(const BSplineOptions& o) {
  return o.num_bases - NumStartEliminated(o) - NumEndEliminated(o);
}

bool CheckPosition(const VectorX& position, int dof, const char* name, std::string* error) {
  if (position.size() != dof) {
    *error = std::string(name) + " has size " + std::to_string(position.size()) +
             ", expected dof " + std::to_string(dof);
    return false;
  }
  if (!position.allFinite()) {
    *error = std::string(name) + " is not finite";
    return false;
  }
  return true;
}

// dof x num_anchors: [start_position, end_position] for the clamped ends; throws on bad options.
MatrixX ValidatedAnchors(const BSplineOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw Error("BSplineTrajectory: " + error);
  const int na = (Clamped(o.start) ? 1 : 0) + (Clamped(o.end) ? 1 : 0);
  MatrixX anchors(o.dof, na);
  int k = 0;
  if (Clamped(o.start)) anchors.col(k++) = o.start_position;
  if (Clamped(o.end)) anchors.col(k++) = o.end_position;
  return anchors;
}

// The cardinal B-spline of degree p, supported on [0, p + 1]: row j holds piece j (x in
// [j, j + 1]) as coefficients of u = x - j, lowest power first. Built with the uniform recurrence
// N_d(x) = (x N_{d-1}(x) + (d + 1 - x) N_{d-1}(x - 1)) / d, which only adds positive multiples.
using Real = long double;
using RealMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

RealMatrix CardinalPieces(int p) {
  RealMatrix pieces = RealMatrix::Ones(1, 1);
  for (int d = 1; d <= p; ++d) {
    RealMatrix next = RealMatrix::Zero(d + 1, d + 1);
    for (int j = 0; j <= d; ++j) {
      for (int c = 0; c < d; ++c) {
        if (j < d) {  // x N_{d-1}(x) with x = j + u, piece j of N_{d-1}
          const Real a = pieces(j, c) / d;
          next(j, c) += j * a;
          next(j, c + 1) += a;
        }
        if (j >= 1) {  // (d + 1 - x) N_{d-1}(x - 1), piece j - 1 of N_{d-1}
          const Real b = pieces(j - 1, c) / d;
          next(j, c) += (d + 1 - j) * b;
          next(j, c + 1) -= b;
        }
      }
    }
    pieces = next;
  }
  return pieces;
}

template <typename Row>
Real Horner(const Row& coefficients, Real u) {
  Real v = 0.0;
  for (Eigen::Index c = coefficients.size() - 1; c >= 0; --c) v = v * u + coefficients[c];
  return v;
}

}  // namespace

bool BSplineOptions::IsValid(std::string* error) const {
  std::string local;
  std::string* e = error != nullptr ? error : &local;
  if (dof < 1) {
    *e = "dof must be >= 1, got " + std::to_string(dof);
    return false;
  }
  if (degree < 1 || degree > kMaxDegree) {
    *e = "degree must be in [1, " + std::to_string(kMaxDegree) + "], got " + std::to_string(degree);
    return false;
  }
  if (!std::isfinite(spacing) || !(spacing > 0.0)) {
    *e = "spacing must be finite and > 0 s, got " + std::to_string(spacing);
    return false;
  }
  if (!std::isfinite(t_start)) {
    *e = "t_start must be finite";
    return false;
  }
  if (num_bases < degree + 1) {
    *e = "num_bases must be >= degree + 1 = " + std::to_string(degree + 1) + ", got " +
         std::to_string(num_bases);
    return false;
  }
  if (!std::isfinite(t_start + (num_bases - degree) * spacing)) {
    *e = "the time span is not finite";
    return false;
  }
  const bool clamp_start = Clamped(start), clamp_end = Clamped(end);
  if ((clamp_start || clamp_end) && degree < 3) {
    *e = "clamped boundary conditions need degree >= 3 (zero acceleration needs a continuous qdd), "
         "got degree " +
         std::to_string(degree);
    return false;
  }
  if (clamp_start && clamp_end) {
    const int needed = std::max(degree + 3, 7);
    if (num_bases < needed) {
      *e = "clamped boundary conditions at both ends need num_bases >= max(degree + 3, 7) = " +
           std::to_string(needed) + ", got " + std::to_string(num_bases);
      return false;
    }
  }
  if (clamp_start && !CheckPosition(start_position, dof, "start_position", e)) return false;
  if (clamp_end && !CheckPosition(end_position, dof, "end_position", e)) return false;
  return true;
}

int BSplineNumBases(int degree, double t_start, double t_end, double spacing) {
  if (degree < 1)
    throw Error("BSplineNumBases: degree must be >= 1, got " + std::to_string(degree));
  if (!std::isfinite(t_start) || !std::isfinite(t_end) || !(t_end > t_start))
    throw Error("BSplineNumBases: need finite t_start < t_end, got [" + std::to_string(t_start) +
                ", " + std::to_string(t_end) + "] s");
  if (!std::isfinite(spacing) || !(spacing > 0.0))
    throw Error("BSplineNumBases: spacing must be finite and > 0 s, got " +
                std::to_string(spacing));
  const double spans = (t_end - t_start) / spacing;
  const double rounded = std::round(spans);
  if (rounded < 1.0 || std::abs(spans - rounded) > 1e-9 * rounded)
    throw Error("BSplineNumBases: the span " + std::to_string(t_end - t_start) +
                " s is not a whole number of spacings " + std::to_string(spacing) + " s");
  return static_cast<int>(rounded) + degree;
}

BSplineTrajectory::BSplineTrajectory(const BSplineOptions& o)
    : JointTrajectory(o.dof, NumFree(o), std::min(o.degree + 1, NumFree(o)), o.t_start,
                      o.t_start + (o.num_bases - o.degree) * o.spacing, ValidatedAnchors(o)),
      degree_(o.degree),
      num_bases_(o.num_bases),
      spacing_(o.spacing),
      start_(o.start),
      end_(o.end),
      num_start_eliminated_(NumStartEliminated(o)),
      num_spans_(o.num_bases - o.degree) {
  const int p = degree_;
  const Real h = spacing_;
  const RealMatrix cardinal = CardinalPieces(p);
  piece_.resize(p + 1, p + 1);
  piece_d1_.setZero(p + 1, p + 1);
  piece_d2_.setZero(p + 1, p + 1);
  for (int r = 0; r <= p; ++r) {
    // Basis s + r is in its piece p - r on span s.
    piece_.row(r) = cardinal.row(p - r);
    for (int c = 0; c + 1 <= p; ++c) piece_d1_(r, c) = (c + 1) * piece_(r, c + 1) / h;
    for (int c = 0; c + 2 <= p; ++c)
      piece_d2_(r, c) = (c + 2) * (c + 1) * piece_(r, c + 2) / (h * h);
  }

  const int npj = parameters_per_joint();
  const int e1 = NumEndEliminated(o);
  elim_params_.setZero(num_start_eliminated_ + e1, npj);
  elim_anchors_.setZero(num_start_eliminated_ + e1, num_anchors());
  if (num_start_eliminated_ + e1 == 0) return;

  // Rows d = 0, 1, 2 of the window's raw weights, as derivatives in u (the constraints are
  // homogeneous in qd and qdd, so the time scale h drops out).
  auto derivatives_at = [&](double u) {
    Eigen::Matrix<Real, 3, Eigen::Dynamic> W(3, p + 1);
    for (int r = 0; r <= p; ++r) {
      for (int d = 0; d < 3; ++d) {
        Real v = 0.0;
        for (int c = p; c >= d; --c) {
          Real falling = 1.0;  // c! / (c - d)!
          for (int f = 0; f < d; ++f) falling *= c - f;
          v = v * u + falling * piece_(r, c);
        }
        W(d, r) = v;
      }
    }
    return W;
  };
  int anchor = 0;
  if (Clamped(start_)) {
    // Span 0 at u = 0: raw points 0 .. p - 1 are non-zero. Solve for c_0, c_1, c_2 given
    // c_3 .. c_{p-1} (free indices 0 .. p - 4) and [q, qd, qdd] = [start, 0, 0].
    const Eigen::Matrix<Real, 3, Eigen::Dynamic> W = derivatives_at(0.0);
    const Eigen::Matrix<Real, 3, 3> Einv = W.leftCols<3>().inverse();
    elim_params_.block(0, 0, 3, p - 3) = -Einv * W.middleCols(3, p - 3);
    elim_anchors_.block(0, anchor, 3, 1) = Einv.col(0);
    ++anchor;
  }
  if (Clamped(end_)) {
    // Last span at u = 1: raw points n - p .. n - 1 (window positions 1 .. p) are non-zero. Solve
    // for the last three given c_{n-p} .. c_{n-4}.
    const Eigen::Matrix<Real, 3, Eigen::Dynamic> W = derivatives_at(1.0);
    const Eigen::Matrix<Real, 3, 3> Einv = W.rightCols<3>().inverse();
    const int row = num_start_eliminated_;
    const int first_free = num_bases_ - p - num_start_eliminated_;
    elim_params_.block(row, first_free, 3, p - 3) = -Einv * W.middleCols(1, p - 3);
    elim_anchors_.block(row, anchor, 3, 1) = Einv.col(0);
  }
}

double BSplineTrajectory::knot(int k) const { return t_start() + (k - degree_) * spacing_; }

double BSplineTrajectory::basis_center(int i) const {
  return t_start() + (i - degree_ + 0.5 * (degree_ + 1)) * spacing_;
}

int BSplineTrajectory::EliminatedRow(int i) const {
  if (i < num_start_eliminated_) return i;
  if (Clamped(end_) && i >= num_bases_ - kNumEndConditions)
    return num_start_eliminated_ + i - (num_bases_ - kNumEndConditions);
  return -1;
}

void BSplineTrajectory::ComputeSampleWeights(double t, SampleWeights* w) const {
  const double tc = CheckedTime(t);
  ResetSampleWeights(w);
  const int p = degree_;
  const int width = support_width();
  const int npj = parameters_per_joint();
  // Span s and local coordinate u in [0, 1]; t_end is u = 1 of the last span exactly.
  int s = num_spans_ - 1;
  Real u = 1.0;
  if (tc < t_end()) {
    const double x = (tc - t_start()) / spacing_;
    s = std::clamp(static_cast<int>(std::floor(x)), 0, num_spans_ - 1);
    u = std::clamp(static_cast<Real>(x - s), Real(0), Real(1));
  }
  const int first = std::clamp(s - num_start_eliminated_, 0, npj - width);
  const int na = num_anchors();
  w->first = first;
  // Accumulate in extended precision, round once.
  constexpr int kStackWidth = kMaxDegree + 1;  // >= support_width()
  Real weights[kStackWidth][3] = {};
  Real anchors[2][3] = {};
  for (int r = 0; r <= p; ++r) {
    const int i = s + r;
    const Real b[3] = {Horner(piece_.row(r), u), Horner(piece_d1_.row(r), u),
                       Horner(piece_d2_.row(r), u)};
    const int row = EliminatedRow(i);
    if (row < 0) {
      const int m = i - num_start_eliminated_ - first;
      assert(m >= 0 && m < width);
      for (int d = 0; d < 3; ++d) weights[m][d] += b[d];
      continue;
    }
    for (int m = 0; m < width; ++m) {
      const Real e = elim_params_(row, first + m);
      for (int d = 0; d < 3; ++d) weights[m][d] += e * b[d];
    }
    for (int k = 0; k < na; ++k) {
      const Real e = elim_anchors_(row, k);
      for (int d = 0; d < 3; ++d) anchors[k][d] += e * b[d];
    }
  }
  for (int m = 0; m < width; ++m)
    for (int d = 0; d < 3; ++d) w->weights(m, d) = static_cast<double>(weights[m][d]);
  for (int k = 0; k < na; ++k)
    for (int d = 0; d < 3; ++d) w->anchors(k, d) = static_cast<double>(anchors[k][d]);
}

MatrixX BSplineTrajectory::Coefficients(const Eigen::Ref<const VectorX>& params) const {
  const int npj = parameters_per_joint();
  if (params.size() != num_parameters())
    throw Error("BSplineTrajectory::Coefficients: params has size " +
                std::to_string(params.size()) + ", expected " + std::to_string(num_parameters()));
  MatrixX c(dof(), num_bases_);
  for (int j = 0; j < dof(); ++j) {
    for (int i = 0; i < num_bases_; ++i) {
      const int row = EliminatedRow(i);
      if (row < 0) {
        c(j, i) = params[j * npj + i - num_start_eliminated_];
      } else {
        Real v = 0.0;
        for (int m = 0; m < npj; ++m) v += elim_params_(row, m) * params[j * npj + m];
        for (int k = 0; k < num_anchors(); ++k) v += elim_anchors_(row, k) * anchor_values()(j, k);
        c(j, i) = static_cast<double>(v);
      }
    }
  }
  return c;
}

VectorX BSplineTrajectory::ParametersFromCoefficients(
    const Eigen::Ref<const MatrixX>& coefficients) const {
  if (coefficients.rows() != dof() || coefficients.cols() != num_bases_)
    throw Error("BSplineTrajectory::ParametersFromCoefficients: coefficients are " +
                std::to_string(coefficients.rows()) + " x " + std::to_string(coefficients.cols()) +
                ", expected " + std::to_string(dof()) + " x " + std::to_string(num_bases_));
  const int npj = parameters_per_joint();
  VectorX params(num_parameters());
  for (int j = 0; j < dof(); ++j)
    params.segment(j * npj, npj) =
        coefficients.row(j).segment(num_start_eliminated_, npj).transpose();
  return params;
}

}  // namespace motid
