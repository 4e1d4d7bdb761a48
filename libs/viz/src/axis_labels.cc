#include "motid/viz/axis_labels.h"

#include "motid/core/error.h"
#include "motid/model/joint.h"
#include "motid/viz/plot.h"

namespace motid {

bool IsTranslation(const Model& model, int v) {
  if (v < 0 || v >= model.nv())
    throw Error("coordinate " + std::to_string(v) +
                " out of range (nv = " + std::to_string(model.nv()) + ")");
  for (const Link& link : model.links()) {
    if (v < link.idx_v || v >= link.idx_v + link.nv) continue;
    const JointType type = TypeOf(link.joint);
    return type == JointType::kPrismatic || (type == JointType::kFree && v - link.idx_v < 3);
  }
  return false;
}

std::string JointQuantityLabel(const Model& model, int v, JointQuantity quantity) {
  const bool linear = IsTranslation(model, v);
  switch (quantity) {
    case JointQuantity::kPosition:
      return AxisLabel("position", linear ? "m" : "rad");
    case JointQuantity::kVelocity:
      return AxisLabel("velocity", linear ? "m/s" : "rad/s");
    case JointQuantity::kAcceleration:
      return AxisLabel("acceleration", linear ? "m/s^2" : "rad/s^2");
    case JointQuantity::kTorque:
      return linear ? AxisLabel("force", "N") : AxisLabel("torque", "N m");
  }
  return {};
}

}  // namespace motid
