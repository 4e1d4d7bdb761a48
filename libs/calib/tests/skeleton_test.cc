// Marker kinematics of a parametrised skeleton: positions against motid's forward kinematics of
// the scaled model, and every analytical Jacobian against central differences.
#include "motid/calib/skeleton.h"

#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "motid/calib/calibration.h"
#include "motid/calib/inverse_kinematics.h"
#include "motid/cmtm/data.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/io/marker_set.h"
#include "motid/model/builders.h"
#include "motid/model/urdf.h"
#include "motid/testing/finite_difference.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

GeometryParameter Param(GeometryParameterKind kind, int index, int axis, double lower = -kInfinity,
                        double upper = kInfinity, double sigma = kInfinity, std::string name = {}) {
  GeometryParameter p;
  p.kind = kind;
  p.index = index;
  p.axis = axis;
  p.lower = lower;
  p.upper = upper;
  p.prior_sigma = sigma;
  p.name = std::move(name);
  return p;
}

const std::string kUrdf = std::string(MOTID_DATA_DIR) + "/models/gait2354.urdf";
const std::string kMarkers = std::string(MOTID_DATA_DIR) + "/models/gait2354_markers.yaml";

// A random tree with every joint type and three markers per link.
Skeleton RandomSkeleton(std::uint64_t seed) {
  RandomTreeOptions options;
  options.free_base = true;
  options.allow_fixed = true;
  const Model model = MakeRandomTree(9, seed, options);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  MarkerSet markers;
  for (int i = 0; i < model.num_links(); ++i)
    for (int k = 0; k < 3; ++k)
      markers.markers.push_back({model.link(i).name + "_m" + std::to_string(k), model.link(i).name,
                                 Vector3(u(rng), u(rng), u(rng)), 1.0, false});
  return Skeleton(model, markers);
}

SkeletonGeometry RandomGeometry(const Skeleton& s, std::uint64_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SkeletonGeometry g = SkeletonGeometry::Nominal(s.num_links(), s.num_markers());
  for (auto& v : g.scale) v = Vector3(1.0 + 0.2 * u(rng), 1.0 + 0.2 * u(rng), 1.0 + 0.2 * u(rng));
  for (auto& v : g.joint_offset) v = 0.05 * Vector3(u(rng), u(rng), u(rng));
  for (auto& v : g.marker_offset) v = 0.05 * Vector3(u(rng), u(rng), u(rng));
  return g;
}

// Every kind of parameter: uniform and per-axis scales, joint and marker offsets.
std::vector<GeometryParameter> AllParameters(const Skeleton& s) {
  std::vector<GeometryParameter> params;
  for (int i = 0; i < s.num_links(); ++i) {
    if (i % 2 == 0) {
      params.push_back(Param(GeometryParameterKind::kScale, i, -1));
    } else {
      for (int a = 0; a < 3; ++a) params.push_back(Param(GeometryParameterKind::kScale, i, a));
    }
    if (s.model().parent(i) >= 0)
      for (int a = 0; a < 3; ++a)
        params.push_back(Param(GeometryParameterKind::kJointOffset, i, a));
  }
  for (int m = 0; m < s.num_markers(); ++m)
    for (int a = 0; a < 3; ++a) params.push_back(Param(GeometryParameterKind::kMarkerOffset, m, a));
  return params;
}

std::vector<Vector3> MarkersByMotidKinematics(const Model& model, const MarkerSet& markers,
                                              const VectorX& q) {
  Data data(model);
  ComputeForwardKinematics(model, q, &data);
  std::vector<Vector3> x;
  for (const Marker& m : markers.markers) {
    const Transform& A = data.pose[model.FindLink(m.link)];
    x.push_back(A.p + A.R * m.offset);
  }
  return x;
}

TEST(SkeletonTest, MarkersMatchForwardKinematicsOfTheScaledModel) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Skeleton s = RandomSkeleton(seed);
    const SkeletonGeometry g = RandomGeometry(s, seed + 10);
    const VectorX q = testing::RandomState(s.model(), seed).q;
    SkeletonWorkspace ws(s);
    ws.Compute(g, q.data());
    const Model scaled = s.ScaledModel(g);
    const std::vector<Vector3> x = MarkersByMotidKinematics(scaled, s.ScaledMarkers(g), q);
    for (int m = 0; m < s.num_markers(); ++m)
      EXPECT_LT((ws.marker(m) - x[m]).norm(), 1e-12) << "seed " << seed << " marker " << m;
  }
}

TEST(SkeletonTest, ScaledModelScalesCentresOfMassOnly) {
  const Skeleton s = RandomSkeleton(4);
  const SkeletonGeometry g = RandomGeometry(s, 5);
  const Model scaled = s.ScaledModel(g);
  for (int i = 0; i < s.num_links(); ++i) {
    const SpatialInertia& a = s.model().link(i).inertia;
    const SpatialInertia& b = scaled.link(i).inertia;
    EXPECT_DOUBLE_EQ(a.mass(), b.mass());
    if (a.mass() > 0.0) {
      EXPECT_LT((b.com() - g.scale[i].cwiseProduct(a.com())).norm(), 1e-12);
      EXPECT_LT((b.inertia_com() - a.inertia_com()).norm(), 1e-12);
    }
  }
}

TEST(SkeletonTest, JacobiansMatchCentralDifferences) {
  for (std::uint64_t seed : {7u, 8u, 9u}) {
    const Skeleton s = RandomSkeleton(seed);
    const SkeletonGeometry base = RandomGeometry(s, seed + 20);
    const std::vector<GeometryParameter> params = AllParameters(s);
    const VectorX g0 = Skeleton::ExtractParameters(params, base);
    const VectorX q0 = testing::RandomState(s.model(), seed).q;
    SkeletonWorkspace ws(s);
    ws.Compute(base, q0.data());
    for (int m = 0; m < s.num_markers(); ++m) {
      const auto marker_q = [&](const VectorX& q) {
        SkeletonWorkspace w(s);
        w.Compute(base, q.data());
        return VectorX(w.marker(m));
      };
      const auto marker_g = [&](const VectorX& g) {
        const SkeletonGeometry geo = Skeleton::ApplyParameters(params, g, base);
        SkeletonWorkspace w(s);
        w.Compute(geo, q0.data());
        return VectorX(w.marker(m));
      };
      Eigen::Matrix<double, 3, Eigen::Dynamic> Jq(3, s.nv()), Jg(3, params.size());
      ws.MarkerJacobianQ(m, Jq);
      ws.MarkerJacobianGeometry(m, params, Jg);
      EXPECT_LT(testing::MaxError(Jq, testing::CentralDifference(marker_q, q0)), 1e-8)
          << "seed " << seed << " marker " << m;
      EXPECT_LT(testing::MaxError(Jg, testing::CentralDifference(marker_g, g0)), 1e-8)
          << "seed " << seed << " marker " << m;
    }
  }
}

TEST(SkeletonTest, FrameResidualJacobiansMatchCentralDifferences) {
  const Model model = ReadUrdf(kUrdf);
  const MarkerSet markers = ReadMarkerSet(kMarkers);
  const Skeleton s(model, markers);
  CalibrationOptions options;
  options.parameters = AllParameters(s);
  options.objective = IkObjective::FromModel(s);
  for (int m = 0; m < s.num_markers(); ++m) options.objective.marker_weights[m] = 0.5 + m % 3;
  options.objective.tasks = {{10, 0.1, 1000.0}, {22, 0.0, 4.0}};
  const SkeletonGeometry base = RandomGeometry(s, 3);
  const VectorX g = Skeleton::ExtractParameters(options.parameters, base);
  const VectorX q = testing::RandomState(model, 11, 0.5, 1.0).q;
  VectorX y = VectorX::Zero(3 * s.num_markers());
  y[6] = std::numeric_limits<double>::quiet_NaN();  // marker 2 missing
  VectorX r;
  MatrixX Jq, Jg;
  EvaluateFrameResidual(s, base, options, y, q, g, &r, &Jq, &Jg);
  EXPECT_EQ(r.size(), 3 * (s.num_markers() - 1) + 2);
  const auto fq = [&](const VectorX& x) {
    VectorX out;
    MatrixX a, b;
    EvaluateFrameResidual(s, base, options, y, x, g, &out, &a, &b);
    return out;
  };
  const auto fg = [&](const VectorX& x) {
    VectorX out;
    MatrixX a, b;
    EvaluateFrameResidual(s, base, options, y, q, x, &out, &a, &b);
    return out;
  };
  EXPECT_LT(testing::MaxError(Jq, testing::CentralDifference(fq, q)), 1e-7);
  EXPECT_LT(testing::MaxError(Jg, testing::CentralDifference(fg, g)), 1e-7);
}

TEST(SkeletonTest, UnknownMarkerLinkThrows) {
  MarkerSet markers;
  markers.markers.push_back({"a", "no_such_link", Vector3::Zero(), 1.0, false});
  EXPECT_THROW(Skeleton(MakeSerialRevoluteChain(2), markers), Error);
}

}  // namespace
}  // namespace motid
