#include "motid/dynamics/plate_loads.h"

#include <gtest/gtest.h>

#include "motid/cmtm/kinematics.h"
#include "motid/core/error.h"
#include "motid/model/builders.h"

namespace motid {
namespace {

// Two plates in the floor z = 0; plate 1 loaded from sample 40 on, plate 2 never.
ForcePlateData TwoPlates(const Vector3& cop1) {
  ForcePlateData d;
  const int S = 100;
  d.time = VectorX::LinSpaced(S, 0.0, 0.99);
  for (int p = 0; p < 2; ++p) {
    ForcePlateSignals s;
    s.type = 2;
    s.centre = Vector3(p * 0.6, 0.0, 0.0);
    s.rotation = Vector3(1, -1, -1).asDiagonal();  // z into the floor
    s.force = Eigen::MatrixX3d::Zero(S, 3);
    s.moment = Eigen::MatrixX3d::Zero(S, 3);
    s.cop = Eigen::MatrixX3d::Constant(S, 3, NAN);
    s.free_moment = Eigen::MatrixX3d::Constant(S, 3, NAN);
    if (p == 0)
      for (int k = 40; k < S; ++k) {
        s.force.row(k) = Vector3(5.0, 2.0, -600.0 - k).transpose();
        s.cop.row(k) = (cop1 + Vector3(0.001 * k, 0, 0)).transpose();
        s.free_moment.row(k) = Vector3(0, 0, 0.5).transpose();
        s.moment.row(k) =
            ((s.cop.row(k) - s.centre.transpose()).transpose().cross(s.force.row(k).transpose()) +
             Vector3(0, 0, 0.5))
                .transpose();
      }
    d.plates.push_back(s);
  }
  return d;
}

TEST(PlateLoads, AssignsThePlateToTheFootOnIt) {
  const Model model = MakeHumanoid();
  Data data(model);
  const VectorX zero = VectorX::Zero(model.nv());
  ComputeForwardKinematics(model, zero, zero, zero, &data);
  // Candidates: the last link and one in the middle; the COP is at the last one's origin.
  const int foot = model.num_links() - 1, other = model.num_links() / 2;
  const std::vector<std::string> candidates = {model.link(other).name, model.link(foot).name};
  const Vector3 cop = data.pose[foot].p;
  const ForcePlateData plates = TwoPlates(cop);
  auto poses = [&](double, std::vector<Transform>* out) { *out = data.pose; };
  PlateAssignmentOptions o;
  o.max_distance = 5.0;
  const std::vector<std::string> a = AssignPlatesToBodies(model, plates, candidates, {}, poses, o);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0], model.link(foot).name);
  EXPECT_EQ(a[1], "");    // no contact
  o.max_distance = 1e-6;  // nothing that near
  EXPECT_EQ(AssignPlatesToBodies(model, plates, candidates, {}, poses, o)[0], "");
  EXPECT_THROW(AssignPlatesToBodies(model, plates, {"nope"}, {}, poses, o), Error);
}

TEST(PlateLoads, WrenchesAreTheForceAtTheCopWithTheFreeMoment) {
  const Model model = MakeHumanoid();
  const ForcePlateData plates = TwoPlates(Vector3(0.1, 0.2, 0.0));
  const TimeTable table =
      TimeTableOfForcePlates(plates, {ForcePlatePoint::kCop, LengthUnit::kMetre});
  const std::string foot = model.link(model.num_links() - 1).name;
  const ExternalLoadsSpec spec = PlateLoadsSpec({foot, ""}, 2);
  ASSERT_EQ(spec.forces.size(), 1u);
  const ExternalLoads loads(spec, table, model, "plates");
  Data data(model);
  std::vector<ExternalWrench> w;
  for (int k : {10, 50, 77}) {
    loads.Evaluate(plates.time[k], data, &w);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].link, model.num_links() - 1);
    if (k < 40) {
      EXPECT_LT(w[0].force.norm(), 1e-9);
      continue;
    }
    EXPECT_LT((w[0].force - plates.plates[0].force.row(k).transpose()).norm(), 1e-9);
    EXPECT_LT((w[0].point - plates.plates[0].cop.row(k).transpose()).norm(), 1e-9);
    EXPECT_LT((w[0].moment - Vector3(0, 0, 0.5)).norm(), 1e-9);
  }
  EXPECT_THROW(PlateLoadsSpec({foot}, 2), Error);
}

}  // namespace
}  // namespace motid
