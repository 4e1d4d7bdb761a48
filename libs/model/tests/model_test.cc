#include <gtest/gtest.h>

#include "motid/core/error.h"
#include "motid/model/builders.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/model.h"

namespace motid {
namespace {

const SpatialInertia kUnit(1.0, Vector3::Zero(), Matrix3::Identity() * 0.01);

TEST(ModelBuilder, OrdersAndIndexes) {
  ModelBuilder b("m");
  const int a = b.AddLink("a", -1, FreeJoint{}, Transform(), kUnit);
  const int s = b.AddLink("s", a, SphericalJoint{}, Transform(), kUnit);
  b.AddLink("r", "s", RevoluteJoint{Vector3(0, 0, 2)}, Transform(), kUnit);
  b.AddLink("f", a, FixedJoint{}, Transform(), kUnit);
  const Model m = b.Finalize();
  EXPECT_EQ(m.num_links(), 4);
  EXPECT_EQ(m.nv(), 10);
  EXPECT_EQ(m.link(2).idx_v, 9);
  EXPECT_EQ(m.link(3).nv, 0);
  EXPECT_EQ(m.children(a).size(), 2u);
  EXPECT_EQ(m.parent(2), s);
  EXPECT_DOUBLE_EQ(std::get<RevoluteJoint>(m.link(2).joint).axis.norm(), 1.0);
  EXPECT_EQ(m.FindLink("r"), 2);
  EXPECT_EQ(m.FindJoint("s_joint"), 1);
  EXPECT_TRUE(m.IsAncestorOrSelf(0, 2));
  EXPECT_FALSE(m.IsAncestorOrSelf(3, 2));
  EXPECT_EQ(m.link_of_coordinate(9), 2);
}

TEST(ModelBuilder, RejectsBadInput) {
  ModelBuilder b;
  b.AddLink("a", -1, RevoluteJoint{}, Transform(), kUnit);
  EXPECT_THROW(b.AddLink("a", 0, RevoluteJoint{}, Transform(), kUnit), Error);
  EXPECT_THROW(b.AddLink("b", 5, RevoluteJoint{}, Transform(), kUnit), Error);
  EXPECT_THROW(b.AddLink("c", 0, RevoluteJoint{Vector3::Zero()}, Transform(), kUnit), Error);
  EXPECT_THROW(b.AddLink("d", "nope", RevoluteJoint{}, Transform(), kUnit), Error);
  EXPECT_THROW(b.AddLink("e", 0, RevoluteJoint{},
                         Transform(Matrix3::Identity() * 2, Vector3::Zero()), kUnit),
               Error);
  ModelBuilder bad;
  bad.AddLink("x", -1, RevoluteJoint{}, Transform(),
              SpatialInertia(1.0, Vector3::Zero(), Vector3(1, 1, -1).asDiagonal()));
  try {
    bad.Finalize();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("link 'x'"), std::string::npos);
  }
  EXPECT_THROW(ModelBuilder().Finalize(), Error);
}

TEST(ModelBuilder, CoordinateNamesAreTheGivenOnesOrFollowTheJoints) {
  ModelBuilder b;
  b.AddLink("a", -1, SphericalJoint{}, Transform(), kUnit, "ball");
  b.AddLink("b", 0, RevoluteJoint{}, Transform(), kUnit, "pin");
  b.AddLink("c", 1, RevoluteJoint{}, Transform(), kUnit, "hinge");
  EXPECT_EQ(CoordinateNames(b.Finalize()),
            (std::vector<std::string>{"ball[0]", "ball[1]", "ball[2]", "pin", "hinge"}));
  b.SetCoordinateNames(0, {"x", "y", "z"});
  b.SetCoordinateNames(2, {"flexion"});
  EXPECT_EQ(CoordinateNames(b.Finalize()),
            (std::vector<std::string>{"x", "y", "z", "pin", "flexion"}));
  b.SetCoordinateNames(1, {"a", "b"});  // two names for one coordinate
  EXPECT_THROW(b.Finalize(), Error);
  b.SetCoordinateNames(1, {"x"});  // taken by link a
  EXPECT_THROW(b.Finalize(), Error);
  b.SetCoordinateNames(1, {""});
  EXPECT_THROW(b.Finalize(), Error);
  EXPECT_THROW(b.SetCoordinateNames(7, {"q"}), Error);
}

TEST(Builders, Sizes) {
  EXPECT_EQ(MakeSerialRevoluteChain(10).nv(), 10);
  EXPECT_EQ(MakeSerialRevoluteChain(7, 3).nv(), 7);
  const Model arm = MakeSpherical5Arm();
  EXPECT_EQ(arm.nv(), 15);
  EXPECT_EQ(arm.gravity().norm(), 0.0);
  EXPECT_DOUBLE_EQ(arm.link(0).inertia.mass(), 3.0);
  const Model h = MakeHumanoid();
  EXPECT_EQ(h.nv(), 36);
  EXPECT_EQ(TypeOf(h.link(0).joint), JointType::kFree);
  const Model t = MakeRandomTree(12, 5, {.free_base = true});
  EXPECT_EQ(t.num_links(), 12);
  EXPECT_EQ(TypeOf(t.link(0).joint), JointType::kFree);
  for (int i = 0; i < t.num_links(); ++i) EXPECT_LT(t.parent(i), i);
}

}  // namespace
}  // namespace motid
