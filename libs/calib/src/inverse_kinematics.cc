#include "motid/calib/inverse_kinematics.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include "motid/core/error.h"
#include "motid/spatial/so3.h"

namespace motid {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Buffers of one solver thread.
struct IkBuffers {
  explicit IkBuffers(int nv) : H(nv, nv), A(nv, nv), ldlt(nv), g(nv), dq(nv), q_new(nv), J(3, nv) {}
  MatrixX H, A;
  Eigen::LDLT<MatrixX> ldlt;
  VectorX g, dq, q_new;
  Matrix3X J;
};

bool Observed(const Eigen::Ref<const VectorX>& y, int m) {
  return std::isfinite(y[3 * m]) && std::isfinite(y[3 * m + 1]) && std::isfinite(y[3 * m + 2]);
}

// The objective at the positions held by `ws` (after Compute) and coordinates q.
double Cost(const Skeleton& skeleton, const IkObjective& obj, const Eigen::Ref<const VectorX>& y,
            const SkeletonWorkspace& ws, const VectorX& q) {
  const double c2 = obj.robust_scale * obj.robust_scale;
  double cost = 0.0;
  for (int m = 0; m < skeleton.num_markers(); ++m) {
    const double w = obj.marker_weights[m];
    if (w <= 0.0 || !Observed(y, m)) continue;
    const double s = (ws.marker(m) - y.segment<3>(3 * m)).squaredNorm();
    cost += w * (c2 > 0.0 ? c2 * std::log1p(s / c2) : s);
  }
  for (const CoordinateTask& t : obj.tasks) {
    const double e = q[t.coordinate] - t.value;
    cost += t.weight * e * e;
  }
  return cost;
}

// Rotation vectors of spherical and free joints are kept in the ball |r| <= pi.
void WrapRotations(const Model& model, VectorX* q) {
  for (const Link& link : model.links()) {
    const JointType type = TypeOf(link.joint);
    if (type != JointType::kSpherical && type != JointType::kFree) continue;
    const int v = link.idx_v + (type == JointType::kFree ? 3 : 0);
    const Vector3 r = q->segment<3>(v);
    if (r.norm() > M_PI) q->segment<3>(v) = LogSO3(ExpSO3(r));
  }
}

double SolveFrame(const Skeleton& skeleton, const SkeletonGeometry& geometry,
                  const IkObjective& obj, const IkOptions& options,
                  const Eigen::Ref<const VectorX>& y, SkeletonWorkspace* ws, IkBuffers* b,
                  VectorX* q, int* iterations_out) {
  const int nv = skeleton.nv();
  const double c2 = obj.robust_scale * obj.robust_scale;
  *q = q->cwiseMax(obj.lower).cwiseMin(obj.upper);
  ws->Compute(geometry, q->data());
  double cost = Cost(skeleton, obj, y, *ws, *q);
  double lambda = 1e-6;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    // Gauss-Newton normal equations, with the robust loss as iteratively reweighted squares.
    b->H.setZero();
    b->g.setZero();
    for (int m = 0; m < skeleton.num_markers(); ++m) {
      double w = obj.marker_weights[m];
      if (w <= 0.0 || !Observed(y, m)) continue;
      const Vector3 e = ws->marker(m) - y.segment<3>(3 * m);
      if (c2 > 0.0) w /= 1.0 + e.squaredNorm() / c2;
      ws->MarkerJacobianQ(m, b->J);
      b->H.noalias() += w * b->J.transpose() * b->J;
      b->g.noalias() += w * b->J.transpose() * e;
    }
    for (const CoordinateTask& t : obj.tasks) {
      b->H(t.coordinate, t.coordinate) += t.weight;
      b->g[t.coordinate] += t.weight * ((*q)[t.coordinate] - t.value);
    }
    // Active set: coordinates at a bound that the gradient pushes outwards stay there.
    for (int i = 0; i < nv; ++i) {
      const bool at_lower = (*q)[i] <= obj.lower[i] && b->g[i] > 0.0;
      const bool at_upper = (*q)[i] >= obj.upper[i] && b->g[i] < 0.0;
      if (at_lower || at_upper) {
        b->H.row(i).setZero();
        b->H.col(i).setZero();
        b->H(i, i) = 1.0;
        b->g[i] = 0.0;
      }
    }
    bool accepted = false;
    double step = 0.0;
    for (int tries = 0; tries < 12 && !accepted; ++tries) {
      b->A = b->H;
      b->A.diagonal() += lambda * (b->H.diagonal().array() + 1e-9).matrix();
      b->ldlt.compute(b->A);
      b->dq = -b->ldlt.solve(b->g);
      b->q_new = (*q + b->dq).cwiseMax(obj.lower).cwiseMin(obj.upper);
      WrapRotations(skeleton.model(), &b->q_new);
      step = (b->q_new - *q).lpNorm<Eigen::Infinity>();
      ws->Compute(geometry, b->q_new.data());
      const double cost_new = Cost(skeleton, obj, y, *ws, b->q_new);
      if (cost_new <= cost) {
        accepted = true;
        const double decrease = cost - cost_new;
        *q = b->q_new;
        cost = cost_new;
        lambda = std::max(lambda / 10.0, 1e-12);
        if (step < options.step_tolerance || decrease <= 1e-15 * std::max(cost, 1e-300)) {
          step = 0.0;
        }
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted) {
      ws->Compute(geometry, q->data());
      break;
    }
    if (step < options.step_tolerance) {
      ++it;
      break;
    }
  }
  if (iterations_out) *iterations_out = it;
  return cost;
}

}  // namespace

IkObjective IkObjective::FromModel(const Skeleton& skeleton) {
  IkObjective obj;
  obj.marker_weights = VectorX::Ones(skeleton.num_markers());
  obj.lower = VectorX::Constant(skeleton.nv(), -kInf);
  obj.upper = VectorX::Constant(skeleton.nv(), kInf);
  for (const Link& link : skeleton.model().links())
    if (link.nv == 1) {
      obj.lower[link.idx_v] = link.limits.lower;
      obj.upper[link.idx_v] = link.limits.upper;
    }
  return obj;
}

void IkObjective::Validate(const Skeleton& skeleton) const {
  if (marker_weights.size() != skeleton.num_markers())
    throw Error("marker_weights: " + std::to_string(marker_weights.size()) + " entries for " +
                std::to_string(skeleton.num_markers()) + " markers");
  for (int m = 0; m < marker_weights.size(); ++m)
    if (!(marker_weights[m] >= 0.0) || !std::isfinite(marker_weights[m]))
      throw Error("marker_weights: weight of marker '" + skeleton.markers().markers[m].name +
                  "' must be finite and >= 0");
  if (lower.size() != skeleton.nv() || upper.size() != skeleton.nv())
    throw Error("coordinate bounds: expected " + std::to_string(skeleton.nv()) + " entries");
  for (int i = 0; i < skeleton.nv(); ++i)
    if (!(lower[i] <= upper[i]))
      throw Error("coordinate bounds: lower > upper at " + std::to_string(i));
  for (const CoordinateTask& t : tasks)
    if (t.coordinate < 0 || t.coordinate >= skeleton.nv() || !(t.weight >= 0.0) ||
        !std::isfinite(t.value))
      throw Error("coordinate task on coordinate " + std::to_string(t.coordinate) +
                  ": invalid coordinate, value or weight");
  if (!(robust_scale >= 0.0) || !std::isfinite(robust_scale))
    throw Error("robust_scale: must be finite and >= 0");
}

namespace {

// Rotation that best maps the points `a` onto `b` (weighted Kabsch), with their centroids.
Matrix3 Kabsch(const std::vector<Vector3>& a, const std::vector<Vector3>& b,
               const std::vector<double>& w, Vector3* ca, Vector3* cb) {
  double wsum = 0.0;
  ca->setZero();
  cb->setZero();
  for (std::size_t k = 0; k < a.size(); ++k) {
    wsum += w[k];
    *ca += w[k] * a[k];
    *cb += w[k] * b[k];
  }
  *ca /= wsum;
  *cb /= wsum;
  Matrix3 H = Matrix3::Zero();
  for (std::size_t k = 0; k < a.size(); ++k) H += w[k] * (a[k] - *ca) * (b[k] - *cb).transpose();
  Eigen::JacobiSVD<Matrix3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 D = Matrix3::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixV() * D * svd.matrixU().transpose();
}

}  // namespace

VectorX InitialPose(const Skeleton& skeleton, const SkeletonGeometry& geometry,
                    const IkObjective& objective, const Eigen::Ref<const VectorX>& measured) {
  const Model& model = skeleton.model();
  const int M = skeleton.num_markers();
  VectorX q = VectorX::Zero(skeleton.nv()).cwiseMax(objective.lower).cwiseMin(objective.upper);
  SkeletonWorkspace ws(skeleton);
  ws.Compute(geometry, q.data());
  std::vector<Vector3> a, b;
  std::vector<double> w;
  Vector3 ca, cb;
  // The free root first, from all observed markers at q = 0 (a body-wise fit follows).
  if (model.num_links() > 0 && model.joint_type(0) == JointType::kFree) {
    for (int m = 0; m < M; ++m) {
      if (objective.marker_weights[m] <= 0.0 || !Observed(measured, m)) continue;
      a.push_back(ws.marker(m));
      b.push_back(measured.segment<3>(3 * m));
      w.push_back(objective.marker_weights[m]);
    }
    if (a.empty()) return q;
    const Matrix3 R = a.size() >= 3 ? Kabsch(a, b, w, &ca, &cb) : Matrix3(Matrix3::Identity());
    if (a.size() < 3) Kabsch(a, b, w, &ca, &cb);
    const Vector3 t = cb - R * ca;
    // The root pose T P = P A(t_q, R_q) with P the root placement.
    const Transform& P = model.link(0).placement;
    q.head<3>() = P.R.transpose() * (R * P.p + t - P.p);
    q.segment<3>(3) = LogSO3(P.R.transpose() * R * P.R);
    ws.Compute(geometry, q.data());
  }
  // Then each body with three or more observed markers, in tree order: the rotation that best
  // maps its markers onto the measured ones gives its joint's rotation (projected onto the axis
  // of a revolute joint); the root's translation follows its rotation.
  for (int i = 0; i < model.num_links(); ++i) {
    const JointType type = model.joint_type(i);
    if (type != JointType::kFree && type != JointType::kSpherical && type != JointType::kRevolute)
      continue;
    a.clear();
    b.clear();
    w.clear();
    for (int m = 0; m < M; ++m) {
      if (skeleton.marker_link(m) != i || objective.marker_weights[m] <= 0.0 ||
          !Observed(measured, m))
        continue;
      a.push_back(ws.marker(m));
      b.push_back(measured.segment<3>(3 * m));
      w.push_back(objective.marker_weights[m]);
    }
    if (a.size() < 3) continue;
    // The body's current rotation R_i, to be turned by dR about its origin.
    const Matrix3 dR = Kabsch(a, b, w, &ca, &cb);
    const Matrix3 R_new = dR * ws.link_rotation(i);
    const int v = model.link(i).idx_v;
    if (type == JointType::kFree) {
      const Transform& P = model.link(0).placement;
      const Vector3 p_new = cb + dR * (ws.link_position(i) - ca);
      q.segment<3>(v) = P.R.transpose() * (p_new - P.p);
      q.segment<3>(v + 3) = LogSO3(P.R.transpose() * R_new);
    } else {
      // R_pre = R_i exp(-q) for the joint frame before the motion.
      const Matrix3 R_pre =
          type == JointType::kSpherical
              ? Matrix3(ws.link_rotation(i) * ExpSO3(-Vector3(q.segment<3>(v))))
              : Matrix3(ws.link_rotation(i) * ExpSO3(-q[v] * model.joint_axis(i)));
      const Matrix3 R_rel = R_pre.transpose() * R_new;
      if (type == JointType::kSpherical) {
        q.segment<3>(v) = LogSO3(R_rel);
      } else {
        const Vector3& axis = model.joint_axis(i);
        const Vector3 s(R_rel(2, 1) - R_rel(1, 2), R_rel(0, 2) - R_rel(2, 0),
                        R_rel(1, 0) - R_rel(0, 1));
        const double angle =
            std::atan2(0.5 * axis.dot(s), 0.5 * (R_rel.trace() - axis.dot(R_rel * axis)));
        q[v] = std::clamp(angle, objective.lower[v], objective.upper[v]);
      }
    }
    ws.Compute(geometry, q.data());
  }
  return q;
}

double SolveIkFrame(const Skeleton& skeleton, const SkeletonGeometry& geometry,
                    const IkObjective& objective, const IkOptions& options,
                    const Eigen::Ref<const VectorX>& measured, SkeletonWorkspace* workspace,
                    VectorX* q, int* iterations) {
  IkBuffers buffers(skeleton.nv());
  return SolveFrame(skeleton, geometry, objective, options, measured, workspace, &buffers, q,
                    iterations);
}

IkResult SolveIkTrial(const Skeleton& skeleton, const SkeletonGeometry& geometry,
                      const IkObjective& objective, const IkOptions& options,
                      const MatrixX& measured) {
  objective.Validate(skeleton);
  if (measured.cols() != 3 * skeleton.num_markers())
    throw Error("marker trajectories: " + std::to_string(measured.cols()) + " columns for " +
                std::to_string(skeleton.num_markers()) + " markers (expected 3 per marker)");
  if (options.chunk_frames < 1) throw Error("chunk_frames: must be >= 1");
  const int F = static_cast<int>(measured.rows());
  const int M = skeleton.num_markers();
  IkResult result;
  result.q.resize(F, skeleton.nv());
  result.cost.resize(F);
  result.iterations.resize(F);
  result.marker_error = MatrixX::Constant(F, M, std::numeric_limits<double>::quiet_NaN());
  result.underdetermined_bodies.assign(F, {});

  // Weighted markers on each body and its descendants, to report frames with too few of them
  // (a body without markers of its own, such as a talus, is placed by its children's markers).
  std::vector<int> body_markers(skeleton.num_links(), 0);
  for (int m = 0; m < M; ++m)
    if (objective.marker_weights[m] > 0.0)
      for (int j : skeleton.path(skeleton.marker_link(m))) ++body_markers[j];

  std::atomic<int> frames_done{0};
  const auto solve_chunk = [&](int first, int last) {
    SkeletonWorkspace ws(skeleton);
    IkBuffers buffers(skeleton.nv());
    VectorX q;
    for (int f = first; f < last; ++f) {
      const Eigen::Ref<const VectorX> y = measured.row(f).transpose();
      if (f == first) {
        q = InitialPose(skeleton, geometry, objective, y);
        IkOptions start = options;
        start.max_iterations = std::max(options.max_iterations, 200);
        SolveFrame(skeleton, geometry, objective, start, y, &ws, &buffers, &q, nullptr);
      }
      int iterations = 0;
      result.cost[f] =
          SolveFrame(skeleton, geometry, objective, options, y, &ws, &buffers, &q, &iterations);
      result.iterations[f] = iterations;
      result.q.row(f) = q.transpose();
      std::vector<int> observed(skeleton.num_links(), 0);
      for (int m = 0; m < M; ++m) {
        if (objective.marker_weights[m] <= 0.0 || !Observed(y, m)) continue;
        result.marker_error(f, m) = (ws.marker(m) - y.segment<3>(3 * m)).norm();
        for (int j : skeleton.path(skeleton.marker_link(m))) ++observed[j];
      }
      for (int i = 0; i < skeleton.num_links(); ++i)
        if (body_markers[i] > 0 &&
            observed[i] < std::min(options.min_markers_per_body, body_markers[i]))
          result.underdetermined_bodies[f].push_back(skeleton.model().link(i).name);
      if (options.progress) options.progress(++frames_done, F);
    }
  };

  const int chunks = (F + options.chunk_frames - 1) / options.chunk_frames;
  if (options.threads == 1 || chunks <= 1) {
    for (int c = 0; c < chunks; ++c)
      solve_chunk(c * options.chunk_frames, std::min(F, (c + 1) * options.chunk_frames));
  } else {
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(0, chunks, 1), [&](const tbb::blocked_range<int>& r) {
            for (int c = r.begin(); c < r.end(); ++c)
              solve_chunk(c * options.chunk_frames, std::min(F, (c + 1) * options.chunk_frames));
          });
    });
  }
  return result;
}

}  // namespace motid
