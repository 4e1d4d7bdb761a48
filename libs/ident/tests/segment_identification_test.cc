// Segment parameters from the base-link dynamics on simulated ground truth: a humanoid with known
// inertias performs a smooth multi-sine trial, its feet receive exactly the root wrench its own
// dynamics needs, and noise is added to the kinematics (q, qd, qdd) and to the wrenches. What the
// root rows determine is recovered; what they cannot determine is shown to lie in the null space
// of the stacked root rows (a point mass at a joint centre moving between the two segments).
#include "motid/ident/segment_identification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/ident/consistent.h"
#include "motid/ident/regressor.h"
#include "motid/model/builders.h"

namespace motid {
namespace {

struct Noise {
  double q = 0.0, qd = 0.0, qdd = 0.0;  // [rad, rad/s, rad/s^2] (and m for the root position)
  double force = 0.0, moment = 0.0;     // [N, N m]
};

// A trial of `count` frames at 100 Hz: every coordinate a sum of three sines with random
// amplitudes and phases (root translation small), analytic qd and qdd. The loads are the root
// wrench of the true model, 60/40 over the two feet at their origins (world frame), computed from
// the noiseless motion; the returned frames carry the noisy kinematics and the noisy wrenches.
std::vector<SegmentFrame> SimulatedTrial(const Model& model, int count, const Noise& noise,
                                         unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const int nv = model.nv();
  const double w0 = 2.0 * M_PI * 0.4;
  MatrixX amp(nv, 3), phase(nv, 3);
  for (int j = 0; j < nv; ++j)
    for (int k = 0; k < 3; ++k) {
      amp(j, k) = (j < 3 ? 0.05 : 0.5) * u(rng) / (k + 1);
      phase(j, k) = M_PI * u(rng);
    }
  const int foot_l = model.FindLink("left_leg_link6"), foot_r = model.FindLink("right_leg_link6");
  std::vector<SegmentFrame> frames;
  Data d(model);
  for (int f = 0; f < count; ++f) {
    const double t = 0.01 * f;
    SegmentFrame fr;
    fr.q = fr.qd = fr.qdd = VectorX::Zero(nv);
    for (int j = 0; j < nv; ++j)
      for (int k = 0; k < 3; ++k) {
        const double w = w0 * (k + 1 + 0.37 * (j % 5)), a = amp(j, k), s = w * t + phase(j, k);
        fr.q[j] += a * std::sin(s);
        fr.qd[j] += a * w * std::cos(s);
        fr.qdd[j] -= a * w * w * std::sin(s);
      }
    fr.q[2] += 0.95;
    const VectorX tau = ComputeInverseDynamics(model, fr.q, fr.qd, fr.qdd, {}, &d);
    ComputeForwardKinematics(model, fr.q, fr.qd, fr.qdd, &d);
    const Transform A = d.pose[0];
    Vector3 force = A.R * tau.head<3>(), moment = A.R * tau.segment<3>(3);  // about the root
    force += noise.force * Vector3(n(rng), n(rng), n(rng));
    moment += noise.moment * Vector3(n(rng), n(rng), n(rng));
    const Vector3 pl = d.pose[foot_l].p, pr = d.pose[foot_r].p;
    ExternalWrench wl, wr;
    wl.link = foot_l;
    wl.point = pl;
    wl.force = 0.6 * force;
    wl.moment = 0.6 * (moment - (pl - A.p).cross(force));
    wr.link = foot_r;
    wr.point = pr;
    wr.force = 0.4 * force;
    wr.moment = 0.4 * (moment - (pr - A.p).cross(force));
    fr.loads = {wl, wr};
    for (int j = 0; j < nv; ++j) {
      fr.q[j] += noise.q * n(rng);
      fr.qd[j] += noise.qd * n(rng);
      fr.qdd[j] += noise.qdd * n(rng);
    }
    frames.push_back(std::move(fr));
  }
  return frames;
}

// The scaled-model stand-in: every link's log-Cholesky parameters perturbed (15 % scale).
VectorX PerturbedPrior(const Model& model, unsigned seed) {
  return PerturbedParameters(StandardParameters(model, RegressorOptions{}), 0.15, seed);
}

// The whole-body first moment M c at q in the root frame as rows d_x, d_y, d_z (3 x p):
// M c = sum_i m_i p_i + R_i h_i, with (p_i, R_i) the link's pose in the root frame.
Eigen::Matrix<double, 3, Eigen::Dynamic> FirstMomentRows(const Model& model, const VectorX& q) {
  Data d(model);
  const VectorX zero = VectorX::Zero(model.nv());
  ComputeForwardKinematics(model, q, zero, zero, &d);
  const Transform A0 = d.pose[0];
  Eigen::Matrix<double, 3, Eigen::Dynamic> D =
      Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 10 * model.num_links());
  for (int i = 0; i < model.num_links(); ++i) {
    const Matrix3 R = A0.R.transpose() * d.pose[i].R;
    D.col(10 * i) = A0.R.transpose() * (d.pose[i].p - A0.p);
    D.block<3, 3>(0, 10 * i + 1) = R;
  }
  return D;
}

// Projection onto the row space of the base-parameter map: what the data determine.
MatrixX RowSpaceProjector(const BaseParameters& base) {
  const MatrixX& K = base.K;
  return K.transpose() * (K * K.transpose()).ldlt().solve(K);
}

double TotalMass(const VectorX& phi) { return SegmentMasses(phi).sum(); }

const Noise kNoise = [] {
  Noise n;
  n.q = 0.002;
  n.qd = 0.01;
  n.qdd = 0.1;
  n.force = 3.0;
  n.moment = 1.0;
  return n;
}();

TEST(SegmentIdentification, RootEquationsHoldForTheTrueParameters) {
  const Model model = MakeHumanoid();
  const std::vector<SegmentFrame> frames = SimulatedTrial(model, 20, Noise{}, 3u);
  const VectorX phi = StandardParameters(model, RegressorOptions{});
  MatrixX W;
  VectorX b;
  StackRootEquations(model, frames, &W, &b);
  EXPECT_LT((W * phi - b).norm(), 1e-9 * b.norm());
  // And a wrong mass breaks them.
  VectorX wrong = phi;
  wrong[0] += 1.0;
  EXPECT_GT((W * wrong - b).norm(), 1.0);
}

// Why single segment masses are not identifiable: for every joint, a point mass at the child's
// frame origin (on the joint's axis, fixed in both links) moved from the child to the parent
// leaves every root wrench unchanged, so it is a null vector of the stacked root rows; every
// segment mass has such a component. The total mass and the whole-body centre of mass are
// identifiable combinations.
TEST(SegmentIdentification, NullSpaceExplainsTheUnidentifiableMasses) {
  const Model model = MakeHumanoid();
  const std::vector<SegmentFrame> frames = SimulatedTrial(model, 400, Noise{}, 5u);
  MatrixX W;
  VectorX b;
  StackRootEquations(model, frames, &W, &b);
  const int p = static_cast<int>(W.cols());
  for (int i = 1; i < model.num_links(); ++i) {
    const int parent = model.link(i).parent;
    const Vector3 c = model.link(i).placement.p;  // child origin in the parent frame (q = 0)
    VectorX delta = VectorX::Zero(p);
    delta[10 * i] = 1.0;  // +1 kg at the child origin: m = 1, h = 0, Io = 0
    Vector10 point;       // -1 kg at the same place in the parent frame
    point << 1.0, c, c.squaredNorm() - c.x() * c.x(), -c.x() * c.y(), -c.x() * c.z(),
        c.squaredNorm() - c.y() * c.y(), -c.y() * c.z(), c.squaredNorm() - c.z() * c.z();
    delta.segment<10>(10 * parent) -= point;
    EXPECT_LT((W * delta).norm(), 1e-9 * W.norm()) << model.link(i).name;
  }
  SegmentIdentificationOptions o;
  o.prior_weight = 1e-6;
  const SegmentIdentificationResult r =
      IdentifySegmentParameters(model, frames, StandardParameters(model, {}), o);
  EXPECT_LT(r.base.rank(), p);
  for (int i = 0; i < model.num_links(); ++i) {
    EXPECT_FALSE(r.identifiable[10 * i]) << model.link(i).name << ".m";
    EXPECT_TRUE(std::isinf(r.sigma_percent[10 * i]));
  }
  VectorX total = VectorX::Zero(p);
  for (int i = 0; i < model.num_links(); ++i) total[10 * i] = 1.0;
  EXPECT_TRUE(IsIdentifiableCombination(r.base, total));
  for (int f : {0, 150, 399}) {
    const Eigen::Matrix<double, 3, Eigen::Dynamic> D = FirstMomentRows(model, frames[f].q);
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(IsIdentifiableCombination(r.base, D.row(k).transpose())) << f << " " << k;
  }
  int identified = 0;
  for (bool k : r.identifiable) identified += k;
  std::cout << "root rows: " << r.base.rank() << " base parameters of " << p << "; " << identified
            << " standard parameters identifiable on their own, " << r.unidentifiable.size()
            << " not\n";
}

// A generic prior (every parameter off by about 15 %) and the measured body mass: the total mass
// and the whole-body centre of mass come out within 2 % and 5 mm, the root equations are
// explained down to the noise, every link is physically consistent, and what the data determine
// (the row-space part of the parameters) is close to the truth while the rest stays at the prior.
TEST(SegmentIdentification, RecoversWhatTheRootRowsDetermine) {
  const Model model = MakeHumanoid();
  const VectorX truth = StandardParameters(model, RegressorOptions{});
  const VectorX prior = PerturbedPrior(model, 7u);
  const std::vector<SegmentFrame> frames = SimulatedTrial(model, 400, kNoise, 11u);
  SegmentIdentificationOptions o;
  o.body_mass = TotalMass(truth);
  const SegmentIdentificationResult r = IdentifySegmentParameters(model, frames, prior, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(TotalMass(r.phi), TotalMass(truth), 0.02 * TotalMass(truth));
  double com_error = 0.0, com_error_prior = 0.0;
  for (const SegmentFrame& f : frames) {
    const Eigen::Matrix<double, 3, Eigen::Dynamic> D = FirstMomentRows(model, f.q);
    const Vector3 c_true = D * truth / TotalMass(truth);
    com_error = std::max(com_error, (D * r.phi / TotalMass(r.phi) - c_true).norm());
    com_error_prior = std::max(com_error_prior, (D * prior / TotalMass(prior) - c_true).norm());
  }
  EXPECT_LT(com_error, 0.005);
  for (int i = 0; i < model.num_links(); ++i)
    EXPECT_TRUE(IsPhysicallyConsistent(r.phi.segment<10>(10 * i))) << model.link(i).name;
  const MatrixX P = RowSpaceProjector(r.base);
  const double err = (P * (r.phi - truth)).norm(), err_prior = (P * (prior - truth)).norm();
  EXPECT_LT(err, 0.2 * err_prior);
  EXPECT_LT(r.residual_rms_estimate, 0.1 * r.residual_rms_prior);
  std::cout << "generic prior: total mass " << TotalMass(prior) << " -> " << TotalMass(r.phi)
            << " kg (truth " << TotalMass(truth) << "), whole-body COM error "
            << 1e3 * com_error_prior << " -> " << 1e3 * com_error << " mm, row-space error "
            << err_prior << " -> " << err << ", root residual RMS " << r.residual_rms_prior
            << " -> " << r.residual_rms_estimate
            << (r.used_consistent_fit ? " (consistent fit)" : " (linear optimum consistent)")
            << "\n";
}

// Mirror images of point-mass sets: the parameters of the mirrored set are M phi.
TEST(SegmentIdentification, MirrorMapMatchesMirroredPointMasses) {
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int axis = 0; axis < 3; ++axis) {
    Vector10 phi = Vector10::Zero(), mirrored = Vector10::Zero();
    for (int k = 0; k < 5; ++k) {
      const double mass = 1.0 + u(rng);
      Vector3 r(u(rng), u(rng), u(rng)), s = r;
      s[axis] = -s[axis];
      for (const auto& [x, out] : {std::pair<Vector3, Vector10*>{r, &phi}, {s, &mirrored}}) {
        const Matrix3 I = mass * (x.squaredNorm() * Matrix3::Identity() - x * x.transpose());
        Vector10 add;
        add << mass, mass * x, I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2);
        *out += add;
      }
    }
    EXPECT_LT((MirrorParameterMap(axis) * phi - mirrored).norm(), 1e-12) << axis;
  }
}

// Left/right symmetry ties the sides: with it the two legs come out as mirror images.
TEST(SegmentIdentification, SymmetryTiesTheSides) {
  const Model model = MakeHumanoid();
  const VectorX truth = StandardParameters(model, RegressorOptions{});
  const std::vector<SegmentFrame> frames = SimulatedTrial(model, 300, kNoise, 19u);
  SegmentIdentificationOptions o;
  o.body_mass = TotalMass(truth);
  o.mirror_axis = 1;  // the humanoid's lateral axis is y
  for (int k = 1; k <= 6; ++k)
    o.symmetric_pairs.emplace_back("left_leg_link" + std::to_string(k),
                                   "right_leg_link" + std::to_string(k));
  const VectorX prior = PerturbedPrior(model, 23u);
  const SegmentIdentificationResult with = IdentifySegmentParameters(model, frames, prior, o);
  o.symmetric_pairs.clear();
  const SegmentIdentificationResult without = IdentifySegmentParameters(model, frames, prior, o);
  const Eigen::Matrix<double, 10, 10> M = MirrorParameterMap(1);
  double gap_with = 0.0, gap_without = 0.0;
  for (int k = 1; k <= 6; ++k) {
    const int l = model.FindLink("left_leg_link" + std::to_string(k)),
              r = model.FindLink("right_leg_link" + std::to_string(k));
    auto gap = [&](const VectorX& phi) {
      return (phi.segment<10>(10 * l) - M * phi.segment<10>(10 * r)).norm();
    };
    gap_with = std::max(gap_with, gap(with.phi));
    gap_without = std::max(gap_without, gap(without.phi));
  }
  EXPECT_LT(gap_with, 0.01 * gap_without);
  EXPECT_NEAR(TotalMass(with.phi), TotalMass(truth), 0.02 * TotalMass(truth));
}

TEST(SegmentIdentification, RejectsBadInput) {
  const Model model = MakeHumanoid();
  const VectorX phi = StandardParameters(model, RegressorOptions{});
  const std::vector<SegmentFrame> frames = SimulatedTrial(model, 3, Noise{}, 1u);
  SegmentIdentificationOptions o;
  o.symmetric_pairs = {{"nope", "also_nope"}};
  EXPECT_THROW(IdentifySegmentParameters(model, frames, phi, o), Error);
  o = {};
  o.body_mass = -1.0;
  EXPECT_THROW(IdentifySegmentParameters(model, frames, phi, o), Error);
  o = {};
  o.prior_weight = std::nan("");
  EXPECT_THROW(IdentifySegmentParameters(model, frames, phi, o), Error);
  EXPECT_THROW(IdentifySegmentParameters(model, frames, phi.head(10), {}), Error);
  EXPECT_THROW(IdentifySegmentParameters(model, {frames[0]}, phi, {}), Error);
  std::vector<SegmentFrame> bad = frames;
  bad[1].q[4] = std::nan("");
  EXPECT_THROW(IdentifySegmentParameters(model, bad, phi, {}), Error);
  bad = frames;
  bad[1].qd.resize(3);
  EXPECT_THROW(IdentifySegmentParameters(model, bad, phi, {}), Error);
  const Model fixed_base = MakeSerialRevoluteChain(4, 1);
  SegmentFrame f;
  f.q = f.qd = f.qdd = VectorX::Zero(4);
  EXPECT_THROW(IdentifySegmentParameters(fixed_base, {f, f}, VectorX::Zero(40), {}), Error);
}

}  // namespace
}  // namespace motid
