// The criteria against their definitions (singular values of the stacked base regressor) and
// their analytical gradients against central differences, for Fourier and B-spline trajectories,
// with and without the friction and rotor columns.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/fourier_trajectory.h"
#include "motid/excite/criterion.h"
#include "motid/ident/base_parameters.h"
#include "motid/model/builders.h"
#include "motid/testing/expect_error.h"
#include "motid/testing/finite_difference.h"

namespace motid {
namespace {

std::shared_ptr<const JointTrajectory> MakeFourier(int dof, int harmonics) {
  FourierOptions o;
  o.dof = dof;
  o.num_harmonics = harmonics;
  o.base_frequency = 2.0 * std::numbers::pi / 4.0;
  o.t_end = 4.0;
  o.rest_at_ends = true;
  o.start_position = VectorX::LinSpaced(dof, 0.1, 0.4);
  return std::make_shared<FourierTrajectory>(o);
}

std::shared_ptr<const JointTrajectory> MakeSpline(int dof) {
  BSplineOptions o;
  o.dof = dof;
  o.degree = 4;
  o.spacing = 0.25;
  o.num_bases = BSplineNumBases(4, 0.0, 2.0, 0.25);
  o.start = o.end = BoundaryCondition::kClamped;
  o.start_position = o.end_position = VectorX::LinSpaced(dof, -0.2, 0.3);
  return std::make_shared<BSplineTrajectory>(o);
}

VectorX RandomParams(int n, int seed, double scale) {
  std::srand(static_cast<unsigned>(seed));
  return scale * VectorX::Random(n);
}

struct Case {
  const char* name;
  Model model;
  RegressorOptions regressor;
};

std::vector<Case> Cases() {
  RegressorOptions all{.viscous_friction = true,
                       .coulomb_friction = true,
                       .friction_offset = true,
                       .rotor_inertia = true,
                       .coulomb_velocity = 0.5};
  // A prismatic joint makes link masses base parameters, so E v has masses of both signs.
  return {{"serial4", MakeSerialRevoluteChain(4, 3), {}},
          {"tree5+joint terms", MakeRandomTree(5, 7, {.allow_spherical = false}), all}};
}

TEST(RegressorCriterion, ValueIsTheSingularValueFormula) {
  const Case c = Cases()[1];
  const BaseParameters base = ComputeBaseParameters(c.model, c.regressor, 60, 2);
  const auto traj = MakeFourier(c.model.nv(), 4);
  const VectorX a = RandomParams(traj->num_parameters(), 5, 0.5);
  const VectorX times = UniformTimes(0.0, 4.0, 40);
  for (ExcitationCriterion kind :
       {ExcitationCriterion::kConditionNumber, ExcitationCriterion::kLogDeterminant,
        ExcitationCriterion::kCombined}) {
    RegressorCriterion f(c.model, traj, times, c.regressor, base.independent,
                         {.criterion = kind, .combined_weight = 3.0});
    const MatrixX W = f.StackedBaseRegressor(a);
    // Independent reference: the full regressor of each sample from the trajectory directly.
    RegressorData rd(c.model, c.regressor);
    VectorX q, qd, qdd;
    for (int k = 0; k < times.size(); ++k) {
      traj->Evaluate(a, times[k], &q, &qd, &qdd);
      const MatrixX Yb = base.BaseRegressor(ComputeRegressor(c.model, q, qd, qdd, &rd));
      ASSERT_LT((W.middleRows(k * c.model.nv(), c.model.nv()) - Yb).norm(), 1e-12 * Yb.norm());
    }
    const VectorX s = Eigen::JacobiSVD<MatrixX>(W).singularValues();
    const double cond = s[0] / s[s.size() - 1];
    const double expected = kind == ExcitationCriterion::kConditionNumber ? cond
                            : kind == ExcitationCriterion::kCombined ? cond + 3.0 / s[s.size() - 1]
                                                                     : -2.0 * s.array().log().sum();
    CriterionValue v;
    EXPECT_NEAR(f.Evaluate(a, nullptr, &v), expected, 1e-9 * std::abs(expected));
    EXPECT_NEAR(v.condition_number, cond, 1e-9 * cond);
    EXPECT_NEAR(v.log_determinant, 2.0 * s.array().log().sum(), 1e-9);
  }
}

TEST(RegressorCriterion, GradientMatchesCentralDifferences) {
  for (const Case& c : Cases()) {
    const BaseParameters base = ComputeBaseParameters(c.model, c.regressor, 60, 2);
    for (int form = 0; form < 2; ++form) {
      const auto traj = form == 0 ? MakeFourier(c.model.nv(), 4) : MakeSpline(c.model.nv());
      const VectorX times = UniformTimes(traj->t_start(), traj->t_end(), 30);
      const VectorX a = RandomParams(traj->num_parameters(), 11 + form, 0.6);
      for (ExcitationCriterion kind :
           {ExcitationCriterion::kConditionNumber, ExcitationCriterion::kLogDeterminant,
            ExcitationCriterion::kCombined}) {
        RegressorCriterion f(c.model, traj, times, c.regressor, base.independent,
                             {.criterion = kind, .combined_weight = 2.0});
        VectorX g;
        const double value = f.Evaluate(a, &g);
        ASSERT_TRUE(std::isfinite(value));
        const MatrixX fd = testing::CentralDifference(
            [&](const VectorX& x) { return VectorX::Constant(1, f.Evaluate(x, nullptr)); }, a,
            1e-6);
        const double err = (fd.row(0).transpose() - g).lpNorm<Eigen::Infinity>();
        EXPECT_LT(err, 1e-5 * std::max(1.0, g.lpNorm<Eigen::Infinity>()))
            << c.name << (form == 0 ? " fourier " : " bspline ") << CriterionName(kind) << " |g| "
            << g.lpNorm<Eigen::Infinity>();
      }
    }
  }
}

TEST(RegressorCriterion, RejectsBadInput) {
  const Model model = MakeSerialRevoluteChain(3, 1);
  const auto traj = MakeFourier(3, 3);
  const VectorX times = UniformTimes(0.0, 4.0, 20);
  testing::ExpectError([&] { RegressorCriterion(model, traj, times, {}, {999}); },
                       "base column 999");
  testing::ExpectError([&] { RegressorCriterion(model, MakeFourier(2, 3), times, {}, {0}); },
                       "2 joints");
  testing::ExpectError(
      [&] { RegressorCriterion(model, traj, times, {}, {1}, {.combined_weight = -1.0}); },
      "combined_weight");
}

}  // namespace
}  // namespace motid
