// A skeleton with markers whose geometry is parametrised for calibration: per-link scale factors,
// joint offsets and marker offsets, with marker positions and their analytical Jacobians with
// respect to the joint coordinates q and to the free geometric parameters g (docs/calibration.md).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "motid/io/marker_set.h"
#include "motid/model/model.h"
#include "motid/spatial/types.h"

namespace motid {

/// The geometry of a skeleton relative to its nominal model, all in link frames [m]:
///   placement of link i:  p_i = diag(s_{p(i)}) p0_i + d_i   (parent frame)
///   offset of marker m:   o_m = diag(s_{l(m)}) o0_m + e_m   (frame of its link l(m))
/// with s the per-axis scale factors of a link (1 = nominal), d the joint offsets, e the marker
/// offsets. Placement rotations, joint axes and the root placement never change.
struct SkeletonGeometry {
  std::vector<Vector3> scale;          ///< s per link (num_links)
  std::vector<Vector3> joint_offset;   ///< d per link (num_links); unused for root links
  std::vector<Vector3> marker_offset;  ///< e per marker

  /// The nominal geometry: unit scales, zero offsets.
  static SkeletonGeometry Nominal(int num_links, int num_markers);
};

enum class GeometryParameterKind { kScale, kJointOffset, kMarkerOffset };

/// One free geometric parameter, an entry of the vector g.
struct GeometryParameter {
  GeometryParameterKind kind = GeometryParameterKind::kScale;
  int index = 0;  ///< link (scale, joint offset) or marker (marker offset)
  int axis = -1;  ///< 0, 1, 2: one axis; -1 (scales only): the same factor on all three axes
  double lower = -std::numeric_limits<double>::infinity();  ///< bound on the value
  double upper = std::numeric_limits<double>::infinity();
  /// Standard deviation of a Gaussian prior about the nominal value (1 for scales, 0 for
  /// offsets) [1 or m]; infinite: no prior.
  double prior_sigma = std::numeric_limits<double>::infinity();
  std::string name;  ///< e.g. "scale:femur_r", "joint_offset:knee_angle_r:x", "marker:R.ASIS:y"

  double nominal() const { return kind == GeometryParameterKind::kScale ? 1.0 : 0.0; }
};

/// A Model and a MarkerSet prepared for fast marker kinematics. Immutable; shared by threads,
/// each with its own SkeletonWorkspace.
class Skeleton {
 public:
  /// Throws motid::Error if a marker names a link that the model lacks.
  Skeleton(const Model& model, const MarkerSet& markers);

  const Model& model() const { return model_; }
  const MarkerSet& markers() const { return markers_; }
  int nv() const { return model_.nv(); }
  int num_links() const { return model_.num_links(); }
  int num_markers() const { return markers_.size(); }
  int marker_link(int m) const { return marker_link_[m]; }
  /// Ancestors of link i (i included), from i towards the root.
  const std::vector<int>& path(int i) const { return path_[i]; }

  /// The geometry held by the parameter values `g` (one per entry of `parameters`), starting
  /// from `base` (the values of the parameters that are not free).
  static SkeletonGeometry ApplyParameters(const std::vector<GeometryParameter>& parameters,
                                          const VectorX& g, SkeletonGeometry base);
  /// The values of `parameters` in `geometry` (the inverse of ApplyParameters).
  static VectorX ExtractParameters(const std::vector<GeometryParameter>& parameters,
                                   const SkeletonGeometry& geometry);

  /// The calibrated model and marker set: placements p_i, marker offsets o_m, and the centres of
  /// mass scaled by their link's factors (masses and rotational inertias about the centre of mass
  /// are kept). Marker weights and `fixed` flags are copied.
  Model ScaledModel(const SkeletonGeometry& geometry) const;
  MarkerSet ScaledMarkers(const SkeletonGeometry& geometry) const;

 private:
  friend class SkeletonWorkspace;
  Model model_;
  MarkerSet markers_;
  std::vector<int> marker_link_;
  std::vector<std::vector<int>> path_;
};

/// Forward kinematics of a Skeleton at one configuration and its Jacobians. Allocates on
/// construction only.
class SkeletonWorkspace {
 public:
  explicit SkeletonWorkspace(const Skeleton& skeleton);

  /// Link poses and all marker positions (world frame) for coordinates q (nv) and `geometry`.
  void Compute(const SkeletonGeometry& geometry, const double* q);

  const Vector3& marker(int m) const { return x_[m]; }
  const Matrix3& link_rotation(int i) const { return R_[i]; }
  const Vector3& link_position(int i) const { return p_[i]; }

  /// dx_m/dq of marker m after Compute(): 3 x nv, with respect to the coordinates q (rotation
  /// vectors of spherical and free joints included, through their right Jacobians).
  void MarkerJacobianQ(int m, Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) const;

  /// dx_m/dg after Compute() with the geometry of `parameters`: 3 x parameters.size().
  void MarkerJacobianGeometry(int m, const std::vector<GeometryParameter>& parameters,
                              Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) const;

 private:
  const Skeleton& skeleton_;
  const SkeletonGeometry* geometry_ = nullptr;
  std::vector<Matrix3> R_;      // link rotations in the world
  std::vector<Vector3> p_;      // link origins in the world
  std::vector<Matrix3> R_pre_;  // rotation of the joint frame before the joint motion
  std::vector<Matrix3> Jr_;     // right Jacobians of spherical and free joints
  std::vector<Vector3> x_;      // marker positions
};

}  // namespace motid
