#include "motid/calib/skeleton.h"

#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "motid/core/error.h"
#include "motid/spatial/skew.h"
#include "motid/spatial/so3.h"

namespace motid {

SkeletonGeometry SkeletonGeometry::Nominal(int num_links, int num_markers) {
  SkeletonGeometry g;
  g.scale.assign(num_links, Vector3::Ones());
  g.joint_offset.assign(num_links, Vector3::Zero());
  g.marker_offset.assign(num_markers, Vector3::Zero());
  return g;
}

Skeleton::Skeleton(const Model& model, const MarkerSet& markers)
    : model_(model), markers_(markers) {
  marker_link_.resize(markers_.size());
  for (int m = 0; m < markers_.size(); ++m) {
    marker_link_[m] = model_.FindLink(markers_.markers[m].link);
    if (marker_link_[m] < 0)
      throw Error("marker '" + markers_.markers[m].name + "': no link '" +
                  markers_.markers[m].link + "' in model " + model_.name());
  }
  for (int i = 0; i < model_.num_links(); ++i)
    if (model_.joint_type(i) == JointType::kCoupled)
      throw Error("skeleton calibration: joint '" + model_.link(i).joint_name + "' of model " +
                  model_.name() + " is a coupled joint, which it does not support");
  path_.resize(model_.num_links());
  for (int i = 0; i < model_.num_links(); ++i)
    for (int j = i; j >= 0; j = model_.parent(j)) path_[i].push_back(j);
}

SkeletonGeometry Skeleton::ApplyParameters(const std::vector<GeometryParameter>& parameters,
                                           const VectorX& g, SkeletonGeometry base) {
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const GeometryParameter& p = parameters[k];
    switch (p.kind) {
      case GeometryParameterKind::kScale:
        if (p.axis < 0)
          base.scale[p.index].setConstant(g[k]);
        else
          base.scale[p.index][p.axis] = g[k];
        break;
      case GeometryParameterKind::kJointOffset:
        base.joint_offset[p.index][p.axis] = g[k];
        break;
      case GeometryParameterKind::kMarkerOffset:
        base.marker_offset[p.index][p.axis] = g[k];
        break;
    }
  }
  return base;
}

VectorX Skeleton::ExtractParameters(const std::vector<GeometryParameter>& parameters,
                                    const SkeletonGeometry& geometry) {
  VectorX g(parameters.size());
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const GeometryParameter& p = parameters[k];
    const int a = p.axis < 0 ? 0 : p.axis;
    switch (p.kind) {
      case GeometryParameterKind::kScale:
        g[k] = geometry.scale[p.index][a];
        break;
      case GeometryParameterKind::kJointOffset:
        g[k] = geometry.joint_offset[p.index][a];
        break;
      case GeometryParameterKind::kMarkerOffset:
        g[k] = geometry.marker_offset[p.index][a];
        break;
    }
  }
  return g;
}

Model Skeleton::ScaledModel(const SkeletonGeometry& geometry) const {
  ModelBuilder builder(model_.name());
  builder.SetGravity(model_.gravity());
  for (int i = 0; i < model_.num_links(); ++i) {
    const Link& link = model_.link(i);
    Transform placement = link.placement;
    if (link.parent >= 0)
      placement.p =
          geometry.scale[link.parent].cwiseProduct(link.placement.p) + geometry.joint_offset[i];
    const SpatialInertia& I = link.inertia;
    const SpatialInertia inertia =
        I.mass() > 0.0
            ? SpatialInertia(I.mass(), geometry.scale[i].cwiseProduct(I.com()), I.inertia_com())
            : I;
    builder.AddLink(link.name, link.parent, link.joint, placement, inertia, link.joint_name);
    builder.SetLimits(i, link.limits);
    builder.SetCoordinateNames(i, link.coordinate_names);
  }
  return builder.Finalize();
}

MarkerSet Skeleton::ScaledMarkers(const SkeletonGeometry& geometry) const {
  MarkerSet out = markers_;
  for (int m = 0; m < markers_.size(); ++m)
    out.markers[m].offset =
        geometry.scale[marker_link_[m]].cwiseProduct(markers_.markers[m].offset) +
        geometry.marker_offset[m];
  return out;
}

SkeletonWorkspace::SkeletonWorkspace(const Skeleton& skeleton)
    : skeleton_(skeleton),
      R_(skeleton.num_links()),
      p_(skeleton.num_links()),
      R_pre_(skeleton.num_links()),
      Jr_(skeleton.num_links(), Matrix3::Identity()),
      x_(skeleton.num_markers()) {}

void SkeletonWorkspace::Compute(const SkeletonGeometry& geometry, const double* q) {
  geometry_ = &geometry;
  const Model& model = skeleton_.model_;
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    Matrix3 R;
    Vector3 p;
    if (link.parent < 0) {
      R = link.placement.R;
      p = link.placement.p;
    } else {
      const Matrix3& Rp = R_[link.parent];
      R = Rp * link.placement.R;
      p = p_[link.parent] + Rp * (geometry.scale[link.parent].cwiseProduct(link.placement.p) +
                                  geometry.joint_offset[i]);
    }
    R_pre_[i] = R;
    const double* qi = q + link.idx_v;
    switch (model.joint_type(i)) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute:
        R = R * Eigen::AngleAxisd(qi[0], model.joint_axis(i)).toRotationMatrix();
        break;
      case JointType::kPrismatic:
        p += R * (qi[0] * model.joint_axis(i));
        break;
      case JointType::kSpherical: {
        const Vector3 r(qi[0], qi[1], qi[2]);
        R = R * ExpSO3(r);
        Jr_[i] = RightJacobianSO3(r);
        break;
      }
      case JointType::kFree: {
        const Vector3 t(qi[0], qi[1], qi[2]);
        const Vector3 r(qi[3], qi[4], qi[5]);
        p += R * t;
        R = R * ExpSO3(r);
        Jr_[i] = RightJacobianSO3(r);
        break;
      }
      case JointType::kCoupled:  // rejected by the Skeleton constructor
        break;
    }
    R_[i] = R;
    p_[i] = p;
  }
  const MarkerSet& markers = skeleton_.markers_;
  for (int m = 0; m < markers.size(); ++m) {
    const int l = skeleton_.marker_link_[m];
    x_[m] = p_[l] + R_[l] * (geometry.scale[l].cwiseProduct(markers.markers[m].offset) +
                             geometry.marker_offset[m]);
  }
}

void SkeletonWorkspace::MarkerJacobianQ(
    int m, Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) const {
  const Model& model = skeleton_.model_;
  J.setZero();
  const Vector3& x = x_[m];
  for (int j : skeleton_.path_[skeleton_.marker_link_[m]]) {
    const int v = model.link(j).idx_v;
    const Vector3 r = x - p_[j];
    switch (model.joint_type(j)) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute:
        J.col(v) = (R_[j] * model.joint_axis(j)).cross(r);
        break;
      case JointType::kPrismatic:
        J.col(v) = R_[j] * model.joint_axis(j);
        break;
      case JointType::kSpherical:
        // Tangent variation dtheta = J_r dq rotates the subtree by R_j dtheta (world frame).
        J.middleCols<3>(v).noalias() = -Skew(r) * (R_[j] * Jr_[j]);
        break;
      case JointType::kFree:
        J.middleCols<3>(v) = R_pre_[j];
        J.middleCols<3>(v + 3).noalias() = -Skew(r) * (R_[j] * Jr_[j]);
        break;
      case JointType::kCoupled:  // rejected by the Skeleton constructor
        break;
    }
  }
}

void SkeletonWorkspace::MarkerJacobianGeometry(
    int m, const std::vector<GeometryParameter>& parameters,
    Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) const {
  const Model& model = skeleton_.model_;
  const int l = skeleton_.marker_link_[m];
  const std::vector<int>& path = skeleton_.path_[l];
  const auto on_path = [&](int link) {
    for (int j : path)
      if (j == link) return true;
    return false;
  };
  const auto mask = [](int axis) {
    return axis < 0 ? Vector3(Vector3::Ones()) : Vector3(Vector3::Unit(axis));
  };
  J.setZero();
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const GeometryParameter& p = parameters[k];
    switch (p.kind) {
      case GeometryParameterKind::kScale: {
        const int s = p.index;
        if (!on_path(s)) break;
        const Vector3 a = mask(p.axis);
        Vector3 local = Vector3::Zero();
        if (l == s) local = a.cwiseProduct(skeleton_.markers_.markers[m].offset);
        // The child of s on the path to the marker, whose placement s scales.
        for (std::size_t n = 1; n < path.size(); ++n)
          if (path[n] == s) local += a.cwiseProduct(model.link(path[n - 1]).placement.p);
        J.col(k) = R_[s] * local;
        break;
      }
      case GeometryParameterKind::kJointOffset: {
        const int parent = model.parent(p.index);
        if (parent >= 0 && on_path(p.index)) J.col(k) = R_[parent].col(p.axis);
        break;
      }
      case GeometryParameterKind::kMarkerOffset:
        if (p.index == m) J.col(k) = R_[l].col(p.axis);
        break;
    }
  }
}

}  // namespace motid
