// The instruction-set versions of the Jacobian pass and of the torque-column kernels: each against
// plain loops or automatic differentiation, on chains and on trees of mixed joints (revolute fast
// path next to the general one), including a tree whose subtrees are not numbered contiguously.
#include <gtest/gtest.h>

#include <random>

#include "../src/isa.h"
#include "../src/torque_columns.h"
#include "motid/cmtm/jacobians.h"
#include "motid/model/builders.h"
#include "motid/spatial/motion.h"
#include "motid/spatial/so3.h"
#include "motid/testing/finite_difference.h"
#include "motid/testing/random_state.h"
#include "motid/testing/templated_rnea.h"
#include "motid/testing/test_models.h"

namespace motid {
namespace {

using testing::MaxError;

std::vector<internal::Isa> AvailableIsas() {
  std::vector<internal::Isa> isas = {internal::Isa::kBaseline};
  if (internal::Avx2FmaAvailable()) isas.push_back(internal::Isa::kAvx2Fma);
  return isas;
}

// Links 1 and 2 hang from 0, 3 from 1 and 4 from 2: subtree(1) = {3} skips link 2, so the
// torque columns of joints 1 and 2 take the non-contiguous path; link 2 is spherical.
Model InterleavedTree() {
  ModelBuilder b("interleaved");
  const SpatialInertia I(1.2, Vector3(0.05, -0.02, 0.1), Vector3(0.02, 0.03, 0.015).asDiagonal());
  b.AddLink("a", -1, RevoluteJoint{Vector3(0, 0, 1)}, Transform(), I);
  b.AddLink("b", 0, RevoluteJoint{Vector3(1, 0, 0)},
            Transform(ExpSO3(Vector3(0.2, 0, 0.1)), Vector3(0, 0.1, 0.3)), I);
  b.AddLink("c", 0, SphericalJoint{}, Transform(Matrix3::Identity(), Vector3(0.2, 0, 0.1)), I);
  b.AddLink("d", 1, PrismaticJoint{Vector3(0, 1, 0)},
            Transform(Matrix3::Identity(), Vector3(0, 0, 0.25)), I);
  b.AddLink("e", 2, RevoluteJoint{Vector3(0, 1, 1)},
            Transform(Matrix3::Identity(), Vector3(0.1, 0.1, 0)), I);
  return b.Finalize();
}

std::vector<Model> Models() {
  std::vector<Model> models = testing::MixedTestModels();
  models.push_back(InterleavedTree());
  models.push_back(MakeRandomTree(12, 7, {.free_base = true, .allow_fixed = true}));
  return models;
}

// The full torque Jacobian after the pass of each instruction set equals automatic
// differentiation of inverse dynamics, and the passes agree on every stored term.
TEST(JacobianPass, EveryInstructionSetMatchesAutoDiff) {
  for (const Model& model : Models()) {
    const testing::State s = testing::RandomState(model, 31);
    const int nv = model.nv();
    const MatrixX ad = testing::TorqueJacobianAutoDiff(model, s.q, s.qd, s.qdd);
    Data ref(model);
    internal::ComputeJacobianTermsFor(internal::Isa::kBaseline, model, s.q, s.qd, s.qdd,
                                      JacobianTermsKind::kDynamics, &ref);
    for (const internal::Isa isa : AvailableIsas()) {
      Data d(model);
      internal::ComputeJacobianTermsFor(isa, model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics,
                                        &d);
      MatrixX J(nv, 3 * nv);
      GetTorqueJacobian(model, &d, JacobianVariables::kCoordinates, J);
      EXPECT_LT(MaxError(J, ad), 1e-10) << model.name();
      EXPECT_LT(MaxError(d.F, ref.F), 1e-11) << model.name();
      EXPECT_LT(MaxError(d.BA, ref.BA), 1e-11) << model.name();
      EXPECT_LT(MaxError(d.TU, ref.TU), 1e-11) << model.name();
      EXPECT_LT(MaxError(d.SY, ref.SY), 1e-11) << model.name();
      EXPECT_EQ(MaxError(d.ST, d.SY.topRows<6>().transpose()), 0.0) << model.name();
      EXPECT_LT(MaxError(d.tau, ref.tau), 1e-11) << model.name();
      for (int i = 0; i < model.num_links(); ++i) {
        EXPECT_LT((d.v[i] - ref.v[i]).norm() + (d.vdot[i] - ref.vdot[i]).norm() +
                      (d.f[i] - ref.f[i]).norm() + (d.f_joint[i] - ref.f_joint[i]).norm(),
                  1e-11)
            << model.name() << " link " << i;
        EXPECT_LT((d.Mcdot_world[i].Matrix() - ref.Mcdot_world[i].Matrix()).norm(), 1e-11);
      }
    }
  }
}

// The psi columns of a 1-DOF joint use Y = 2 T (the fast path stores it without forming
// [(V_p + V_k).] S_k); check it against the general definition.
TEST(JacobianPass, OneDofColumnsHaveYEqualTwoT) {
  for (const Model& model : Models()) {
    const testing::State s = testing::RandomState(model, 32);
    Data d(model);
    ComputeJacobianTerms(model, s.q, s.qd, s.qdd, JacobianTermsKind::kDynamics, &d);
    for (int k = 0; k < model.num_links(); ++k) {
      const Link& L = model.link(k);
      if (L.nv != 1) continue;
      const int p = model.parent(k);
      const Vector6 Vp = p < 0 ? Vector6::Zero() : d.V[p];
      const Vector6 S = d.SY.col(L.idx_v).head<6>();
      const Vector6 Y = MotionCross(Vp + d.V[k], S);
      EXPECT_LT((d.SY.col(L.idx_v).tail<6>() - Y).norm(), 1e-12) << model.name() << " " << k;
    }
  }
}

// Column kernels of every instruction set against plain loops, for row ranges of every length
// (vector steps and remainders) and offsets.
TEST(TorqueColumnKernels, MatchPlainLoops) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int nv : {1, 3, 8, 13}) {
    std::vector<double> BA(12 * nv), ST(6 * nv), tu(12), sy(12), f0(6), f1(6);
    for (double* v : {BA.data(), ST.data()})
      for (int i = 0; i < (v == BA.data() ? 12 : 6) * nv; ++i) v[i] = u(rng);
    for (double& x : tu) x = u(rng);
    for (double& x : sy) x = u(rng);
    for (double& x : f0) x = u(rng);
    for (double& x : f1) x = u(rng);
    for (const internal::Isa isa : AvailableIsas()) {
      const internal::TorqueColumnKernels& k = internal::TorqueColumnKernelsFor(isa);
      for (int r0 = 0; r0 < nv; ++r0) {
        for (int r1 = r0; r1 <= nv; ++r1) {
          std::vector<double> th(nv, 7.0), ps(nv, 7.0), pd(nv, 7.0);
          k.subtree_rows(BA.data(), nv, tu.data(), sy.data(), r0, r1, th.data(), ps.data(),
                         pd.data());
          for (int r = 0; r < nv; ++r) {
            double x = 0, z = 0, w = 0;
            for (int l = 0; l < 12; ++l) x += BA[l * nv + r] * tu[l], z += BA[l * nv + r] * sy[l];
            for (int l = 0; l < 6; ++l) w += BA[(6 + l) * nv + r] * sy[l];
            const bool in = r >= r0 && r < r1;
            EXPECT_NEAR(th[r], in ? x : 7.0, 1e-14);
            EXPECT_NEAR(ps[r], in ? z : 7.0, 1e-14);
            EXPECT_NEAR(pd[r], in ? w : 7.0, 1e-14);
          }
          std::vector<double> ta(nv, 7.0), pa(nv, 7.0);
          k.ancestor_rows(ST.data(), nv, f0.data(), f1.data(), r0, r1, ta.data(), pa.data());
          for (int r = 0; r < nv; ++r) {
            double x = 0, z = 0;
            for (int l = 0; l < 6; ++l) x += ST[l * nv + r] * f0[l], z += ST[l * nv + r] * f1[l];
            const bool in = r >= r0 && r < r1;
            EXPECT_NEAR(ta[r], in ? x : 7.0, 1e-14);
            EXPECT_NEAR(pa[r], in ? z : 7.0, 1e-14);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace motid
