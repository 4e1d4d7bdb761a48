#include "motid/calib/model_ik.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "motid/cmtm/data.h"
#include "motid/cmtm/jacobians.h"
#include "motid/core/error.h"

namespace motid {

ModelIkProblem MakeModelIkProblem(const OsimModel& m, const OsimIkSetup& setup) {
  ModelIkProblem p;
  p.model = &m.model;
  const int nv = m.model.nv();
  for (const OsimIkMarkerTask& t : setup.marker_tasks) {
    if (!t.apply || !(t.weight > 0.0)) continue;
    int found = -1;
    for (std::size_t k = 0; k < m.markers.size(); ++k)
      if (m.markers[k].name == t.name) found = static_cast<int>(k);
    if (found < 0) throw Error("IK marker task '" + t.name + "': no such marker in the model");
    p.marker_names.push_back(t.name);
    p.marker_link.push_back(m.model.FindLink(m.markers[found].link));
    p.marker_location.push_back(m.markers[found].location);
  }
  p.marker_weight = VectorX::Zero(static_cast<int>(p.marker_names.size()));
  int k = 0;
  for (const OsimIkMarkerTask& t : setup.marker_tasks)
    if (t.apply && t.weight > 0.0) p.marker_weight[k++] = t.weight;
  p.lower = VectorX::Constant(nv, -std::numeric_limits<double>::infinity());
  p.upper = VectorX::Constant(nv, std::numeric_limits<double>::infinity());
  p.locked.assign(nv, false);
  p.start = DefaultCoordinates(m);
  for (const OsimCoordinate& c : m.coordinates) {
    p.locked[c.index] = c.locked;
    if (c.clamped) p.lower[c.index] = c.range_min, p.upper[c.index] = c.range_max;
  }
  for (const OsimIkCoordinateTask& t : setup.coordinate_tasks) {
    if (!t.apply || !(t.weight > 0.0)) continue;
    const OsimCoordinate* c = nullptr;
    for (const OsimCoordinate& oc : m.coordinates)
      if (oc.name == t.name) c = &oc;
    if (c == nullptr) throw Error("IK coordinate task '" + t.name + "': no such coordinate");
    if (t.value_type == "from_file")
      throw Error("IK coordinate task '" + t.name +
                  "': values from a coordinate file are not "
                  "supported");
    p.tasks.push_back(
        {c->index, t.value_type == "manual_value" ? t.value : c->default_value, t.weight});
  }
  return p;
}

namespace {

// Residuals and Jacobian of one frame at q over the free coordinates `free`.
struct Frame {
  const ModelIkProblem& p;
  const std::vector<int>& marker_column;  // problem marker -> trajectory marker (-1: none)
  const std::vector<int>& free;
  Data d;
  VectorX r;
  MatrixX J;
  VectorX zero;                // nv zeros (qd = qdd = 0)
  std::vector<int> column_of;  // coordinate -> column of J, -1 when locked

  double Evaluate(const VectorX& q, const Eigen::Ref<const VectorX>& y, bool jacobian) {
    const Model& model = *p.model;
    const int M = static_cast<int>(p.marker_names.size());
    ComputeJacobianTerms(model, q, zero, zero, JacobianTermsKind::kKinematics, &d);
    const int rows = 3 * M + static_cast<int>(p.tasks.size());
    r.setZero(rows);
    if (jacobian) J.setZero(rows, static_cast<int>(free.size()));
    for (int m = 0; m < M; ++m) {
      const int col = marker_column[m];
      if (col < 0) continue;
      const Vector3 target = y.segment<3>(3 * col);
      if (!target.allFinite()) continue;
      const int link = p.marker_link[m];
      const Transform& A = d.pose[link];
      const Vector3 x = A.R * p.marker_location[m] + A.p;
      const double s = std::sqrt(p.marker_weight[m]);
      r.segment<3>(3 * m) = s * (x - target);
      if (!jacobian) continue;
      for (int k = link; k >= 0; k = model.parent(k)) {
        const Link& L = model.link(k);
        for (int c = L.idx_v; c < L.idx_v + L.nv; ++c) {
          if (column_of[c] < 0) continue;
          const Vector6 S = d.SY.col(c).head<6>();  // world twist of coordinate c
          J.block<3, 1>(3 * m, column_of[c]) = s * (S.head<3>() + S.tail<3>().cross(x));
        }
      }
    }
    for (std::size_t t = 0; t < p.tasks.size(); ++t) {
      const ModelIkProblem::Task& task = p.tasks[t];
      const double s = std::sqrt(task.weight);
      r[3 * M + t] = s * (q[task.coordinate] - task.value);
      if (jacobian && column_of[task.coordinate] >= 0) J(3 * M + t, column_of[task.coordinate]) = s;
    }
    return r.squaredNorm();
  }
};

}  // namespace

ModelIkResult SolveModelIk(const ModelIkProblem& p, const MarkerTrajectories& markers, double t0,
                           double t1, const ModelIkOptions& options) {
  if (p.model == nullptr) throw Error("SolveModelIk: no model");
  const Model& model = *p.model;
  const int nv = model.nv(), M = static_cast<int>(p.marker_names.size());
  std::vector<int> marker_column(M, -1);
  for (int m = 0; m < M; ++m) marker_column[m] = markers.Find(p.marker_names[m]);
  std::vector<int> free;
  for (int c = 0; c < nv; ++c)
    if (!p.locked[c]) free.push_back(c);
  std::vector<int> frames;
  for (int f = 0; f < markers.num_frames(); ++f)
    if (markers.time[f] >= t0 - 1e-9 && markers.time[f] <= t1 + 1e-9) frames.push_back(f);
  if (frames.empty()) throw Error("SolveModelIk: no marker frame in the time range");
  ModelIkResult out;
  out.time.resize(frames.size());
  out.q.resize(frames.size(), nv);
  out.marker_rms.resize(frames.size());
  out.marker_max.resize(frames.size());
  out.marker_error.setConstant(static_cast<int>(frames.size()), M, std::nan(""));
  out.iterations.setZero(static_cast<int>(frames.size()));
  Frame frame{
      p, marker_column, free, Data(model), {}, {}, VectorX::Zero(nv), std::vector<int>(nv, -1)};
  for (std::size_t k = 0; k < free.size(); ++k) frame.column_of[free[k]] = static_cast<int>(k);
  VectorX q = p.start.cwiseMax(p.lower).cwiseMin(p.upper);
  const int n = static_cast<int>(free.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Ref<const VectorX> y = markers.positions.row(frames[i]).transpose();
    const VectorX yv = y;
    double cost = frame.Evaluate(q, yv, true);
    double lambda = 1e-6;
    int iterations = 0;
    for (int it = 0; it < options.max_iterations; ++it) {
      ++iterations;
      const MatrixX H = frame.J.transpose() * frame.J;
      const VectorX g = frame.J.transpose() * frame.r;
      MatrixX Hd = H;
      Hd.diagonal() += lambda * (H.diagonal().array() + 1e-12).matrix();
      const VectorX step = -Hd.ldlt().solve(g);
      VectorX trial = q;
      for (int k = 0; k < n; ++k) trial[free[k]] += step[k];
      trial = trial.cwiseMax(p.lower).cwiseMin(p.upper);
      const double c = frame.Evaluate(trial, yv, false);
      if (c <= cost) {
        const double moved = (trial - q).lpNorm<Eigen::Infinity>();
        q = trial;
        cost = frame.Evaluate(q, yv, true);
        lambda = std::max(1e-12, lambda * 0.1);
        if (moved < options.step_tolerance) break;
      } else {
        lambda *= 10.0;
        if (lambda > 1e12) break;
      }
    }
    out.iterations[static_cast<int>(i)] = iterations;
    out.time[i] = markers.time[frames[i]];
    out.q.row(i) = q.transpose();
    // Marker errors of the weighted markers observed in the frame, at the solution (a rejected
    // last trial step leaves its residuals in frame.r).
    frame.Evaluate(q, yv, false);
    double sum = 0.0, worst = 0.0;
    int count = 0;
    for (int m = 0; m < M; ++m) {
      const int col = marker_column[m];
      if (col < 0 || !yv.segment<3>(3 * col).allFinite()) continue;
      const double e = frame.r.segment<3>(3 * m).norm() / std::sqrt(p.marker_weight[m]);
      out.marker_error(static_cast<int>(i), m) = e;
      sum += e * e;
      worst = std::max(worst, e);
      ++count;
    }
    out.marker_rms[i] = count > 0 ? std::sqrt(sum / count) : std::nan("");
    out.marker_max[i] = worst;
  }
  return out;
}

TimeTable IkCoordinatesTable(const OsimModel& model, const ModelIkResult& result) {
  TimeTable t;
  t.name = "Coordinates";
  t.time = result.time;
  t.in_degrees = true;
  const std::vector<bool> angular = AngularCoordinates(model.model);
  t.values.resize(result.q.rows(), static_cast<int>(model.coordinates.size()));
  for (std::size_t k = 0; k < model.coordinates.size(); ++k) {
    const OsimCoordinate& c = model.coordinates[k];
    t.labels.push_back(c.name);
    const double scale = angular[c.index] ? 180.0 / M_PI : 1.0;
    t.values.col(static_cast<int>(k)) = scale * result.q.col(c.index);
  }
  return t;
}

}  // namespace motid
