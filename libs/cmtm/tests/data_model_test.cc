// A Data knows the Model it was made for: using it with another Model is caught, not silently
// computed on the wrong workspace.
#include <gtest/gtest.h>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/kinematics.h"
#include "motid/model/builders.h"

namespace motid {
namespace {

TEST(DataKnowsItsModel, CopiesShareTheIdentityAndEveryFinalizeMakesANewOne) {
  const Model a = MakeSerialRevoluteChain(3);
  const Model b = MakeSerialRevoluteChain(3);  // same structure, another Model
  const Model copy = a;
  EXPECT_NE(a.id(), 0u);
  EXPECT_NE(a.id(), b.id());
  EXPECT_EQ(copy.id(), a.id());
  EXPECT_EQ(a.WithGravity(Vector3(0, 0, -1)).id(), a.id());  // same tree, same Data layout
  const Data data(a);
  EXPECT_TRUE(data.IsFor(a));
  EXPECT_TRUE(data.IsFor(copy));
  EXPECT_FALSE(data.IsFor(b));
  EXPECT_EQ(Model().id(), 0u);
}

TEST(DataKnowsItsModelDeathTest, AlgorithmsRefuseTheDataOfAnotherModel) {
  const Model a = MakeSerialRevoluteChain(3);
  const Model b = MakeSerialRevoluteChain(3);
  Data data(a);
  const VectorX q = VectorX::Zero(3);
  ComputeInverseDynamics(a, q, q, q, &data);  // its own model: fine
  EXPECT_DEATH(ComputeInverseDynamics(b, q, q, q, &data), "Data made for another Model");
  EXPECT_DEATH(ComputeForwardKinematics(b, q, &data), "Data made for another Model");
}

}  // namespace
}  // namespace motid
