#include "motid/ident/base_parameters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/QR>

#include "motid/core/error.h"

namespace motid {

MatrixX BaseParameters::BaseRegressor(const Eigen::Ref<const MatrixX>& Y) const {
  MatrixX out(Y.rows(), rank());
  for (int k = 0; k < rank(); ++k) out.col(k) = Y.col(independent[k]);
  return out;
}

VectorX BaseParameters::ToStandard(const Eigen::Ref<const VectorX>& beta,
                                   const Eigen::Ref<const VectorX>& phi_fixed) const {
  if (beta.size() != rank() || phi_fixed.size() != num_standard())
    throw Error("BaseParameters::ToStandard: expected " + std::to_string(rank()) + " base and " +
                std::to_string(num_standard()) + " standard values");
  VectorX phi = phi_fixed;
  for (int k = 0; k < rank(); ++k) {
    double rest = 0.0;
    for (int d : dependent) rest += K(k, d) * phi_fixed[d];
    phi[independent[k]] = beta[k] - rest;
  }
  return phi;
}

std::vector<int> PreferredPivotOrder(const Model& model, const RegressorOptions& options) {
  // Indices into [m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz].
  constexpr int kWithinLink[kParametersPerLink] = {4, 5, 6, 8, 9, 1, 2, 7, 3, 0};
  std::vector<int> order;
  for (int i = 0; i < model.num_links(); ++i)
    for (int k : kWithinLink) order.push_back(kParametersPerLink * i + k);
  const int n = NumRegressorColumns(model, options);
  for (int c = kParametersPerLink * model.num_links(); c < n; ++c) order.push_back(c);
  return order;
}

namespace {

std::string FormatCoefficient(double c) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", c);
  return buf;
}

}  // namespace

BaseParameters ComputeBaseParameters(const Eigen::Ref<const MatrixX>& W,
                                     const std::vector<std::string>& names,
                                     const std::vector<int>& order_in,
                                     const BaseParameterOptions& options) {
  const int m = static_cast<int>(W.rows());
  const int p = static_cast<int>(W.cols());
  if (static_cast<int>(names.size()) != p)
    throw Error("ComputeBaseParameters: " + std::to_string(names.size()) + " names for " +
                std::to_string(p) + " columns");
  if (!W.allFinite()) throw Error("ComputeBaseParameters: the regressor has non-finite entries");
  std::vector<int> order = order_in;
  if (order.empty()) {
    order.resize(p);
    for (int j = 0; j < p; ++j) order[j] = j;
  }
  {
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int j = 0; j < p; ++j)
      if (static_cast<int>(sorted.size()) != p || sorted[j] != j)
        throw Error("ComputeBaseParameters: the pivot order is not a permutation of the columns");
  }

  const VectorX norm0 = W.colwise().norm().transpose();
  const double max_norm = p > 0 ? norm0.maxCoeff() : 0.0;
  BaseParameters base;
  base.standard_names = names;
  std::vector<bool> is_zero(p, false);
  for (int j = 0; j < p; ++j) is_zero[j] = !(norm0[j] > options.tolerance * max_norm);

  // Householder QR in `order`, a column becoming the next pivot when its part below the pivots
  // so far is not negligible; a rejected column stays dependent, so one pass suffices.
  MatrixX A = W;
  std::vector<int> chosen, rejected;
  VectorX essential;
  double tau = 0.0, beta = 0.0, workspace = 0.0;
  for (std::size_t idx = 0; idx < order.size(); ++idx) {
    const int j = order[idx];
    if (is_zero[j]) continue;
    const int k = static_cast<int>(chosen.size());
    if (k >= m) {
      rejected.push_back(j);
      continue;
    }
    const double residual = A.col(j).tail(m - k).norm();
    if (!(residual > options.tolerance * norm0[j])) {
      rejected.push_back(j);
      continue;
    }
    chosen.push_back(j);
    essential.resize(m - k - 1);
    A.col(j).tail(m - k).makeHouseholder(essential, tau, beta);
    for (std::size_t later = idx + 1; later < order.size(); ++later) {
      const int c = order[later];
      if (is_zero[c]) continue;
      A.col(c).tail(m - k).applyHouseholderOnTheLeft(essential, tau, &workspace);
    }
  }

  base.independent = chosen;
  std::sort(base.independent.begin(), base.independent.end());
  base.dependent = rejected;
  std::sort(base.dependent.begin(), base.dependent.end());
  for (int j = 0; j < p; ++j)
    if (is_zero[j]) base.zero.push_back(j);
  const int r = base.rank();

  // W_dependent = W_independent X, solved on the original columns.
  base.K = MatrixX::Zero(r, p);
  for (int k = 0; k < r; ++k) base.K(k, base.independent[k]) = 1.0;
  if (!base.dependent.empty() && r > 0) {
    MatrixX Wi(m, r), Wd(m, static_cast<int>(base.dependent.size()));
    for (int k = 0; k < r; ++k) Wi.col(k) = W.col(base.independent[k]);
    for (std::size_t d = 0; d < base.dependent.size(); ++d) Wd.col(d) = W.col(base.dependent[d]);
    const Eigen::ColPivHouseholderQR<MatrixX> qr(Wi);
    const MatrixX X = qr.solve(Wd);
    for (std::size_t d = 0; d < base.dependent.size(); ++d)
      for (int k = 0; k < r; ++k) {
        double c = X(k, d);
        if (std::abs(c) < options.zero_coefficient) c = 0.0;
        base.K(k, base.dependent[d]) = c;
      }
  }

  for (int k = 0; k < r; ++k) {
    std::string e = names[base.independent[k]];
    for (int d : base.dependent) {
      const double c = base.K(k, d);
      if (c == 0.0) continue;
      e += c < 0 ? " - " : " + ";
      if (std::abs(std::abs(c) - 1.0) > 1e-9) e += FormatCoefficient(std::abs(c)) + "*";
      e += names[d];
    }
    base.expressions.push_back(e);
  }
  return base;
}

void RandomIdentificationState(const Model& model, std::uint64_t seed, VectorX* q, VectorX* qd,
                               VectorX* qdd) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), unit(-1.0, 1.0), rate(-2.0, 2.0),
      magnitude(0.0, 3.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int nv = model.nv();
  q->resize(nv);
  qd->resize(nv);
  qdd->resize(nv);
  for (int c = 0; c < nv; ++c) {
    (*qd)[c] = rate(rng);
    (*qdd)[c] = rate(rng);
  }
  for (const Link& l : model.links()) {
    switch (TypeOf(l.joint)) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute:
        (*q)[l.idx_v] = angle(rng);
        break;
      case JointType::kCoupled:
        for (int k = 0; k < l.nv; ++k) (*q)[l.idx_v + k] = unit(rng);
        break;
      case JointType::kPrismatic:
        (*q)[l.idx_v] = unit(rng);
        break;
      case JointType::kSpherical:
      case JointType::kFree: {
        const bool free = TypeOf(l.joint) == JointType::kFree;
        if (free)
          for (int k = 0; k < 3; ++k) (*q)[l.idx_v + k] = unit(rng);
        const Vector3 d(normal(rng), normal(rng), normal(rng));
        q->segment<3>(l.idx_v + (free ? 3 : 0)) = d.normalized() * magnitude(rng);
        break;
      }
    }
  }
}

MatrixX StackRandomRegressor(const Model& model, const RegressorOptions& options, int num_samples,
                             std::uint64_t seed, const std::vector<int>& rows) {
  RegressorData data(model, options);
  const int nr = rows.empty() ? model.nv() : static_cast<int>(rows.size());
  MatrixX W(static_cast<Eigen::Index>(num_samples) * nr, data.num_columns());
  VectorX q, qd, qdd;
  for (int s = 0; s < num_samples; ++s) {
    RandomIdentificationState(model, seed * 1000003u + static_cast<std::uint64_t>(s), &q, &qd,
                              &qdd);
    const MatrixX& Y = ComputeRegressor(model, q, qd, qdd, &data);
    if (rows.empty()) {
      W.middleRows(static_cast<Eigen::Index>(s) * nr, nr) = Y;
    } else {
      for (int k = 0; k < nr; ++k) W.row(static_cast<Eigen::Index>(s) * nr + k) = Y.row(rows[k]);
    }
  }
  return W;
}

BaseParameters ComputeBaseParameters(const Model& model, const RegressorOptions& options,
                                     int num_samples, std::uint64_t seed,
                                     const std::vector<int>& rows,
                                     const BaseParameterOptions& base_options) {
  const MatrixX W = StackRandomRegressor(model, options, num_samples, seed, rows);
  return ComputeBaseParameters(W, RegressorColumnNames(model, options),
                               PreferredPivotOrder(model, options), base_options);
}

}  // namespace motid
