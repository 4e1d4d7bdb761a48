#include "motid/ident/regressor.h"

#include <cmath>

#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/spatial/skew.h"

namespace motid {

namespace {

constexpr const char* kInertialNames[kParametersPerLink] = {"m",   "mcx", "mcy", "mcz", "Ixx",
                                                            "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};

bool IsOneDof(JointType t) { return t == JointType::kRevolute || t == JointType::kPrismatic; }

// L(x) with Io x = L(x) [Ixx, Ixy, Ixz, Iyy, Iyz, Izz].
Eigen::Matrix<double, 3, 6> InertiaProductMap(const Vector3& x) {
  Eigen::Matrix<double, 3, 6> L;
  L << x.x(), x.y(), x.z(), 0.0, 0.0, 0.0,  //
      0.0, x.x(), 0.0, x.y(), x.z(), 0.0,   //
      0.0, 0.0, x.x(), 0.0, x.y(), x.z();
  return L;
}

}  // namespace

bool RegressorOptions::IsValid(std::string* why) const {
  if (!(coulomb_velocity > 0.0) || !std::isfinite(coulomb_velocity)) {
    if (why) *why = "coulomb_velocity must be positive and finite";
    return false;
  }
  return true;
}

std::vector<JointTerm> JointTerms(const Model& model, const RegressorOptions& options) {
  std::vector<JointTerm> terms;
  for (int i = 0; i < model.num_links(); ++i) {
    if (!IsOneDof(model.joint_type(i))) continue;
    const int c = model.link(i).idx_v;
    if (options.viscous_friction) terms.push_back({JointTermKind::kViscous, c});
    if (options.coulomb_friction) terms.push_back({JointTermKind::kCoulomb, c});
    if (options.friction_offset) terms.push_back({JointTermKind::kOffset, c});
    if (options.rotor_inertia) terms.push_back({JointTermKind::kRotorInertia, c});
  }
  return terms;
}

int NumRegressorColumns(const Model& model, const RegressorOptions& options) {
  return kParametersPerLink * model.num_links() +
         static_cast<int>(JointTerms(model, options).size());
}

std::vector<std::string> RegressorColumnNames(const Model& model, const RegressorOptions& options) {
  std::vector<std::string> names;
  for (const Link& l : model.links())
    for (const char* p : kInertialNames) names.push_back(l.name + "." + p);
  for (const JointTerm& t : JointTerms(model, options)) {
    const std::string& joint = model.link(model.link_of_coordinate(t.coordinate)).joint_name;
    switch (t.kind) {
      case JointTermKind::kViscous:
        names.push_back(joint + ".fv");
        break;
      case JointTermKind::kCoulomb:
        names.push_back(joint + ".fc");
        break;
      case JointTermKind::kOffset:
        names.push_back(joint + ".fo");
        break;
      case JointTermKind::kRotorInertia:
        names.push_back(joint + ".Ia");
        break;
    }
  }
  return names;
}

Eigen::Matrix<double, 10, 1> InertiaToParameters(const SpatialInertia& inertia) {
  Eigen::Matrix<double, 10, 1> phi;
  const Matrix3& I = inertia.inertia_origin();
  phi << inertia.mass(), inertia.first_moment(), I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2),
      I(2, 2);
  return phi;
}

SpatialInertia ParametersToInertia(const Eigen::Ref<const Eigen::Matrix<double, 10, 1>>& phi) {
  Matrix3 I;
  I << phi[4], phi[5], phi[6],  //
      phi[5], phi[7], phi[8],   //
      phi[6], phi[8], phi[9];
  return SpatialInertia::FromStandard(phi[0], phi.segment<3>(1), I);
}

VectorX StandardParameters(const Model& model, const RegressorOptions& options,
                           const VectorX& joint_terms) {
  const int n_inertial = kParametersPerLink * model.num_links();
  const int n = NumRegressorColumns(model, options);
  if (joint_terms.size() != 0 && joint_terms.size() != n - n_inertial)
    throw Error("StandardParameters: expected " + std::to_string(n - n_inertial) +
                " joint-term values, got " + std::to_string(joint_terms.size()));
  VectorX phi = VectorX::Zero(n);
  for (int i = 0; i < model.num_links(); ++i)
    phi.segment<10>(kParametersPerLink * i) = InertiaToParameters(model.link(i).inertia);
  if (joint_terms.size() != 0) phi.tail(n - n_inertial) = joint_terms;
  return phi;
}

Model ModelWithParameters(const Model& model, const Eigen::Ref<const VectorX>& phi) {
  if (phi.size() < kParametersPerLink * model.num_links())
    throw Error("ModelWithParameters: expected at least " +
                std::to_string(kParametersPerLink * model.num_links()) + " parameters, got " +
                std::to_string(phi.size()));
  ModelBuilder builder(model.name());
  builder.SetGravity(model.gravity());
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& l = model.link(i);
    const Eigen::Matrix<double, 10, 1> p = phi.segment<10>(kParametersPerLink * i);
    builder.AddLink(l.name, l.parent, l.joint, l.placement, ParametersToInertia(p), l.joint_name);
    builder.SetLimits(i, l.limits);
    builder.SetCoordinateNames(i, l.coordinate_names);
  }
  return builder.Finalize();
}

RegressorData::RegressorData(const Model& model, const RegressorOptions& options)
    : kinematics(model),
      a(model.num_links(), Vector6::Zero()),
      link_block(model.num_links(), Eigen::Matrix<double, 6, 10>::Zero()),
      joint_axis_world(model.num_links(), Vector6::Zero()),
      joint_terms(JointTerms(model, options)),
      Y(MatrixX::Zero(model.nv(), NumRegressorColumns(model, options))),
      options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("RegressorOptions: " + why);
}

const MatrixX& ComputeRegressor(const Model& model, const Eigen::Ref<const VectorX>& q,
                                const Eigen::Ref<const VectorX>& qd,
                                const Eigen::Ref<const VectorX>& qdd, RegressorData* data) {
  assert(q.size() == model.nv() && qd.size() == model.nv() && qdd.size() == model.nv());
  const int n = model.num_links();
  Data& kin = data->kinematics;
  ComputeForwardKinematics(model, q, qd, qdd, &kin);
  // Only the entries of links and their ancestors are written below; the others keep the zeros
  // of the construction.
  MatrixX& Y = data->Y;
  for (int i = 0; i < n; ++i) {
    // Gravity as the base acceleration [-g; 0] reaches link i as [R_i^T (-g); 0] (Eq. 48 is
    // linear in the base acceleration, which only the A^-1 terms carry).
    Vector6& a = data->a[i];
    a = kin.vdot[i];
    const Matrix3& R = kin.pose[i].R;
    const Vector3& p = kin.pose[i].p;
    a.head<3>() -= R.transpose() * model.gravity();
    const Vector3 w = kin.v[i].tail<3>();
    const Vector3 vl = kin.v[i].head<3>();
    const Vector3 aw = a.tail<3>();
    // Linear acceleration of the link origin (with gravity), al + w x vl.
    const Vector3 ao = a.head<3>() + w.cross(vl);
    const Matrix3 wx = Skew(w);
    // f = M a - [v.]^T M v (Eq. 13) split by parameter, in the link frame:
    //   m:  [ao; 0]
    //   h:  [([aw x] + [w x]^2) h; -[ao x] h]
    //   Io: [0; (L(aw) + [w x] L(w)) (Ixx..Izz)]
    // and mapped to the world by A_i^-T (force R f, moment R n + p x R f), so that every
    // ancestor joint reads its torque from the same block (Eq. 38 without the frame-by-frame
    // transforms).
    Eigen::Matrix<double, 6, 10>& B = data->link_block[i];
    const Vector3 f_m = R * ao;
    B.col(0).head<3>() = f_m;
    B.col(0).tail<3>() = p.cross(f_m);
    const Matrix3 F_h = R * (Skew(aw) + wx * wx);
    B.block<3, 3>(0, 1) = F_h;
    B.block<3, 3>(3, 1) = -R * Skew(ao) + Skew(p) * F_h;
    B.block<3, 6>(0, 4).setZero();
    B.block<3, 6>(3, 4).noalias() = R * (InertiaProductMap(aw) + wx * InertiaProductMap(w));
    // The world motion axis of a 1-DOF joint: [p x a_w; a_w] (revolute), [a_w; 0] (prismatic).
    Vector6& s = data->joint_axis_world[i];
    if (model.joint_type(i) == JointType::kRevolute) {
      s.tail<3>() = R * model.joint_axis(i);
      s.head<3>() = p.cross(s.tail<3>());
    } else if (model.joint_type(i) == JointType::kPrismatic) {
      s.head<3>() = R * model.joint_axis(i);
      s.tail<3>().setZero();
    }
  }
  // The block of link j loads joint j and every ancestor joint i: tau_i = S_i . f (Eq. 39) with
  // the world force of link j.
  for (int j = 0; j < n; ++j) {
    const Eigen::Matrix<double, 6, 10>& F = data->link_block[j];
    const int col = kParametersPerLink * j;
    for (int i = j; i >= 0; i = model.parent(i)) {
      const int iv = model.link(i).idx_v;
      switch (model.joint_type(i)) {
        case JointType::kFixed:
          break;
        case JointType::kRevolute:
        case JointType::kPrismatic:
          Y.block<1, 10>(iv, col).noalias() = data->joint_axis_world[i].transpose() * F;
          break;
        case JointType::kSpherical:
        case JointType::kFree: {
          // The wrench in the frame of link i: [R^T f; R^T (n - p x f)].
          const Matrix3& R = kin.pose[i].R;
          const Matrix3 px = Skew(kin.pose[i].p);
          Eigen::Matrix<double, 3, 10> moment = F.bottomRows<3>();
          moment.noalias() -= px * F.topRows<3>();
          const int r = model.joint_type(i) == JointType::kFree ? 3 : 0;
          Y.block<3, 10>(iv + r, col).noalias() = R.transpose() * moment;
          if (r == 3) Y.block<3, 10>(iv, col).noalias() = R.transpose() * F.topRows<3>();
          break;
        }
        case JointType::kCoupled: {  // tau = K(q)^T f with f in the link's frame, K(q) from
                                     // the kinematics pass
          const Matrix3& R = kin.pose[i].R;
          const Matrix3 px = Skew(kin.pose[i].p);
          Eigen::Matrix<double, 3, 10> moment = F.bottomRows<3>();
          moment.noalias() -= px * F.topRows<3>();
          Eigen::Matrix<double, 6, 10> local;
          local.topRows<3>().noalias() = R.transpose() * F.topRows<3>();
          local.bottomRows<3>().noalias() = R.transpose() * moment;
          const int nc = model.link(i).nv;
          Y.block(iv, col, nc, 10).noalias() =
              kin.coupled[kin.coupled_index[i]].K.leftCols(nc).transpose() * local;
          break;
        }
      }
    }
  }
  const double inv_eps = 1.0 / data->options().coulomb_velocity;
  const int first = kParametersPerLink * n;
  for (std::size_t k = 0; k < data->joint_terms.size(); ++k) {
    const JointTerm& t = data->joint_terms[k];
    double& y = Y(t.coordinate, first + static_cast<int>(k));
    switch (t.kind) {
      case JointTermKind::kViscous:
        y = qd[t.coordinate];
        break;
      case JointTermKind::kCoulomb:
        y = std::tanh(qd[t.coordinate] * inv_eps);
        break;
      case JointTermKind::kOffset:
        y = 1.0;
        break;
      case JointTermKind::kRotorInertia:
        y = qdd[t.coordinate];
        break;
    }
  }
  return Y;
}

}  // namespace motid
