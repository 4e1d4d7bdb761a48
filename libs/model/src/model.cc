#include "motid/model/model.h"

#include <atomic>
#include <cmath>
#include <set>

#include <Eigen/Eigenvalues>

#include "motid/core/error.h"
#include "motid/spatial/skew.h"

namespace motid {

int Model::FindLink(std::string_view name) const {
  for (int i = 0; i < num_links(); ++i)
    if (links_[i].name == name) return i;
  return -1;
}

int Model::FindJoint(std::string_view name) const {
  for (int i = 0; i < num_links(); ++i)
    if (links_[i].joint_name == name) return i;
  return -1;
}

bool Model::IsAncestorOrSelf(int ancestor, int i) const {
  while (i > ancestor) i = links_[i].parent;
  return i == ancestor;
}

Model Model::WithGravity(const Vector3& g) const {
  Model m = *this;
  m.gravity_ = g;
  return m;
}

int ModelBuilder::AddLink(std::string name, int parent, const Joint& joint,
                          const Transform& placement, const SpatialInertia& inertia,
                          std::string joint_name) {
  const std::string where = "link '" + name + "'";
  if (name.empty()) throw Error("link " + std::to_string(links_.size()) + ": empty name");
  if (parent < -1 || parent >= static_cast<int>(links_.size()))
    throw Error(where + ": parent index " + std::to_string(parent) + " does not exist");
  for (const Link& l : links_)
    if (l.name == name) throw Error(where + ": duplicate link name");
  Link link;
  link.name = std::move(name);
  link.joint_name = joint_name.empty() ? link.name + "_joint" : std::move(joint_name);
  link.parent = parent;
  link.joint = joint;
  link.placement = placement;
  link.inertia = inertia;
  auto normalise = [&](Vector3& a) {
    const double n = a.norm();
    if (!(n > 1e-12) || !std::isfinite(n))
      throw Error(where + ": joint axis is zero or not finite");
    a /= n;
  };
  if (auto* r = std::get_if<RevoluteJoint>(&link.joint)) normalise(r->axis);
  if (auto* p = std::get_if<PrismaticJoint>(&link.joint)) normalise(p->axis);
  if (auto* c = std::get_if<CoupledJoint>(&link.joint)) {
    for (CoupledAxis& a : c->axes) normalise(a.axis);
    ValidateCoupledJoint(*c, where + " (joint '" + link.joint_name + "')");
  }
  const Matrix3& R = placement.R;
  if (!R.allFinite() || !placement.p.allFinite() ||
      (R.transpose() * R - Matrix3::Identity()).norm() > 1e-6 || R.determinant() < 0.0)
    throw Error(where + ": placement is not a finite rigid transform");
  links_.push_back(std::move(link));
  return static_cast<int>(links_.size()) - 1;
}

int ModelBuilder::AddLink(std::string name, std::string_view parent, const Joint& joint,
                          const Transform& placement, const SpatialInertia& inertia,
                          std::string joint_name) {
  int p = -1;
  if (!parent.empty()) {
    for (int i = 0; i < static_cast<int>(links_.size()); ++i)
      if (links_[i].name == parent) p = i;
    if (p < 0) throw Error("link '" + name + "': parent '" + std::string(parent) + "' not found");
  }
  return AddLink(std::move(name), p, joint, placement, inertia, std::move(joint_name));
}

void ModelBuilder::SetLimits(int link, const JointLimits& limits) {
  if (link < 0 || link >= static_cast<int>(links_.size()))
    throw Error("SetLimits: link index " + std::to_string(link) + " does not exist");
  links_[link].limits = limits;
}

void ModelBuilder::SetCoordinateNames(int link, std::vector<std::string> names) {
  if (link < 0 || link >= static_cast<int>(links_.size()))
    throw Error("SetCoordinateNames: link index " + std::to_string(link) + " does not exist");
  links_[link].coordinate_names = std::move(names);
}

Model ModelBuilder::Finalize() const {
  if (links_.empty()) throw Error("model '" + name_ + "' has no links");
  static std::atomic<std::uint64_t> next_id{1};
  Model m;
  m.id_ = next_id.fetch_add(1, std::memory_order_relaxed);
  m.name_ = name_;
  m.links_ = links_;
  m.gravity_ = gravity_;
  m.children_.assign(links_.size(), {});
  std::set<std::string> joint_names, coordinate_names;
  int nv = 0;
  for (int i = 0; i < m.num_links(); ++i) {
    Link& l = m.links_[i];
    const std::string where = "link '" + l.name + "'";
    if (!joint_names.insert(l.joint_name).second)
      throw Error(where + ": duplicate joint name '" + l.joint_name + "'");
    const SpatialInertia& I = l.inertia;
    if (!(I.mass() >= 0.0) || !std::isfinite(I.mass()) || !I.first_moment().allFinite() ||
        !I.inertia_origin().allFinite())
      throw Error(where + ": mass must be finite and non-negative");
    if (I.mass() > 0.0) {
      Eigen::SelfAdjointEigenSolver<Matrix6> eig(I.Matrix());
      const double scale = std::max(1.0, I.Matrix().norm());
      if (eig.eigenvalues().minCoeff() < -1e-9 * scale)
        throw Error(where + ": spatial inertia is not positive semi-definite");
    }
    if (l.parent >= 0) m.children_[l.parent].push_back(i);
    l.idx_v = nv;
    l.nv = JointDof(l.joint);
    nv += l.nv;
    if (!l.coordinate_names.empty()) {
      if (static_cast<int>(l.coordinate_names.size()) != l.nv)
        throw Error(where + ": " + std::to_string(l.coordinate_names.size()) +
                    " coordinate names for a joint of " + std::to_string(l.nv) + " coordinates");
      for (const std::string& c : l.coordinate_names)
        if (c.empty() || !coordinate_names.insert(c).second)
          throw Error(where + ": coordinate name '" + c + "' is empty or not unique");
    }
    m.K_.push_back(JointMotionSubspace(l.joint));
    m.M_.push_back(I.Matrix());
    m.joint_types_.push_back(TypeOf(l.joint));
    Vector3 axis = Vector3::Zero();
    Model::RevoluteTerms terms;
    if (const auto* r = std::get_if<RevoluteJoint>(&l.joint)) {
      axis = r->axis;
      terms.C0 = l.placement.R * axis * axis.transpose();
      terms.C1 = l.placement.R - terms.C0;
      terms.C2 = l.placement.R * Skew(axis);
    } else if (const auto* pr = std::get_if<PrismaticJoint>(&l.joint)) {
      axis = pr->axis;
    }
    m.joint_axes_.push_back(axis);
    m.revolute_terms_.push_back(terms);
    for (int k = 0; k < l.nv; ++k) m.link_of_v_.push_back(i);
  }
  m.nv_ = nv;
  m.subtree_.assign(m.links_.size(), {});
  for (int i = 0; i < m.num_links(); ++i) {
    m.is_chain_ = m.is_chain_ && m.links_[i].parent == i - 1;
    for (int a = m.links_[i].parent; a >= 0; a = m.links_[a].parent) m.subtree_[a].push_back(i);
  }
  return m;
}

}  // namespace motid
