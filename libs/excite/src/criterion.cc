#include "motid/excite/criterion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/SVD>

#include "motid/cmtm/data.h"
#include "motid/cmtm/jacobians.h"
#include "motid/core/error.h"

namespace motid {
namespace {

// tau(x; phi) is linear in phi, so for any split phi = sum_m sign_m phi_m it is
// sum_m sign_m tau(x; phi_m). ModelBuilder accepts a massless body with any first moment and
// inertia, and a point mass of positive mass, so the split into the massless part and the
// positive and negative point masses gives models for any phi.
struct SignedModel {
  double sign;
  Model model;
};

std::vector<SignedModel> LinearParts(const Model& model, const VectorX& phi) {
  const int n = model.num_links();
  VectorX massless = phi, positive = VectorX::Zero(phi.size()),
          negative = VectorX::Zero(phi.size());
  bool any_massless = false, any_positive = false, any_negative = false;
  for (int i = 0; i < n; ++i) {
    const double m = phi[kParametersPerLink * i];
    massless[kParametersPerLink * i] = 0.0;
    any_massless =
        any_massless ||
        massless.segment<kParametersPerLink - 1>(kParametersPerLink * i + 1).cwiseAbs().maxCoeff() >
            0.0;
    if (m > 0.0) {
      positive[kParametersPerLink * i] = m;
      any_positive = true;
    } else if (m < 0.0) {
      negative[kParametersPerLink * i] = -m;
      any_negative = true;
    }
  }
  std::vector<SignedModel> parts;
  if (any_massless) parts.push_back({1.0, ModelWithParameters(model, massless)});
  if (any_positive) parts.push_back({1.0, ModelWithParameters(model, positive)});
  if (any_negative) parts.push_back({-1.0, ModelWithParameters(model, negative)});
  return parts;
}

}  // namespace

std::string CriterionName(ExcitationCriterion criterion) {
  switch (criterion) {
    case ExcitationCriterion::kConditionNumber:
      return "condition_number";
    case ExcitationCriterion::kLogDeterminant:
      return "log_determinant";
    case ExcitationCriterion::kCombined:
      return "combined";
  }
  return "";
}

bool ParseCriterion(const std::string& name, ExcitationCriterion* criterion) {
  for (ExcitationCriterion c :
       {ExcitationCriterion::kConditionNumber, ExcitationCriterion::kLogDeterminant,
        ExcitationCriterion::kCombined}) {
    if (CriterionName(c) == name) {
      *criterion = c;
      return true;
    }
  }
  return false;
}

bool CriterionOptions::IsValid(std::string* error) const {
  if (!(combined_weight >= 0.0) || !std::isfinite(combined_weight)) {
    if (error) *error = "combined_weight must be finite and >= 0";
    return false;
  }
  return true;
}

RegressorCriterion::RegressorCriterion(const Model& model,
                                       std::shared_ptr<const JointTrajectory> trajectory,
                                       const VectorX& times, const RegressorOptions& regressor,
                                       std::vector<int> base_columns,
                                       const CriterionOptions& options)
    : model_(model),
      trajectory_(std::move(trajectory)),
      grid_(*trajectory_, times),
      regressor_(regressor),
      base_columns_(std::move(base_columns)),
      options_(options),
      num_inertial_(kParametersPerLink * model.num_links()),
      joint_terms_(JointTerms(model, regressor)) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("excitation criterion: " + why);
  if (!regressor.IsValid(&why)) throw Error("excitation criterion: " + why);
  if (trajectory_->dof() != model.nv())
    throw Error("excitation criterion: the trajectory has " + std::to_string(trajectory_->dof()) +
                " joints, the model " + std::to_string(model.nv()) + " coordinates");
  const int p = NumRegressorColumns(model, regressor);
  if (base_columns_.empty()) throw Error("excitation criterion: no base columns");
  for (int c : base_columns_)
    if (c < 0 || c >= p)
      throw Error("excitation criterion: base column " + std::to_string(c) + " outside [0, " +
                  std::to_string(p) + ")");
  if (grid_.num_samples() * model.nv() < static_cast<int>(base_columns_.size()))
    throw Error("excitation criterion: " + std::to_string(grid_.num_samples()) +
                " samples give fewer rows than the " + std::to_string(base_columns_.size()) +
                " base parameters");
}

MatrixX RegressorCriterion::StackedBaseRegressor(const VectorX& params) const {
  const int nv = model_.nv();
  const int n = grid_.num_samples();
  const int r = static_cast<int>(base_columns_.size());
  MatrixX q, qd, qdd;
  grid_.Evaluate(params, &q, &qd, &qdd);
  RegressorData rd(model_, regressor_);
  MatrixX W(n * nv, r);
  for (int k = 0; k < n; ++k) {
    const MatrixX& Y = ComputeRegressor(model_, q.row(k).transpose(), qd.row(k).transpose(),
                                        qdd.row(k).transpose(), &rd);
    for (int c = 0; c < r; ++c) W.block(k * nv, c, nv, 1) = Y.col(base_columns_[c]);
  }
  return W;
}

double RegressorCriterion::Evaluate(const VectorX& params, VectorX* gradient,
                                    CriterionValue* value) const {
  const MatrixX W = StackedBaseRegressor(params);
  const int r = static_cast<int>(W.cols());
  const int nv = model_.nv();
  Eigen::BDCSVD<MatrixX> svd(W, gradient ? Eigen::ComputeThinU | Eigen::ComputeThinV : 0);
  const VectorX& s = svd.singularValues();  // decreasing
  const double s1 = s[0], sr = s[r - 1];
  if (gradient) gradient->setZero(num_parameters());
  CriterionValue v;
  v.sigma_max = s1;
  v.sigma_min = sr;
  v.condition_number = sr > 0.0 ? s1 / sr : std::numeric_limits<double>::infinity();
  v.log_determinant = 0.0;
  for (int i = 0; i < r; ++i) v.log_determinant += 2.0 * std::log(s[i]);
  // df/ds_i of the criterion.
  VectorX df_ds = VectorX::Zero(r);
  switch (options_.criterion) {
    case ExcitationCriterion::kConditionNumber:
      v.value = v.condition_number;
      df_ds[0] += 1.0 / sr;
      df_ds[r - 1] += -s1 / (sr * sr);
      break;
    case ExcitationCriterion::kLogDeterminant:
      v.value = -v.log_determinant;
      for (int i = 0; i < r; ++i) df_ds[i] = -2.0 / s[i];
      break;
    case ExcitationCriterion::kCombined:
      v.value = v.condition_number + options_.combined_weight / sr;
      df_ds[0] += 1.0 / sr;
      df_ds[r - 1] += -(s1 + options_.combined_weight) / (sr * sr);
      break;
  }
  if (value) *value = v;
  if (!(sr > 0.0) || !std::isfinite(v.value)) {
    return std::numeric_limits<double>::infinity();
  }
  if (!gradient) return v.value;

  // Per singular triple with a non-zero weight: the models of phi = E v_i and the joint-term
  // coefficients of v_i.
  struct Triple {
    double weight;
    int index;
    std::vector<SignedModel> parts;
    std::vector<Data> data;
    VectorX joint_coefficients;  // per joint term (zero for those not in the base)
  };
  std::vector<Triple> triples;
  for (int i = 0; i < r; ++i) {
    if (df_ds[i] == 0.0) continue;
    Triple t{df_ds[i], i, {}, {}, VectorX::Zero(static_cast<int>(joint_terms_.size()))};
    VectorX phi = VectorX::Zero(num_inertial_);
    for (int c = 0; c < r; ++c) {
      const int col = base_columns_[c];
      if (col < num_inertial_)
        phi[col] = svd.matrixV()(c, i);
      else
        t.joint_coefficients[col - num_inertial_] = svd.matrixV()(c, i);
    }
    t.parts = LinearParts(model_, phi);
    for (const SignedModel& part : t.parts) t.data.emplace_back(part.model);
    triples.push_back(std::move(t));
  }

  MatrixX q, qd, qdd;
  grid_.Evaluate(params, &q, &qd, &qdd);
  VectorX g(nv), out(3 * nv), dq(nv), dqd(nv), dqdd(nv);
  const double eps = regressor_.coulomb_velocity;
  for (int k = 0; k < grid_.num_samples(); ++k) {
    dq.setZero();
    dqd.setZero();
    dqdd.setZero();
    for (Triple& t : triples) {
      const auto u = svd.matrixU().col(t.index).segment(k * nv, nv);
      for (std::size_t m = 0; m < t.parts.size(); ++m) {
        const Model& pm = t.parts[m].model;
        g = (t.weight * t.parts[m].sign) * u;
        ComputeJacobianTerms(pm, q.row(k).transpose(), qd.row(k).transpose(),
                             qdd.row(k).transpose(), JacobianTermsKind::kDynamics, &t.data[m]);
        GetTorqueJacobianTransposeProduct(pm, &t.data[m], g, JacobianVariables::kCoordinates, out);
        dq += out.head(nv);
        dqd += out.segment(nv, nv);
        dqdd += out.tail(nv);
      }
      for (std::size_t jt = 0; jt < joint_terms_.size(); ++jt) {
        const double coefficient = t.joint_coefficients[static_cast<int>(jt)];
        if (coefficient == 0.0) continue;
        const int j = joint_terms_[jt].coordinate;
        const double gj = t.weight * u[j] * coefficient;
        switch (joint_terms_[jt].kind) {
          case JointTermKind::kViscous:
            dqd[j] += gj;
            break;
          case JointTermKind::kCoulomb: {
            const double th = std::tanh(qd(k, j) / eps);
            dqd[j] += gj * (1.0 - th * th) / eps;
            break;
          }
          case JointTermKind::kOffset:
            break;
          case JointTermKind::kRotorInertia:
            dqdd[j] += gj;
            break;
        }
      }
    }
    grid_.AccumulateSampleGradient(k, dq, dqd, dqdd, gradient);
  }
  return v.value;
}

}  // namespace motid
