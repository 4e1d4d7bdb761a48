#include "motid/dynamics/trial_dynamics.h"

#include <cmath>

#include "motid/cmtm/external_wrenches.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/ident/coordinate_filter.h"
#include "motid/io/units.h"

namespace motid {

namespace {

// A rotation vector r = theta u and r - 2 pi u describe the same rotation; a file may switch
// between them (near theta = pi). Pick, sample by sample, the one nearest the previous sample so
// that the coordinates are continuous before they are filtered and differentiated.
void UnwrapRotationVectors(const Model& model, MatrixX* samples) {
  for (int i = 0; i < model.num_links(); ++i) {
    const JointType type = model.joint_type(i);
    if (type != JointType::kSpherical && type != JointType::kFree) continue;
    const int c = model.link(i).idx_v + (type == JointType::kFree ? 3 : 0);
    for (Eigen::Index k = 1; k < samples->rows(); ++k) {
      const Vector3 prev = samples->row(k - 1).segment<3>(c).transpose();
      Vector3 r = samples->row(k).segment<3>(c).transpose();
      const double theta = r.norm();
      if (theta < 1e-12) continue;
      const Vector3 u = r / theta;
      Vector3 best = r;
      for (int turns = -2; turns <= 2; ++turns) {
        const Vector3 candidate = (theta + 2.0 * kPi * turns) * u;
        if ((candidate - prev).norm() < (best - prev).norm()) best = candidate;
      }
      samples->row(k).segment<3>(c) = best.transpose();
    }
  }
}

}  // namespace

bool TrialDynamicsOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (std::isnan(cutoff_hz) || std::isinf(cutoff_hz)) return fail("cutoff_hz must be finite");
  if (std::isnan(start_time) || std::isnan(end_time)) return fail("the time range must be numbers");
  if (!(start_time <= end_time)) return fail("start_time must not be after end_time");
  return true;
}

std::vector<std::string> TrialDynamicsResult::ForceLabels() const {
  std::vector<std::string> labels;
  for (std::size_t c = 0; c < coordinate_names.size(); ++c)
    labels.push_back(coordinate_names[c] + (rotational[c] ? "_moment" : "_force"));
  return labels;
}

bool IsRotationalCoordinate(const Model& model, int v, const Eigen::Ref<const VectorX>& q) {
  const int link = model.link_of_coordinate(v);
  Data d(model);
  const VectorX zero = VectorX::Zero(model.nv());
  VectorX dq = zero;
  dq[v] = 1.0;
  // The joint's relative angular velocity for a unit rate of this coordinate alone.
  ComputeForwardKinematics(model, q, dq, zero, &d);
  return d.v_rel[link].tail<3>().norm() > 1e-9;
}

TrialDynamicsResult ComputeTrialDynamics(const Model& model, const ModelCoordinates& names,
                                         const TimeTable& coordinates, const ExternalLoads* loads,
                                         const TrialDynamicsOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw Error("dynamics: " + why);
  const int nv = model.nv();
  if (static_cast<int>(names.names.size()) != nv || names.default_q.size() != nv)
    throw Error("dynamics: " + std::to_string(names.names.size()) +
                " coordinate names for a model with " + std::to_string(nv) + " coordinates");
  const std::string table =
      coordinates.name.empty() ? std::string("coordinates") : coordinates.name;
  coordinates.CheckConsistent(table);
  const int rows = coordinates.num_rows();
  if (rows < 2)
    throw Error(table + ": " + std::to_string(rows) + " samples, at least 2 are needed");

  TrialDynamicsResult r;
  r.coordinate_names = names.names;
  r.rotational.resize(static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v)
    r.rotational[static_cast<std::size_t>(v)] = IsRotationalCoordinate(model, v, names.default_q);

  // Samples in model order and units.
  MatrixX samples(rows, nv);
  for (int v = 0; v < nv; ++v) {
    const int col = coordinates.Find(names.names[static_cast<std::size_t>(v)]);
    if (col < 0) {
      samples.col(v).setConstant(names.default_q[v]);
      r.missing_coordinates.push_back(names.names[static_cast<std::size_t>(v)]);
      continue;
    }
    const double scale =
        coordinates.in_degrees && r.rotational[static_cast<std::size_t>(v)] ? kDegToRad : 1.0;
    samples.col(v) = scale * coordinates.values.col(col);
  }
  if (!samples.allFinite()) throw Error(table + ": a coordinate sample is missing or not finite");
  UnwrapRotationVectors(model, &samples);

  CoordinateFilterOptions filter;
  filter.cutoff_hz = options.cutoff_hz;
  const NaturalSpline spline = ProcessCoordinates(coordinates.time, samples, filter);

  // Frames: from the last sample at or before start_time to the last one at or before end_time.
  auto last_at_or_before = [&](double t) {
    int i = 0;
    while (i + 1 < rows && coordinates.time[i + 1] <= t) ++i;
    return i;
  };
  const int first = last_at_or_before(options.start_time);
  const int last = last_at_or_before(options.end_time);
  if (options.end_time < coordinates.time[0] || options.start_time > coordinates.time[rows - 1])
    throw Error(table + ": the time range [" + std::to_string(options.start_time) + ", " +
                std::to_string(options.end_time) + "] s holds no sample (the table spans " +
                std::to_string(coordinates.time[0]) + " to " +
                std::to_string(coordinates.time[rows - 1]) + " s)");
  const int T = last - first + 1;
  r.time = coordinates.time.segment(first, T);
  r.q.resize(T, nv);
  r.qd.resize(T, nv);
  r.qdd.resize(T, nv);
  r.generalized_forces.resize(T, nv);
  r.residual_force.resize(T, 3);
  r.residual_moment.resize(T, 3);

  Data d(model);
  std::vector<ExternalWrench> wrenches;
  VectorX q(nv), qd(nv), qdd(nv);
  const VectorX zero = VectorX::Zero(nv);
  for (int k = 0; k < T; ++k) {
    const double t = r.time[k];
    spline.Evaluate(t, 0, q);
    spline.Evaluate(t, 1, qd);
    spline.Evaluate(t, 2, qdd);
    if (loads && loads->num_wrenches() > 0) {
      if (loads->needs_poses()) ComputeForwardKinematics(model, q, zero, zero, &d);
      loads->Evaluate(t, d, &wrenches);
    } else {
      wrenches.clear();
    }
    const VectorX& tau = ComputeInverseDynamics(model, q, qd, qdd, wrenches, &d);
    r.q.row(k) = q.transpose();
    r.qd.row(k) = qd.transpose();
    r.qdd.row(k) = qdd.transpose();
    r.generalized_forces.row(k) = tau.transpose();
    // The root joint's constraint force in world axes, moment about the root origin.
    const Transform& A = d.pose[0];
    r.residual_force.row(k) = (A.R * d.f_joint[0].head<3>()).transpose();
    r.residual_moment.row(k) = (A.R * d.f_joint[0].tail<3>()).transpose();
    if (options.progress) options.progress(k + 1, T);
  }
  r.powers = r.generalized_forces.cwiseProduct(r.qd);
  return r;
}

}  // namespace motid
