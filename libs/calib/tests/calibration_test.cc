// Simulated ground truth: a skeleton with perturbed geometry moves through known poses; markers
// are synthesised with noise and gaps, and calibration and inverse kinematics must recover the
// geometry and the joint angles within the tolerances stated in docs/calibration.md.
#include "motid/calib/calibration.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "motid/calib/inverse_kinematics.h"
#include "motid/calib/skeleton.h"
#include "motid/core/error.h"
#include "motid/io/marker_set.h"
#include "motid/model/urdf.h"
#include "motid/spatial/so3.h"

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

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kUrdf = std::string(MOTID_DATA_DIR) + "/models/gait2354.urdf";
const std::string kMarkers = std::string(MOTID_DATA_DIR) + "/models/gait2354_markers.yaml";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Trial {
  MatrixX q;         // F x nv, true coordinates
  MatrixX measured;  // F x 3M
};

// Poses over a range of motion (every joint moves, as in a functional calibration trial).
MatrixX RandomPoses(const Model& model, int frames, std::uint64_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixX q = MatrixX::Zero(frames, model.nv());
  for (int f = 0; f < frames; ++f) {
    for (const Link& link : model.links()) {
      const int v = link.idx_v;
      switch (TypeOf(link.joint)) {
        case JointType::kFree:
          q.row(f).segment<3>(v) = Vector3(0.3 * u(rng), 0.9 + 0.05 * u(rng), 0.3 * u(rng));
          q.row(f).segment<3>(v + 3) = 0.3 * Vector3(u(rng), u(rng), u(rng));
          break;
        case JointType::kSpherical:
          q.row(f).segment<3>(v) = 0.5 * Vector3(u(rng), u(rng), u(rng));
          break;
        case JointType::kRevolute: {
          const double lo = std::max(link.limits.lower, -1.2),
                       hi = std::min(link.limits.upper, 0.3);
          q(f, v) = lo + (hi - lo) * 0.5 * (1.0 + u(rng));
          if (link.name.rfind("toes", 0) == 0) q(f, v) = 0.0;  // no markers on the toes
          break;
        }
        default:
          break;
      }
    }
  }
  return q;
}

Trial Synthesise(const Skeleton& s, const SkeletonGeometry& truth, const MatrixX& q, double noise,
                 double gap_fraction, std::uint64_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Trial t{q, MatrixX(q.rows(), 3 * s.num_markers())};
  SkeletonWorkspace ws(s);
  for (int f = 0; f < q.rows(); ++f) {
    const VectorX qf = q.row(f).transpose();
    ws.Compute(truth, qf.data());
    for (int m = 0; m < s.num_markers(); ++m) {
      const bool gap = u(rng) < gap_fraction;
      for (int a = 0; a < 3; ++a) t.measured(f, 3 * m + a) = gap ? kNaN : ws.marker(m)[a] + n(rng);
    }
  }
  return t;
}

class CalibrationTest : public ::testing::Test {
 protected:
  CalibrationTest() : skeleton_(ReadUrdf(kUrdf), ReadMarkerSet(kMarkers)) {}

  int LinkIndex(const std::string& name) const { return skeleton_.model().FindLink(name); }
  int Coordinate(const std::string& joint) const {
    return skeleton_.model().link(skeleton_.model().FindJoint(joint)).idx_v;
  }

  // Truth: segment scales 0.9 - 1.12, every marker moved by up to 15 mm per axis.
  SkeletonGeometry PerturbedGeometry(std::uint64_t seed) const {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    SkeletonGeometry g = SkeletonGeometry::Nominal(skeleton_.num_links(), skeleton_.num_markers());
    for (const char* name : {"pelvis", "femur_r", "femur_l", "tibia_r", "tibia_l"})
      g.scale[LinkIndex(name)].setConstant(1.01 + 0.11 * u(rng));
    for (auto& e : g.marker_offset) e = 0.015 * Vector3(u(rng), u(rng), u(rng));
    return g;
  }

  std::vector<GeometryParameter> FreeParameters() const {
    std::vector<GeometryParameter> params;
    for (const char* name : {"pelvis", "femur_r", "femur_l", "tibia_r", "tibia_l"})
      params.push_back(Param(GeometryParameterKind::kScale, LinkIndex(name), -1, 0.7, 1.4, 0.3,
                             std::string("scale:") + name));
    for (int m = 0; m < skeleton_.num_markers(); ++m)
      for (int a = 0; a < 3; ++a)
        params.push_back(Param(GeometryParameterKind::kMarkerOffset, m, a, -0.05, 0.05, 0.02,
                               skeleton_.markers().markers[m].name + ":" + std::to_string(a)));
    return params;
  }

  IkObjective Objective() const {
    IkObjective obj = IkObjective::FromModel(skeleton_);
    obj.tasks = {{Coordinate("mtp_angle_r"), 0.0, 1000.0},
                 {Coordinate("mtp_angle_l"), 0.0, 1000.0}};
    return obj;
  }

  // Largest error of the 1-DOF angles and of the rotation angles of spherical joints [rad].
  double MaxAngleError(const MatrixX& estimated, const MatrixX& truth,
                       bool skip_leaves = false) const {
    double worst = 0.0;
    const Model& model = skeleton_.model();
    for (int f = 0; f < truth.rows(); ++f)
      for (const Link& link : model.links()) {
        // Leaf bodies (torso, calcaneus) turn with their markers' offsets about the joint: their
        // angles are known only through the offsets' prior (docs/calibration.md).
        if (skip_leaves && (link.name == "torso" || link.name.rfind("calcn", 0) == 0 ||
                            link.name.rfind("toes", 0) == 0))
          continue;
        const int v = link.idx_v;
        const JointType type = TypeOf(link.joint);
        if (type == JointType::kRevolute) {
          worst = std::max(worst, std::abs(estimated(f, v) - truth(f, v)));
        } else if (type == JointType::kSpherical || type == JointType::kFree) {
          const int r = v + (type == JointType::kFree ? 3 : 0);
          const Matrix3 Re = ExpSO3(estimated.row(f).segment<3>(r).transpose());
          const Matrix3 Rt = ExpSO3(truth.row(f).segment<3>(r).transpose());
          worst = std::max(worst, LogSO3(Re.transpose() * Rt).norm());
        }
      }
    return worst;
  }

  Skeleton skeleton_;
};

TEST_F(CalibrationTest, RecoversGeometryAndAnglesFromNoisyMarkersWithGaps) {
  const SkeletonGeometry truth = PerturbedGeometry(21);
  const MatrixX q_true = RandomPoses(skeleton_.model(), 40, 22);
  // 1 mm noise, 5 % of the samples missing.
  const Trial trial = Synthesise(skeleton_, truth, q_true, 0.001, 0.05, 23);

  const SkeletonGeometry nominal =
      SkeletonGeometry::Nominal(skeleton_.num_links(), skeleton_.num_markers());
  CalibrationOptions options;
  options.parameters = FreeParameters();
  options.objective = Objective();
  IkOptions ik;
  ik.chunk_frames = 1;  // each frame from its own initial pose: the poses are unrelated
  const IkResult start = SolveIkTrial(skeleton_, nominal, options.objective, ik, trial.measured);
  const CalibrationResult result = Calibrate(skeleton_, nominal, trial.measured, start.q, options);
  EXPECT_TRUE(result.converged) << result.report;

  // Stated tolerances: scales 1 %, marker offsets 3 mm RMS, angles 1.5 deg (bodies with
  // children), and the fit residual at the noise level.
  for (const char* name : {"pelvis", "femur_r", "femur_l", "tibia_r", "tibia_l"})
    EXPECT_NEAR(result.geometry.scale[LinkIndex(name)][0], truth.scale[LinkIndex(name)][0], 0.01)
        << name;
  double sq = 0.0;
  for (int m = 0; m < skeleton_.num_markers(); ++m)
    sq += (skeleton_.ScaledMarkers(result.geometry).markers[m].offset -
           skeleton_.ScaledMarkers(truth).markers[m].offset)
              .squaredNorm();
  EXPECT_LT(std::sqrt(sq / skeleton_.num_markers()), 0.003);
  EXPECT_LT(MaxAngleError(result.q, q_true, true), 1.5 * kDeg);
  EXPECT_LT(MaxAngleError(start.q, q_true, true), 60 * kDeg);  // the start was far off

  // Inverse kinematics of new poses with the calibrated model.
  const MatrixX q_new = RandomPoses(skeleton_.model(), 10, 24);
  const Trial test = Synthesise(skeleton_, truth, q_new, 0.001, 0.05, 25);
  const IkResult ik_result =
      SolveIkTrial(skeleton_, result.geometry, options.objective, ik, test.measured);
  EXPECT_LT(MaxAngleError(ik_result.q, q_new, true), 2.0 * kDeg);
  const double rms = std::sqrt(ik_result.marker_error.array()
                                   .isNaN()
                                   .select(0.0, ik_result.marker_error.array().square())
                                   .sum() /
                               (ik_result.marker_error.array().isNaN() == false).count());
  EXPECT_LT(rms, 0.003);
}

TEST_F(CalibrationTest, InverseKinematicsIsExactOnExactMarkers) {
  const SkeletonGeometry truth = PerturbedGeometry(31);
  // A smooth motion: warm starts from the previous frame.
  MatrixX q = MatrixX::Zero(60, skeleton_.nv());
  const MatrixX a = RandomPoses(skeleton_.model(), 2, 32);
  for (int f = 0; f < q.rows(); ++f) {
    const double s = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * f / q.rows());
    q.row(f) = (1.0 - s) * a.row(0) + s * a.row(1);
  }
  const Trial trial = Synthesise(skeleton_, truth, q, 0.0, 0.0, 33);
  IkOptions ik;
  ik.chunk_frames = 16;
  ik.threads = 2;
  const IkResult r = SolveIkTrial(skeleton_, truth, Objective(), ik, trial.measured);
  EXPECT_LT(MaxAngleError(r.q, q), 1e-6);
  EXPECT_LT(r.marker_error.maxCoeff(), 1e-8);
  EXPECT_LT(r.iterations.tail(10).maxCoeff(), 20);
  for (const auto& bodies : r.underdetermined_bodies) EXPECT_TRUE(bodies.empty());
}

TEST_F(CalibrationTest, FrameSolutionMatchesCeresOnTheSameObjective) {
  const SkeletonGeometry truth = PerturbedGeometry(41);
  const MatrixX q = RandomPoses(skeleton_.model(), 3, 42);
  const Trial trial = Synthesise(skeleton_, truth, q, 0.004, 0.1, 43);
  IkObjective obj = Objective();
  for (int m = 0; m < skeleton_.num_markers(); ++m) obj.marker_weights[m] = 1.0 + (m % 4);
  IkOptions ik;
  ik.chunk_frames = 1;
  ik.max_iterations = 200;
  const IkResult mine = SolveIkTrial(skeleton_, truth, obj, ik, trial.measured);
  CalibrationOptions options;
  options.objective = obj;
  const CalibrationResult ceres_result =
      Calibrate(skeleton_, truth, trial.measured, mine.q, options);
  // Ceres' cost is half the objective; starting from our solution it finds nothing better.
  EXPECT_NEAR(2.0 * ceres_result.final_cost, mine.cost.sum(), 1e-9 * mine.cost.sum());
  EXPECT_LT((ceres_result.q - mine.q).lpNorm<Eigen::Infinity>(), 1e-5);
}

TEST_F(CalibrationTest, PerFrameWeightsActAsTheirMarkers) {
  // A weight of 0 in one frame leaves that sample out exactly as a gap does.
  const SkeletonGeometry truth = PerturbedGeometry(71);
  const MatrixX q = RandomPoses(skeleton_.model(), 4, 72);
  const Trial trial = Synthesise(skeleton_, truth, q, 0.003, 0.0, 73);
  CalibrationOptions options;
  options.objective = Objective();
  for (const char* name : {"pelvis", "femur_r", "tibia_r"})
    options.parameters.push_back(
        Param(GeometryParameterKind::kScale, LinkIndex(name), -1, 0.7, 1.4, 0.2, name));
  IkOptions ik;
  ik.chunk_frames = 1;
  const MatrixX q_start = SolveIkTrial(skeleton_, truth, options.objective, ik, trial.measured).q;
  const int m = skeleton_.markers().Find("R.Knee.Lat");
  options.frame_marker_weights =
      MatrixX::Ones(trial.measured.rows(), skeleton_.num_markers()) * 2.0;
  options.frame_marker_weights(2, m) = 0.0;
  const CalibrationResult weighted = Calibrate(
      skeleton_, SkeletonGeometry::Nominal(skeleton_.num_links(), skeleton_.num_markers()),
      trial.measured, q_start, options);
  MatrixX gapped = trial.measured;
  gapped.block(2, 3 * m, 1, 3).setConstant(kNaN);
  options.frame_marker_weights.resize(0, 0);
  options.objective.marker_weights *= 2.0;
  const CalibrationResult gap = Calibrate(
      skeleton_, SkeletonGeometry::Nominal(skeleton_.num_links(), skeleton_.num_markers()), gapped,
      q_start, options);
  EXPECT_NEAR(weighted.final_cost, gap.final_cost, 1e-12);
  EXPECT_LT((weighted.g - gap.g).lpNorm<Eigen::Infinity>(), 1e-8);
  options.frame_marker_weights = MatrixX::Ones(2, 2);
  EXPECT_THROW(Calibrate(skeleton_, truth, trial.measured, q_start, options), Error);
}

TEST_F(CalibrationTest, RobustLossResistsASwappedMarker) {
  const SkeletonGeometry truth = PerturbedGeometry(51);
  const MatrixX q = RandomPoses(skeleton_.model(), 1, 52);
  Trial trial = Synthesise(skeleton_, truth, q, 0.0, 0.0, 53);
  // Swap the heel markers of the two feet, as a labelling error would (a swap of two markers of
  // one body would leave the plain least-squares optimum in place: its gradient vanishes there).
  const int a = skeleton_.markers().Find("R.Heel");
  const int b = skeleton_.markers().Find("L.Heel");
  for (int k = 0; k < 3; ++k) std::swap(trial.measured(0, 3 * a + k), trial.measured(0, 3 * b + k));
  IkOptions ik;
  ik.max_iterations = 200;
  IkObjective obj = Objective();
  const IkResult pr = SolveIkTrial(skeleton_, truth, obj, ik, trial.measured);
  const double plain = MaxAngleError(pr.q, q);
  obj.robust_scale = 0.005;
  const double robust = MaxAngleError(SolveIkTrial(skeleton_, truth, obj, ik, trial.measured).q, q);
  EXPECT_GT(plain, 3.0 * kDeg);
  EXPECT_LT(robust, 0.5 * kDeg);
}

TEST_F(CalibrationTest, ReportsBodiesWithTooFewMarkers) {
  const SkeletonGeometry truth = PerturbedGeometry(61);
  const MatrixX q = RandomPoses(skeleton_.model(), 2, 62);
  Trial trial = Synthesise(skeleton_, truth, q, 0.0, 0.0, 63);
  // Every marker below the right knee is lost in frame 1: the tibia, and the talus and the
  // calcaneus placed through it, are reported; the femur keeps its own markers.
  for (int m = 0; m < skeleton_.num_markers(); ++m) {
    const std::string& link = skeleton_.markers().markers[m].link;
    if (link == "tibia_r" || link == "calcn_r")
      trial.measured.block(1, 3 * m, 1, 3).setConstant(kNaN);
  }
  const IkResult r = SolveIkTrial(skeleton_, truth, Objective(), IkOptions{}, trial.measured);
  EXPECT_TRUE(r.underdetermined_bodies[0].empty());
  EXPECT_EQ(r.underdetermined_bodies[1],
            (std::vector<std::string>{"tibia_r", "talus_r", "calcn_r"}));
  EXPECT_TRUE(std::isnan(r.marker_error(1, skeleton_.markers().Find("R.Heel"))));
  EXPECT_TRUE(std::isfinite(r.marker_error(1, skeleton_.markers().Find("R.Knee.Lat"))));
}

TEST_F(CalibrationTest, InvalidOptionsAreRejected) {
  CalibrationOptions options;
  options.objective = Objective();
  options.parameters.push_back(Param(GeometryParameterKind::kJointOffset, 0, 0));
  std::string why;
  EXPECT_FALSE(options.IsValid(skeleton_, &why));
  EXPECT_NE(why.find("root"), std::string::npos);
  options.parameters = {Param(GeometryParameterKind::kScale, 1, -1, 1.1, 1.4)};
  EXPECT_FALSE(options.IsValid(skeleton_, &why));
  options.parameters = {};
  options.objective.marker_weights[0] = -1.0;
  EXPECT_FALSE(options.IsValid(skeleton_, &why));
  EXPECT_NE(why.find("Sternum"), std::string::npos);
}

}  // namespace
}  // namespace motid
