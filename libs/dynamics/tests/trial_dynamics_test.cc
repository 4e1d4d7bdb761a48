#include "motid/dynamics/trial_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "motid/cmtm/external_wrenches.h"
#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"

namespace motid {
namespace {

// q(t) = a + b sin(w t + c) per coordinate, and its derivatives.
struct Motion {
  VectorX a, b, c;
  double w = 2.0;
  void At(double t, VectorX* q, VectorX* qd, VectorX* qdd) const {
    *q = a + b.cwiseProduct((w * t + c.array()).sin().matrix());
    *qd = w * b.cwiseProduct((w * t + c.array()).cos().matrix());
    *qdd = -w * w * b.cwiseProduct((w * t + c.array()).sin().matrix());
  }
};

Motion RandomMotion(int nv) {
  Motion m;
  m.a = 0.3 * VectorX::Random(nv);
  m.b = 0.4 * VectorX::Random(nv);
  m.c = VectorX::Random(nv);
  return m;
}

ModelCoordinates Names(const Model& model) {
  ModelCoordinates n;
  for (int v = 0; v < model.nv(); ++v)
    n.names.push_back(std::string("c").append(std::to_string(v)));
  n.default_q = VectorX::Zero(model.nv());
  return n;
}

TimeTable Sample(const Motion& m, const ModelCoordinates& names, int rows, double rate,
                 bool degrees, const std::vector<bool>& rotational) {
  TimeTable t;
  t.labels = names.names;
  t.time = VectorX::LinSpaced(rows, 0.0, (rows - 1) / rate);
  t.values.resize(rows, static_cast<Eigen::Index>(names.names.size()));
  t.in_degrees = degrees;
  VectorX q, qd, qdd;
  for (int i = 0; i < rows; ++i) {
    m.At(t.time[i], &q, &qd, &qdd);
    for (int v = 0; v < q.size(); ++v)
      t.values(i, v) =
          q[v] * (degrees && rotational[static_cast<std::size_t>(v)] ? 180.0 / M_PI : 1.0);
  }
  return t;
}

TEST(TrialDynamics, MatchesInverseDynamicsOfTheSampledMotion) {
  const Model model = MakeRandomTree(7, 5, {.free_base = true, .allow_coupled = true});
  const ModelCoordinates names = Names(model);
  const Motion m = RandomMotion(model.nv());
  std::vector<bool> rot;
  for (int v = 0; v < model.nv(); ++v)
    rot.push_back(IsRotationalCoordinate(model, v, names.default_q));
  // The free base: translations then rotations.
  for (int v = 0; v < 3; ++v) EXPECT_FALSE(rot[v]);
  for (int v = 3; v < 6; ++v) EXPECT_TRUE(rot[v]);
  const TimeTable table = Sample(m, names, 401, 200.0, true, rot);
  TrialDynamicsOptions o;
  o.cutoff_hz = -1.0;  // exact samples: no filter
  o.start_time = 0.5;
  o.end_time = 1.5;
  const TrialDynamicsResult r = ComputeTrialDynamics(model, names, table, nullptr, o);
  ASSERT_EQ(r.time.size(), 201);
  EXPECT_DOUBLE_EQ(r.time[0], 0.5);
  EXPECT_TRUE(r.missing_coordinates.empty());
  Data d(model);
  VectorX q, qd, qdd;
  double worst = 0.0;
  for (int k = 0; k < r.time.size(); k += 10) {
    m.At(r.time[k], &q, &qd, &qdd);
    EXPECT_LT((r.q.row(k).transpose() - q).norm(), 1e-9);
    EXPECT_LT((r.qd.row(k).transpose() - qd).norm(), 1e-6);
    EXPECT_LT((r.qdd.row(k).transpose() - qdd).norm(), 1e-3);
    const VectorX tau = ComputeInverseDynamics(model, q, qd, qdd, {}, &d);
    worst = std::max(worst, (r.generalized_forces.row(k).transpose() - tau).norm() / tau.norm());
    EXPECT_LT((r.powers.row(k).transpose() - tau.cwiseProduct(qd)).norm(), 1e-3 * tau.norm());
  }
  EXPECT_LT(worst, 1e-3);
  const std::vector<std::string> labels = r.ForceLabels();
  EXPECT_EQ(labels[0], "c0_force");
  EXPECT_EQ(labels[3], "c3_moment");
}

TEST(TrialDynamics, ExternalLoadsFromATable) {
  const Model model = MakeHumanoid();
  const ModelCoordinates names = Names(model);
  const Motion m = RandomMotion(model.nv());
  const TimeTable coords = Sample(m, names, 201, 100.0, false, std::vector<bool>(model.nv(), true));
  // A ground reaction on the last link, applied at a moving point, with a couple.
  TimeTable grf;
  grf.labels = {"f_vx", "f_vy", "f_vz", "f_px", "f_py", "f_pz", "f_tx", "f_ty", "f_tz"};
  grf.time = VectorX::LinSpaced(801, 0.0, 2.0);
  grf.values.resize(801, 9);
  for (int i = 0; i < 801; ++i) {
    const double t = grf.time[i];
    grf.values.row(i) << 10 * t, 300 + 50 * std::sin(3 * t), -5.0, 0.2 * t, 0.0, 0.1, 0.0, 2 * t,
        0.0;
  }
  ExternalLoadsSpec spec;
  spec.file = "loads.xml";
  ExternalForceSpec f;
  f.name = "plate";
  f.applied_to_body = model.link(model.num_links() - 1).name;
  f.force_identifier = "f_v";
  f.point_identifier = "f_p";
  f.torque_identifier = "f_t";
  spec.forces.push_back(f);
  const ExternalLoads loads(spec, grf, model, "grf.mot");
  TrialDynamicsOptions o;
  o.cutoff_hz = -1.0;
  const TrialDynamicsResult r = ComputeTrialDynamics(model, names, coords, &loads, o);
  Data d(model);
  VectorX q, qd, qdd;
  for (int k = 20; k < r.time.size() - 20; k += 17) {
    const double t = r.time[k];
    m.At(t, &q, &qd, &qdd);
    const ExternalWrench w{model.num_links() - 1, Vector3(10 * t, 300 + 50 * std::sin(3 * t), -5.0),
                           Vector3(0.2 * t, 0.0, 0.1), Vector3(0.0, 2 * t, 0.0)};
    const VectorX tau = ComputeInverseDynamics(model, q, qd, qdd, std::span(&w, 1), &d);
    EXPECT_LT((r.generalized_forces.row(k).transpose() - tau).norm(), 2e-3 * tau.norm()) << t;
    // The residual is the root's joint force in world axes.
    EXPECT_LT((r.residual_force.row(k).transpose() - d.pose[0].R * d.f_joint[0].head<3>()).norm(),
              1e-2 * (1.0 + d.f_joint[0].norm()));
  }
  spec.forces[0].force_identifier = "f_";
  EXPECT_THROW(ExternalLoads(spec, grf, model, "grf.mot"), Error);
  spec.forces[0].force_identifier = "f_v";
  spec.forces[0].applied_to_body = "no_such_body";
  EXPECT_THROW(ExternalLoads(spec, grf, model, "grf.mot"), Error);
}

TEST(TrialDynamics, RejectsBadRequests) {
  const Model model = MakeSerialRevoluteChain(3, 1);
  const ModelCoordinates names = Names(model);
  const TimeTable coords = Sample(RandomMotion(3), names, 50, 100.0, false, {true, true, true});
  TrialDynamicsOptions o;
  o.start_time = 5.0;
  o.end_time = 6.0;
  EXPECT_THROW(ComputeTrialDynamics(model, names, coords, nullptr, o), Error);
  o.start_time = 1.0;
  o.end_time = 0.0;
  EXPECT_THROW(ComputeTrialDynamics(model, names, coords, nullptr, o), Error);
  TimeTable bad = coords;
  bad.values(3, 1) = NAN;
  EXPECT_THROW(ComputeTrialDynamics(model, names, bad, nullptr, {}), Error);
  ModelCoordinates few = names;
  few.names.pop_back();
  EXPECT_THROW(ComputeTrialDynamics(model, few, coords, nullptr, {}), Error);
}

}  // namespace
}  // namespace motid

namespace motid {
namespace {

// A free base turning through pi about z: the file switches the rotation vector from +pi to -pi
// (the same rotation); the moments must not see the jump.
TEST(TrialDynamics, RotationVectorsAreMadeContinuous) {
  const Model model = MakeHumanoid();
  ModelCoordinates names;
  for (int v = 0; v < model.nv(); ++v)
    names.names.push_back(std::string("q").append(std::to_string(v)));
  names.default_q = VectorX::Zero(model.nv());
  const int rows = 201;
  TimeTable t;
  t.labels = names.names;
  t.time = VectorX::LinSpaced(rows, 0.0, 2.0);
  t.values = MatrixX::Zero(rows, model.nv());
  for (int i = 0; i < rows; ++i) {
    const double yaw = 2.6 + 0.6 * t.time[i];  // through pi at t = 0.9
    const double wrapped = yaw > M_PI ? yaw - 2.0 * M_PI : yaw;
    t.values(i, 5) = wrapped;
  }
  TrialDynamicsOptions o;
  o.cutoff_hz = 6.0;
  const TrialDynamicsResult r = ComputeTrialDynamics(model, names, t, nullptr, o);
  for (int k = 0; k < r.time.size(); ++k) {
    EXPECT_NEAR(r.qd(k, 5), 0.6, 1e-3) << r.time[k];
    EXPECT_NEAR(r.qdd(k, 5), 0.0, 1e-2) << r.time[k];
  }
}

}  // namespace
}  // namespace motid
