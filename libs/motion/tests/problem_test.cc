// The whole-trajectory gradient (Eq. 2 with the CMTM Jacobians) against central differences, for
// every kind of quantity, as a target cost and as a bound penalty.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <memory>
#include <optional>
#include <random>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/trajectory_grid.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "motid/motion/problem.h"
#include "motid/spatial/so3.h"
#include "motid/testing/finite_difference.h"

namespace motid {
namespace {

struct Fixture {
  Model model;
  std::shared_ptr<const BSplineTrajectory> trajectory;
  VectorX times;
  VectorX params;
};

Fixture MakeFixture(const Model& model, std::uint64_t seed) {
  Fixture s{model, nullptr, {}, {}};
  BSplineOptions o;
  o.dof = model.nv();
  o.degree = 4;
  o.num_bases = 10;
  o.spacing = 0.2;
  o.start = BoundaryCondition::kClamped;
  o.end = BoundaryCondition::kClamped;
  o.start_position = VectorX::Constant(model.nv(), 0.1);
  o.end_position = VectorX::Constant(model.nv(), -0.2);
  s.trajectory = std::make_shared<BSplineTrajectory>(o);
  s.times = UniformTimes(s.trajectory->t_start(), s.trajectory->t_end(), 13);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  s.params = VectorX(s.trajectory->num_parameters());
  for (int i = 0; i < s.params.size(); ++i) s.params[i] = u(rng);
  return s;
}

std::vector<Term> AllTerms(const Model& model) {
  std::vector<Term> terms;
  const int last = model.num_links() - 1;
  const LinkPoint p{last, Vector3(0.1, -0.05, 0.2)};
  const LinkPoint p1{1, Vector3(0.02, 0.1, 0.0)};
  auto add = [&](const std::string& name, Quantity q, int coordinate, const LinkPoint& a,
                 double time) {
    const int m = QuantitySize(q);
    Term t;
    t.name = name + "_target";
    t.quantity = q;
    t.coordinate = coordinate;
    t.point = a;
    t.other = p1;
    t.target = VectorX::Constant(m, 0.3);
    t.target_rotation = ExpSO3(Vector3(0.2, 0.4, -0.1));
    t.time = time;
    t.weight = 0.7;
    terms.push_back(t);
    Term b = t;
    b.name = name + "_bounds";
    b.kind = TermKind::kBounds;
    b.lower = VectorX::Constant(m, -0.05);
    b.upper = VectorX::Constant(m, 0.05);  // active almost everywhere
    terms.push_back(b);
  };
  add("q", Quantity::kJointPosition, 1, {}, -1.0);
  add("qd", Quantity::kJointVelocity, 2, {}, -1.0);
  add("qdd", Quantity::kJointAcceleration, 0, {}, 0.4);
  add("tau", Quantity::kJointTorque, model.nv() - 1, {}, -1.0);
  add("force", Quantity::kJointForce, -1, p1, -1.0);
  add("pos", Quantity::kPointPosition, -1, p, 0.8);
  add("vel", Quantity::kPointVelocity, -1, p, -1.0);
  add("acc", Quantity::kPointAcceleration, -1, p, -1.0);
  add("rot", Quantity::kLinkOrientation, -1, p, -1.0);
  add("angvel", Quantity::kLinkAngularVelocity, -1, p, -1.0);
  add("angacc", Quantity::kLinkAngularAcceleration, -1, p, -1.0);
  add("dist", Quantity::kPointDistance, -1, p, -1.0);
  return terms;
}

TEST(MotionProblem, GradientMatchesFiniteDifferencesForEveryTerm) {
  const std::vector<Model> models = {MakeRandomTree(4, 8, {.free_base = true}),
                                     MakeRandomTree(4, 7, {.free_base = false}),
                                     MakeSpherical5Arm().WithGravity(Vector3(0, 0, -9.81))};
  for (size_t mi = 0; mi < models.size(); ++mi) {
    const Model& model = models[mi];
    const Fixture s = MakeFixture(model, 3);
    const std::vector<Term> all = AllTerms(model);
    for (const Term& term : all) {
      // the free end posture (anchor variables) on the first model, the plain parameters on all
      for (const bool free_end : {false, true}) {
        if (free_end && mi > 0) continue;
        MotionProblemOptions o;
        o.penalty_weight = 3.0;
        o.penalty_margin = 0.01;
        if (free_end) o.free_anchors = {1};
        MotionProblem problem(s.model, s.trajectory, s.times, {term}, o);
        const VectorX z = problem.InitialVariables(s.params);
        VectorX g;
        const double value = problem.Evaluate(z, &g);
        const MatrixX fd = testing::CentralDifference(
            [&](const VectorX& x) { return VectorX::Constant(1, problem.Evaluate(x, nullptr)); }, z,
            1e-6);
        const double scale = std::max(1.0, fd.cwiseAbs().maxCoeff());
        EXPECT_GT(value, 0.0) << term.name;
        EXPECT_LT((g.transpose() - fd).cwiseAbs().maxCoeff() / scale, 1e-6)
            << model.name() << " " << term.name << " free_end " << free_end;
      }
    }
  }
}

// The Gauss-Newton normal equations: the same objective and gradient as Evaluate for every term,
// a symmetric positive semi-definite 2 J^T J, and where the residuals vanish (or are linear in z)
// the Hessian of the objective itself, by central differences of the analytical gradient.
TEST(MotionProblem, NormalEquationsMatchTheObjective) {
  const std::vector<Model> models = {MakeRandomTree(4, 8, {.free_base = true}),
                                     MakeSpherical5Arm().WithGravity(Vector3(0, 0, -9.81))};
  for (size_t mi = 0; mi < models.size(); ++mi) {
    const Model& model = models[mi];
    const Fixture s = MakeFixture(model, 3);
    for (const Term& term : AllTerms(model)) {
      MotionProblemOptions o;
      o.penalty_weight = 3.0;
      o.penalty_margin = 0.01;
      o.free_anchors = {1};
      MotionProblem problem(s.model, s.trajectory, s.times, {term}, o);
      const VectorX z = problem.InitialVariables(s.params);
      VectorX g, gn;
      MatrixX H;
      const double value = problem.Evaluate(z, &g);
      const double value_n = problem.EvaluateNormalEquations(z, &gn, &H);
      EXPECT_NEAR(value_n, value, 1e-12 * std::max(1.0, value)) << term.name;
      const double scale = std::max(1.0, g.cwiseAbs().maxCoeff());
      EXPECT_LT((gn - g).cwiseAbs().maxCoeff() / scale, 1e-12) << model.name() << " " << term.name;
      EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12 * H.cwiseAbs().maxCoeff());
      const Eigen::SelfAdjointEigenSolver<MatrixX> eig(H);
      EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12 * eig.eigenvalues().maxCoeff()) << term.name;
    }
  }
  // Residuals linear in z (joint coordinates and their rates at every sample), and a torque
  // target at one sample met exactly (r = 0): there the Hessian is 2 J^T J.
  const Model model = MakeSpherical5Arm().WithGravity(Vector3(0, 0, -9.81));
  const Fixture s = MakeFixture(model, 5);
  std::vector<Term> terms = AllTerms(model);
  std::vector<Term> cases = {terms[0], terms[2], terms[4]};  // q, qd, qdd targets
  {
    MotionProblem probe(s.model, s.trajectory, s.times, {}, {});
    MatrixX q, qd, qdd, tau;
    probe.Sample(probe.InitialVariables(s.params), &q, &qd, &qdd, &tau);
    Term t = terms[6];  // the torque target, moved to sample 6 and to its value there
    t.time = s.times[6];
    t.target = VectorX::Constant(1, tau(6, t.coordinate));
    cases.push_back(t);
  }
  for (const Term& term : cases) {
    MotionProblem problem(s.model, s.trajectory, s.times, {term}, {});
    const VectorX z = problem.InitialVariables(s.params);
    VectorX g;
    MatrixX H;
    problem.EvaluateNormalEquations(z, &g, &H);
    const MatrixX fd = testing::CentralDifference(
        [&](const VectorX& x) {
          VectorX gx;
          problem.Evaluate(x, &gx);
          return gx;
        },
        z, 1e-6);
    EXPECT_LT((H - fd).cwiseAbs().maxCoeff() / std::max(1.0, H.cwiseAbs().maxCoeff()), 1e-6)
        << term.name;
  }
}

TEST(MotionProblem, ResultDoesNotDependOnThreadCount) {
  const Model model = MakeSpherical5Arm();
  const Fixture s = MakeFixture(model, 4);
  MotionProblemOptions one, many;
  one.num_threads = 1;
  many.num_threads = 2;
  MotionProblem a(s.model, s.trajectory, s.times, AllTerms(model), one);
  MotionProblem b(s.model, s.trajectory, s.times, AllTerms(model), many);
  const VectorX z = a.InitialVariables(s.params);
  VectorX ga, gb;
  EXPECT_EQ(a.Evaluate(z, &ga), b.Evaluate(z, &gb));
  EXPECT_EQ(ga, gb);
}

TEST(MotionProblem, AModelRebuiltAtTheSameAddressGetsItsOwnWorkspace) {
  // The thread-local workspace of Evaluate must not be reused for another Model that happens to
  // sit where the last one was (the Data inside it would belong to the old Model).
  std::optional<Model> holder;
  holder.emplace(MakeSerialRevoluteChain(4));
  const Model* address = &*holder;
  MotionProblemOptions options;
  options.num_threads = 1;  // the workspace of this thread
  double first = 0.0;
  {
    const Fixture s = MakeFixture(*holder, 6);
    MotionProblem problem(*holder, s.trajectory, s.times, AllTerms(*holder), options);
    first = problem.Evaluate(problem.InitialVariables(s.params), nullptr);
  }
  holder.reset();
  holder.emplace(MakeSerialRevoluteChain(4));
  ASSERT_EQ(&*holder, address);
  const Fixture s = MakeFixture(*holder, 6);
  MotionProblem problem(*holder, s.trajectory, s.times, AllTerms(*holder), options);
  EXPECT_EQ(problem.Evaluate(problem.InitialVariables(s.params), nullptr), first);
}

TEST(MotionProblem, RejectsBadTerms) {
  const Model model = MakeSpherical5Arm();
  const Fixture s = MakeFixture(model, 5);
  Term t;
  t.name = "bad";
  t.quantity = Quantity::kJointTorque;
  t.coordinate = 99;
  EXPECT_THROW(MotionProblem(s.model, s.trajectory, s.times, {t}), Error);
  t.coordinate = 0;
  t.target = VectorX::Zero(3);
  EXPECT_THROW(MotionProblem(s.model, s.trajectory, s.times, {t}), Error);
  t.target = VectorX();
  t.time = 50.0;
  EXPECT_THROW(MotionProblem(s.model, s.trajectory, s.times, {t}), Error);
  Term b;
  b.name = "bounds";
  b.kind = TermKind::kBounds;
  b.quantity = Quantity::kPointPosition;
  b.point.link = 2;
  b.lower = Vector3(1, 1, 1);
  b.upper = Vector3(0, 0, 0);
  EXPECT_THROW(MotionProblem(s.model, s.trajectory, s.times, {b}), Error);
}

}  // namespace
}  // namespace motid
