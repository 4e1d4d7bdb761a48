// The set of models the kinematics and dynamics tests run on: the paper's arm, the humanoid-like
// tree, a random serial chain and random trees of mixed joints (half with a free base).
#pragma once

#include <string>
#include <vector>

#include "motid/model/builders.h"
#include "motid/spatial/so3.h"

namespace motid::testing {

inline std::vector<Model> MixedTestModels() {
  std::vector<Model> models = {MakeSpherical5Arm(), MakeHumanoid(), MakeSerialRevoluteChain(8, 2)};
  for (int seed = 1; seed <= 10; ++seed)
    models.push_back(MakeRandomTree(9, seed, {.free_base = seed % 2 == 0, .allow_fixed = true}));
  return models;
}

inline bool HasCoupledJoint(const Model& m) {
  for (int i = 0; i < m.num_links(); ++i)
    if (m.joint_type(i) == JointType::kCoupled) return true;
  return false;
}

// Random trees mixing coupled joints with every other type; odd seeds with a free base; one chain
// of coupled joints only (its root coupled too) with a revolute branch.
inline std::vector<Model> CoupledTestModels() {
  std::vector<Model> models;
  for (int seed = 1; models.size() < 12; ++seed) {
    Model m = MakeRandomTree(
        4 + seed % 5, 100 + seed,
        {.free_base = seed % 2 == 1, .allow_fixed = seed % 3 == 0, .allow_coupled = true});
    if (HasCoupledJoint(m)) models.push_back(std::move(m));
  }
  ModelBuilder b("coupled_chain");
  const SpatialInertia I(1.2, Vector3(0.1, -0.05, 0.2), Vector3(0.03, 0.02, 0.04).asDiagonal());
  int p = -1;
  for (int k = 0; k < 4; ++k) {
    std::string name = "c";
    name += std::to_string(k);
    p = b.AddLink(name, p, RandomCoupledJoint(1 + (2 * k + 1) % 6, 7 + k),
                  Transform(ExpSO3(Vector3(0.2 * k, -0.1, 0.3)), Vector3(0.1, 0.0, 0.25)), I);
  }
  b.AddLink("branch", 1, RevoluteJoint{Vector3(0, 1, 0)},
            Transform(Matrix3::Identity(), Vector3(0.0, 0.2, 0.0)), I);
  models.push_back(b.Finalize().WithGravity(Vector3(0.5, -0.3, -9.81)));
  return models;
}

}  // namespace motid::testing
