// The set of models the kinematics and dynamics tests run on: the paper's arm, the humanoid-like
// tree, a random serial chain and random trees of mixed joints (half with a free base).
#pragma once

#include <vector>

#include "motid/model/builders.h"

namespace motid::testing {

inline std::vector<Model> MixedTestModels() {
  std::vector<Model> models = {MakeSpherical5Arm(), MakeHumanoid(), MakeSerialRevoluteChain(8, 2)};
  for (int seed = 1; seed <= 10; ++seed)
    models.push_back(MakeRandomTree(9, seed, {.free_base = seed % 2 == 0, .allow_fixed = true}));
  return models;
}

}  // namespace motid::testing
