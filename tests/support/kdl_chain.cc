#include "motid/testing/kdl_chain.h"

#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>

#include "motid/core/error.h"

namespace motid::testing {

namespace {
KDL::Vector ToKdl(const Vector3& v) { return KDL::Vector(v.x(), v.y(), v.z()); }
KDL::Rotation ToKdl(const Matrix3& R) {
  return KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                       R(2, 2));
}
}  // namespace

KDL::Chain ToKdlChain(const Model& model) {
  KDL::Chain chain;
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& L = model.link(i);
    if (L.parent != i - 1) throw Error("ToKdlChain: model '" + model.name() + "' is not serial");
    // KDL: segment pose = joint.pose(q) * f_tip with the joint axis through `origin` in the parent
    // frame; motid: A(p_i, R_i) A_J(q). Both agree for origin = p_i, axis = R_i a, f_tip = (R_i,
    // p_i).
    const KDL::Frame tip(ToKdl(L.placement.R), ToKdl(L.placement.p));
    KDL::Joint joint;
    switch (TypeOf(L.joint)) {
      case JointType::kFixed:
        joint = KDL::Joint(L.joint_name, KDL::Joint::None);
        break;
      case JointType::kRevolute:
        joint = KDL::Joint(L.joint_name, ToKdl(L.placement.p),
                           ToKdl(Vector3(L.placement.R * std::get<RevoluteJoint>(L.joint).axis)),
                           KDL::Joint::RotAxis);
        break;
      case JointType::kPrismatic:
        joint = KDL::Joint(L.joint_name, ToKdl(L.placement.p),
                           ToKdl(Vector3(L.placement.R * std::get<PrismaticJoint>(L.joint).axis)),
                           KDL::Joint::TransAxis);
        break;
      default:
        throw Error("ToKdlChain: joint '" + L.joint_name + "' has no KDL equivalent");
    }
    const Matrix3 Ic = L.inertia.inertia_com();
    const KDL::RigidBodyInertia inertia(
        L.inertia.mass(), ToKdl(L.inertia.com()),
        KDL::RotationalInertia(Ic(0, 0), Ic(1, 1), Ic(2, 2), Ic(0, 1), Ic(0, 2), Ic(1, 2)));
    chain.addSegment(KDL::Segment(L.name, joint, tip, inertia));
  }
  return chain;
}

}  // namespace motid::testing
