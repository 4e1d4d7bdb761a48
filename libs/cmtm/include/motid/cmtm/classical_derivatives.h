// The classical baseline for torque derivatives (Suleiman et al. 2008, after Park et al. and
// Sohl & Bobrow): the Newton-Euler recursion differentiated with respect to one joint variable at
// a time. O(N) per variable, so O(N^2) for one torque row; 1-DOF joints only.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"

namespace motid {

/// Workspace of the classical derivative recursion (allocated once per model).
struct ClassicalDerivativesWorkspace {
  explicit ClassicalDerivativesWorkspace(const Model& model);
  std::vector<Vector6> dv, dvdot, dF;
  std::vector<char> in_subtree;
  VectorX column;  ///< one column of dtau (nv)
};

/// dtau/d(q, qd, qdd), nv x 3nv with columns [q | qd | qdd], by one tangent-linear Newton-Euler
/// pass per variable. Throws motid::Error unless every joint is revolute, prismatic or fixed.
/// `data` receives the inverse-dynamics state.
void ComputeTorqueJacobianClassical(const Model& model, const Eigen::Ref<const VectorX>& q,
                                    const Eigen::Ref<const VectorX>& qd,
                                    const Eigen::Ref<const VectorX>& qdd, Data* data,
                                    ClassicalDerivativesWorkspace* work,
                                    Eigen::Ref<MatrixX> dtau_dx);

/// One row (coordinate `row`) of the same Jacobian, 1 x 3nv. Still O(N^2): every variable's pass
/// is needed for any one row.
void ComputeTorqueJacobianRowClassical(const Model& model, const Eigen::Ref<const VectorX>& q,
                                       const Eigen::Ref<const VectorX>& qd,
                                       const Eigen::Ref<const VectorX>& qdd, int row, Data* data,
                                       ClassicalDerivativesWorkspace* work,
                                       Eigen::Ref<Eigen::RowVectorXd> dtau_row);

}  // namespace motid
