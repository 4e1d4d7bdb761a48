// Inverse dynamics against Orocos KDL's ChainIdSolver_RNE on random serial chains with gravity.
#include <gtest/gtest.h>

#include <random>

#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "motid/cmtm/inverse_dynamics.h"
#include "motid/model/builders.h"
#include "motid/testing/kdl_chain.h"
#include "motid/testing/random_state.h"

namespace motid {
namespace {

Model RandomSerialChain(int n, std::uint64_t seed) {
  return MakeRandomTree(n, seed,
                        {.allow_spherical = false,
                         .allow_prismatic = true,
                         .allow_fixed = true,
                         .branch_probability = 0.0});
}

TEST(InverseDynamicsVsKdl, RandomSerialChainsWithGravity) {
  for (int seed = 1; seed <= 20; ++seed) {
    const Model model =
        seed <= 2 ? MakeSerialRevoluteChain(12, seed) : RandomSerialChain(3 + seed, seed);
    const KDL::Chain chain = testing::ToKdlChain(model);
    ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model.nv());
    const Vector3& g = model.gravity();
    KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(g.x(), g.y(), g.z()));
    Data data(model);
    for (int k = 0; k < 5; ++k) {
      const testing::State s = testing::RandomState(model, 1000 * seed + k, 2.0);
      const VectorX& tau = ComputeInverseDynamics(model, s.q, s.qd, s.qdd, &data);
      const int n = model.nv();
      KDL::JntArray q(n), qd(n), qdd(n), tau_kdl(n);
      q.data = s.q;
      qd.data = s.qd;
      qdd.data = s.qdd;
      KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
      ASSERT_GE(solver.CartToJnt(q, qd, qdd, f_ext, tau_kdl), 0);
      const double scale = std::max(1.0, tau_kdl.data.cwiseAbs().maxCoeff());
      EXPECT_LT((tau - tau_kdl.data).cwiseAbs().maxCoeff() / scale, 1e-9)
          << model.name() << " state " << k;
    }
  }
}

}  // namespace
}  // namespace motid
