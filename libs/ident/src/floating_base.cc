#include "motid/ident/floating_base.h"

#include "motid/core/error.h"

namespace motid {

std::vector<int> FloatingBaseRows(const Model& model) {
  if (model.num_links() == 0 || model.joint_type(0) != JointType::kFree)
    throw Error("model '" + model.name() + "': the root link has no free joint (floating base)");
  std::vector<int> rows(6);
  for (int k = 0; k < 6; ++k) rows[k] = model.link(0).idx_v + k;
  return rows;
}

Vector6 BaseWrenchFromPlates(const Transform& root_pose,
                             const std::vector<ForcePlateSample>& plates) {
  Vector6 world = Vector6::Zero();
  for (const ForcePlateSample& s : plates) {
    world.head<3>() += s.force;
    world.tail<3>() += s.moment + s.point.cross(s.force);
  }
  return root_pose.ActInverseForce(world);
}

}  // namespace motid
