#include "motid/cmtm/state_report.h"

#include <cmath>
#include <iomanip>

#include "motid/cmtm/data.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/core/error.h"
#include "motid/model/coordinate_names.h"
#include "motid/spatial/so3.h"

namespace motid {

namespace {

std::string CoordinateRange(const Link& link) {
  if (link.nv == 0) return "-";
  if (link.nv == 1) return "q[" + std::to_string(link.idx_v) + "]";
  return "q[" + std::to_string(link.idx_v) + ".." + std::to_string(link.idx_v + link.nv - 1) + "]";
}

void Row(std::ostream& out, std::string_view label, const Eigen::Ref<const VectorX>& values,
         std::string_view unit) {
  out << "  " << std::left << std::setw(22) << label << std::right << '[';
  for (Eigen::Index k = 0; k < values.size(); ++k) {
    if (k == 3 && values.size() == 6) out << " |";
    // Values that round to zero print as 0.000000 rather than -0.000000.
    const double x = std::abs(values[k]) < 5e-7 ? 0.0 : values[k];
    out << std::setw(k == 0 ? 10 : 11) << x;
  }
  out << "]  " << unit << '\n';
}

}  // namespace

StateReport EvaluateState(const Model& model, const VectorX& q, const VectorX& qd,
                          const VectorX& qdd) {
  // Two workspaces: inverse dynamics leaves the gravity offset in vdot and does not update the
  // world poses, so the true motion comes from forward kinematics.
  Data kinematics(model);
  Data dynamics(model);
  ComputeForwardKinematics(model, q, qd, qdd, &kinematics);
  ComputeInverseDynamics(model, q, qd, qdd, &dynamics);

  StateReport result;
  result.q = q;
  result.qd = qd;
  result.qdd = qdd;
  result.tau = dynamics.tau;
  result.links.resize(model.num_links());
  bool finite = result.tau.allFinite();
  for (int i = 0; i < model.num_links(); ++i) {
    LinkStateReport& link = result.links[i];
    link.world = GetWorldMotion(kinematics, i);
    link.rotation_vector = LogSO3(link.world.rotation);
    link.force = dynamics.f[i];
    link.joint_force = dynamics.f_joint[i];
    finite = finite && link.world.position.allFinite() && link.world.rotation.allFinite() &&
             link.world.linear_velocity.allFinite() && link.world.angular_velocity.allFinite() &&
             link.world.linear_acceleration.allFinite() &&
             link.world.angular_acceleration.allFinite() && link.force.allFinite() &&
             link.joint_force.allFinite();
  }
  if (!finite) throw ComputationError("the dynamics produced non-finite values at this state");
  return result;
}

void WriteStateTable(const Model& model, const StateReport& result, std::ostream& out) {
  out << std::fixed << std::setprecision(6);
  out << "model " << model.name() << ": " << model.num_links() << " links, nv = " << model.nv()
      << ", gravity [" << model.gravity().transpose() << "] m/s^2\n";
  out << "world frame for poses, velocities and accelerations; link frame for forces "
         "[force | moment]\n";
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    const LinkStateReport& r = result.links[i];
    out << "\nlink " << link.name << "  (parent "
        << (link.parent < 0 ? std::string("world") : model.link(link.parent).name) << ", joint "
        << link.joint_name << ": " << JointTypeName(TypeOf(link.joint)) << ", "
        << CoordinateRange(link) << ")\n";
    Row(out, "position", r.world.position, "m");
    Row(out, "rotation vector", r.rotation_vector, "rad");
    Row(out, "linear velocity", r.world.linear_velocity, "m/s");
    Row(out, "angular velocity", r.world.angular_velocity, "rad/s");
    Row(out, "linear acceleration", r.world.linear_acceleration, "m/s^2");
    Row(out, "angular acceleration", r.world.angular_acceleration, "rad/s^2");
    Row(out, "link force f_i", r.force, "N | N m");
    Row(out, "joint force", r.joint_force, "N | N m");
  }
  out << "\njoint torques tau (N m for rotational, N for translational coordinates)\n";
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    if (link.nv == 0) continue;
    Row(out, link.joint_name + " " + CoordinateRange(link), result.tau.segment(link.idx_v, link.nv),
        JointTypeName(TypeOf(link.joint)));
  }
}

void WriteStateReportMembers(const Model& model, const std::string& model_spec,
                             const StateReport& result, JsonWriter* json_writer) {
  JsonWriter& json = *json_writer;
  json.Key("model");
  json.BeginObject();
  json.Member("spec", model_spec);
  json.Member("name", model.name());
  json.Member("num_links", model.num_links());
  json.Member("nv", model.nv());
  json.Member("gravity", model.gravity());
  json.Key("coordinates");  // the names of q's entries (OpenSim's for an .osim model)
  json.BeginArray();
  for (const std::string& name : CoordinateNames(model)) json.String(name);
  json.EndArray();
  json.EndObject();
  json.Key("state");
  json.BeginObject();
  json.Member("q", result.q);
  json.Member("qd", result.qd);
  json.Member("qdd", result.qdd);
  json.EndObject();
  json.Key("frames");
  json.BeginObject();
  json.Member("motion", "world");
  json.Member("forces", "link");
  json.EndObject();
  json.Key("links");
  json.BeginArray();
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    const LinkStateReport& r = result.links[i];
    json.BeginObject();
    json.Member("index", i);
    json.Member("name", link.name);
    json.Key("parent");
    if (link.parent < 0) {
      json.Null();
    } else {
      json.String(model.link(link.parent).name);
    }
    json.Member("joint", link.joint_name);
    json.Member("joint_type", JointTypeName(TypeOf(link.joint)));
    json.Member("position", r.world.position);
    json.Member("rotation_vector", r.rotation_vector);
    json.Key("rotation_matrix");
    json.Matrix(r.world.rotation);
    json.Member("linear_velocity", r.world.linear_velocity);
    json.Member("angular_velocity", r.world.angular_velocity);
    json.Member("linear_acceleration", r.world.linear_acceleration);
    json.Member("angular_acceleration", r.world.angular_acceleration);
    json.Member("force", r.force);
    json.Member("joint_force", r.joint_force);
    json.EndObject();
  }
  json.EndArray();
  json.Key("joints");
  json.BeginArray();
  for (int i = 0; i < model.num_links(); ++i) {
    const Link& link = model.link(i);
    if (link.nv == 0) continue;
    json.BeginObject();
    json.Member("name", link.joint_name);
    json.Member("link", link.name);
    json.Member("type", JointTypeName(TypeOf(link.joint)));
    json.Member("index", link.idx_v);
    json.Member("tau", result.tau.segment(link.idx_v, link.nv));
    json.EndObject();
  }
  json.EndArray();
  json.Member("tau", result.tau);
}

}  // namespace motid
