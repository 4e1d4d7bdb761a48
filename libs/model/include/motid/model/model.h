// The kinematic tree: an immutable Model built by ModelBuilder.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "motid/model/joint.h"
#include "motid/spatial/inertia.h"
#include "motid/spatial/transform.h"

namespace motid {

/// Joint limits; infinite where not given.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
};

/// One link with the joint that connects it to its parent.
struct Link {
  std::string name;
  std::string joint_name;
  int parent = -1;         ///< index of the parent link, -1 for the world
  Joint joint;             ///< the joint between parent and this link
  Transform placement;     ///< (p_i, R_i): joint frame in the parent frame, before the joint motion
  SpatialInertia inertia;  ///< in the link frame
  JointLimits limits;      ///< per coordinate of 1-DOF joints
  int idx_v = 0;           ///< first index of this joint in q, qd, qdd, tau
  int nv = 0;              ///< number of coordinates of the joint
  /// One name per coordinate (OpenSim's coordinate names), or empty: the names follow from
  /// joint_name (CoordinateNames).
  std::vector<std::string> coordinate_names;
};

/// A tree of links, ordered so that parent(i) < i. Constant after ModelBuilder::Finalize().
/// The relative pose of link i is A_i^{p(i)} = A(p_i, R_i) A_J(q_i): the fixed placement first,
/// then the joint motion (docs/notation.md), so K_i stays constant in the link frame.
class Model {
 public:
  Model() = default;

  const std::string& name() const { return name_; }
  /// The identity of this tree: unique to each ModelBuilder::Finalize() (0 for a default-made
  /// Model), kept by copies and WithGravity(), which have the same links. A Data records the id
  /// of the Model it was made for, so that using it with another Model is caught (Data::IsFor).
  std::uint64_t id() const { return id_; }
  int num_links() const { return static_cast<int>(links_.size()); }
  /// Number of joint coordinates (== velocity variables; spherical and free joints use rotation
  /// vectors).
  int nv() const { return nv_; }
  int nq() const { return nv_; }

  const Link& link(int i) const { return links_[i]; }
  const std::vector<Link>& links() const { return links_; }
  int parent(int i) const { return links_[i].parent; }
  const std::vector<int>& children(int i) const { return children_[i]; }
  /// The links of the subtree below link i (i excluded), in increasing order.
  const std::vector<int>& subtree(int i) const { return subtree_[i]; }
  /// True if every link's parent is the previous link (a serial chain).
  bool is_chain() const { return is_chain_; }
  /// Link of the joint that owns coordinate index `v`.
  int link_of_coordinate(int v) const { return link_of_v_[v]; }

  /// K_i of Eq. 35.
  const MotionSubspace& K(int i) const { return K_[i]; }
  /// M_i of Eq. 11.
  const Matrix6& M(int i) const { return M_[i]; }

  /// Gravity in the world frame [m/s^2].
  const Vector3& gravity() const { return gravity_; }

  /// Index of the link named `name`, or -1.
  int FindLink(std::string_view name) const;
  /// Index of the link whose joint is named `name`, or -1.
  int FindJoint(std::string_view name) const;
  /// True if `ancestor` lies on the path from link `i` to the root (or equals it).
  bool IsAncestorOrSelf(int ancestor, int i) const;

  /// A copy with a new gravity vector.
  Model WithGravity(const Vector3& g) const;

  /// Precomputed terms of a revolute joint's relative rotation
  /// R_i exp(q [a x]) = C0 + cos(q) C1 + sin(q) C2 with C0 = R_i a a^T, C1 = R_i - C0,
  /// C2 = R_i [a x] (used by the hot loops; zero for other joint types).
  struct RevoluteTerms {
    Matrix3 C0 = Matrix3::Zero(), C1 = Matrix3::Zero(), C2 = Matrix3::Zero();
  };
  const RevoluteTerms& revolute_terms(int i) const { return revolute_terms_[i]; }
  /// The joint type of link i, and the axis of a revolute or prismatic joint (else zero).
  JointType joint_type(int i) const { return joint_types_[i]; }
  const Vector3& joint_axis(int i) const { return joint_axes_[i]; }

 private:
  friend class ModelBuilder;
  std::string name_;
  std::vector<Link> links_;
  std::vector<std::vector<int>> children_;
  std::vector<int> link_of_v_;
  std::vector<std::vector<int>> subtree_;
  bool is_chain_ = true;
  std::vector<MotionSubspace> K_;
  std::vector<Matrix6> M_;
  std::vector<RevoluteTerms> revolute_terms_;
  std::vector<JointType> joint_types_;
  std::vector<Vector3> joint_axes_;
  Vector3 gravity_ = Vector3(0.0, 0.0, -9.81);
  int nv_ = 0;
  std::uint64_t id_ = 0;
};

/// Builds a Model link by link. Throws motid::Error on invalid input (naming the link).
class ModelBuilder {
 public:
  explicit ModelBuilder(std::string name = "model") : name_(std::move(name)) {}

  /// Adds a link connected to `parent` (-1: the world, or an index returned earlier).
  /// Revolute and prismatic axes are normalised; a zero axis is an error.
  /// @return the index of the new link.
  int AddLink(std::string name, int parent, const Joint& joint, const Transform& placement,
              const SpatialInertia& inertia, std::string joint_name = {});
  /// Parent given by name (empty: the world).
  int AddLink(std::string name, std::string_view parent, const Joint& joint,
              const Transform& placement, const SpatialInertia& inertia,
              std::string joint_name = {});

  void SetGravity(const Vector3& g) { gravity_ = g; }
  void SetLimits(int link, const JointLimits& limits);
  /// Names the coordinates of `link`'s joint (one per coordinate, checked by Finalize); they
  /// must be unique in the model.
  void SetCoordinateNames(int link, std::vector<std::string> names);
  int num_links() const { return static_cast<int>(links_.size()); }

  /// Validates and freezes the tree.
  Model Finalize() const;

 private:
  std::string name_;
  std::vector<Link> links_;
  Vector3 gravity_ = Vector3(0.0, 0.0, -9.81);
};

}  // namespace motid
