#include "motid/viz/axis_labels.h"

#include <gtest/gtest.h>

#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "motid/model/joint.h"

namespace motid {
namespace {

// Units follow the joint types of a random tree with every joint type, coordinate by coordinate.
TEST(JointQuantityLabel, UnitsFollowTheJointType) {
  RandomTreeOptions options;
  options.free_base = true;
  const Model model = MakeRandomTree(12, 7, options);
  int prismatic = 0, angular = 0;
  for (const Link& link : model.links()) {
    for (int k = 0; k < link.nv; ++k) {
      const int v = link.idx_v + k;
      const JointType type = TypeOf(link.joint);
      const bool linear = type == JointType::kPrismatic || (type == JointType::kFree && k < 3);
      EXPECT_EQ(IsTranslation(model, v), linear) << v;
      (linear ? prismatic : angular) += 1;
      EXPECT_EQ(JointQuantityLabel(model, v, JointQuantity::kTorque),
                linear ? "force [N]" : "torque [N m]");
      EXPECT_EQ(JointQuantityLabel(model, v, JointQuantity::kPosition),
                linear ? "position [m]" : "position [rad]");
      EXPECT_EQ(JointQuantityLabel(model, v, JointQuantity::kVelocity),
                linear ? "velocity [m/s]" : "velocity [rad/s]");
      EXPECT_EQ(JointQuantityLabel(model, v, JointQuantity::kAcceleration),
                linear ? "acceleration [m/s^2]" : "acceleration [rad/s^2]");
    }
  }
  EXPECT_GE(prismatic, 3);  // the free base's translation at least
  EXPECT_GT(angular, 3);
  EXPECT_THROW(JointQuantityLabel(model, model.nv(), JointQuantity::kTorque), Error);
  EXPECT_THROW(IsTranslation(model, -1), Error);
}

}  // namespace
}  // namespace motid
