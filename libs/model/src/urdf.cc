// URDF reading: a TinyXML pass for locations, joint types and the spherical-joint markers, then
// urdfdom for the document's content, then a depth-first walk that builds the Model.
#include "motid/model/urdf.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "motid/core/error.h"
#include "urdf_internal.h"

namespace motid {

namespace {

namespace fs = std::filesystem;
using internal::FormatDouble;

std::string Quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// ---- the TinyXML pass ---------------------------------------------------------------------------

struct SphericalMarker {
  std::string name;
  std::array<std::string, 3> joints;
  int line = 0;
};

// What the raw document tells beyond urdfdom: where elements are, the order of the joints, and
// the spherical-joint markers.
struct DocumentIndex {
  std::string file;
  std::map<std::string, int> link_line;
  std::map<std::string, int> joint_line;
  std::map<std::string, int> joint_order;
  std::vector<SphericalMarker> sphericals;

  std::string At(int line) const {
    return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
  }
  std::string Link(const std::string& name) const {
    const auto it = link_line.find(name);
    return At(it == link_line.end() ? 0 : it->second) + "link " + Quoted(name);
  }
  std::string Joint(const std::string& name) const {
    const auto it = joint_line.find(name);
    return At(it == joint_line.end() ? 0 : it->second) + "joint " + Quoted(name);
  }
  std::string Marker(const SphericalMarker& m) const {
    return At(m.line) + "<" + internal::kSphericalElement + "> " + Quoted(m.name);
  }
};

// Follows the parent links from every link; a walk that comes back to a link of its own path is a
// cycle (each link is visited once over all walks).
void CheckNoCycle(const DocumentIndex& index, const std::map<std::string, std::string>& joint_of,
                  const std::map<std::string, std::string>& parent_of) {
  std::map<std::string, int> state;  // 1: on the current path, 2: known to reach a root
  for (const auto& [start, unused] : parent_of) {
    std::vector<std::string> path;
    std::string link = start;
    while (true) {
      const int s = state[link];
      if (s == 2) break;
      if (s == 1) {
        // The cycle is the part of the path from `link` on.
        std::string joints;
        const auto from = std::find(path.begin(), path.end(), link);
        for (auto it = from; it != path.end(); ++it)
          joints += (joints.empty() ? "" : ", ") + Quoted(joint_of.at(*it));
        throw Error(index.Joint(joint_of.at(link)) + ": the joints " + joints +
                    " form a cycle; a URDF is a tree");
      }
      state[link] = 1;
      path.push_back(link);
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second;
    }
    for (const std::string& l : path) state[l] = 2;
  }
}

DocumentIndex IndexDocument(const std::string& xml, const std::string& file) {
  DocumentIndex index;
  index.file = file;
  internal::CheckUrdfText(xml, file);
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error()) {
    throw Error(file + ":" + std::to_string(doc.ErrorRow()) + ":" + std::to_string(doc.ErrorCol()) +
                ": malformed XML: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) throw Error(file + ": no <robot> element");
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e != nullptr;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) throw Error(index.At(e->Row()) + "<link> without a name");
    if (const auto [it, added] = index.link_line.emplace(name, e->Row()); !added)
      throw Error(index.At(e->Row()) + "link " + Quoted(name) + " is defined twice (also on line " +
                  std::to_string(it->second) + ")");
  }
  static const std::set<std::string> kTypes = {"revolute", "continuous", "prismatic", "fixed",
                                               "floating"};
  std::map<std::string, std::string> parent_joint, parent_link;  // by child link
  int order = 0;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e != nullptr;
       e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    if (name == nullptr) throw Error(index.At(e->Row()) + "<joint> without a name");
    if (const auto [it, added] = index.joint_line.emplace(name, e->Row()); !added)
      throw Error(index.At(e->Row()) + "joint " + Quoted(name) +
                  " is defined twice (also on line " + std::to_string(it->second) + ")");
    const TiXmlElement* parent = e->FirstChildElement("parent");
    const TiXmlElement* child = e->FirstChildElement("child");
    if (parent != nullptr && child != nullptr && parent->Attribute("link") != nullptr &&
        child->Attribute("link") != nullptr) {
      const std::string c = child->Attribute("link");
      if (const auto [it, added] = parent_joint.emplace(c, name); !added)
        throw Error(index.Joint(name) + ": link " + Quoted(c) + " is already the child of joint " +
                    Quoted(it->second) + " (line " + std::to_string(index.joint_line[it->second]) +
                    "); every link of a URDF tree has one parent");
      parent_link.emplace(c, parent->Attribute("link"));
    }
    index.joint_order.emplace(name, order++);
    const char* type = e->Attribute("type");
    const std::string where = index.Joint(name);
    if (type == nullptr) throw Error(where + ": no type");
    if (std::string(type) == "planar")
      throw Error(where + ": planar joints are not supported (motid has no planar joint type)");
    if (kTypes.count(type) == 0) {
      throw Error(where + ": unknown joint type " + Quoted(type) +
                  " (expected revolute, continuous, prismatic, fixed or floating)");
    }
  }
  CheckNoCycle(index, parent_joint, parent_link);
  for (const TiXmlElement* e = robot->FirstChildElement(internal::kSphericalElement); e != nullptr;
       e = e->NextSiblingElement(internal::kSphericalElement)) {
    SphericalMarker m;
    m.line = e->Row();
    const char* name = e->Attribute("name");
    const char* joints = e->Attribute("joints");
    if (name == nullptr || *name == '\0')
      throw Error(index.At(m.line) + "<" + internal::kSphericalElement + "> without a name");
    m.name = name;
    std::vector<std::string> list;
    std::istringstream in(joints == nullptr ? "" : joints);
    for (std::string s; in >> s;) list.push_back(s);
    if (list.size() != 3) {
      throw Error(index.Marker(m) + ": attribute 'joints' must list three joint names, got " +
                  std::to_string(list.size()));
    }
    std::copy(list.begin(), list.end(), m.joints.begin());
    index.sphericals.push_back(std::move(m));
  }
  return index;
}

// ---- urdfdom, with its console messages turned into the exception text ------------------------

class MessageCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, const std::string& file) {
  // urdfdom reports through the process-wide console_bridge handler, and for some faults (e.g. a
  // bad inertial) still returns a model: any error message means failure. The handler is global,
  // so parses are serialised.
  static std::mutex mutex;
  MessageCollector collector;
  urdf::ModelInterfaceSharedPtr model;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    const console_bridge::LogLevel level = console_bridge::getLogLevel();
    console_bridge::useOutputHandler(&collector);
    if (level > console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      collector.errors.push_back(e.what());
    }
    console_bridge::setLogLevel(level);
    console_bridge::useOutputHandler(previous);
  }
  if (collector.errors.empty() && model) return model;
  std::string message = file + ": ";
  for (size_t k = 0; k < collector.errors.size(); ++k)
    message += (k > 0 ? "; " : "") + collector.errors[k];
  if (collector.errors.empty()) message += "urdfdom could not read the document";
  throw Error(message);
}

// ---- conversions -------------------------------------------------------------------------------

Vector3 ToVector(const urdf::Vector3& v) { return Vector3(v.x, v.y, v.z); }

Transform ToTransform(const urdf::Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return Transform(q.normalized().toRotationMatrix(), ToVector(pose.position));
}

double FromUrdfLimit(double x) {
  if (x >= internal::kUrdfInfinity) return std::numeric_limits<double>::infinity();
  if (x <= -internal::kUrdfInfinity) return -std::numeric_limits<double>::infinity();
  return x;
}

std::string FormatVector(const Vector3& v) {
  return FormatDouble(v.x()) + " " + FormatDouble(v.y()) + " " + FormatDouble(v.z());
}

// Rules for inertias read from a file (stricter than Model, which accepts any positive
// semi-definite spatial inertia).
void CheckInertia(double mass, const Matrix3& inertia_com, const std::string& where) {
  if (!std::isfinite(mass) || mass < 0.0)
    throw Error(where + ": mass must be finite and non-negative, got " + FormatDouble(mass));
  if (!inertia_com.allFinite()) throw Error(where + ": inertia is not finite");
  if (mass == 0.0) {
    if (!inertia_com.isZero(0.0)) throw Error(where + ": massless link with non-zero inertia");
    return;
  }
  const Vector3 moments = Eigen::SelfAdjointEigenSolver<Matrix3>(inertia_com).eigenvalues();
  if (!(moments[0] > 0.0)) {
    throw Error(where +
                ": inertia about the centre of mass is not positive definite (principal "
                "moments " +
                FormatVector(moments) + ")");
  }
  if (moments[0] + moments[1] < moments[2] - 1e-9 * moments.sum()) {
    throw Error(where + ": principal moments of inertia " + FormatVector(moments) +
                " violate the triangle inequality");
  }
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// ---- the tree walk -----------------------------------------------------------------------------

class UrdfBuilder {
 public:
  UrdfBuilder(const urdf::ModelInterface& urdf, const DocumentIndex& index,
              const UrdfOptions& options, fs::path base_directory)
      : urdf_(urdf),
        index_(index),
        options_(options),
        base_directory_(std::move(base_directory)),
        builder_(urdf.getName()) {}

  UrdfModel Build() {
    IndexSphericals();
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw Error(index_.file + ": no root link");
    if (root->name == "world") {
      for (const urdf::JointSharedPtr& joint : SortedChildJoints(*root))
        AddSubtree(*joint, -1, /*world_joint=*/true);
    } else {
      const int i = AddLink(*root, -1, options_.floating_base ? Joint(FreeJoint{}) : FixedJoint{},
                            Transform::Identity(), RootJointName(), JointLimits());
      for (const urdf::JointSharedPtr& joint : SortedChildJoints(*root)) AddSubtree(*joint, i);
    }
    UrdfModel out;
    try {
      out.model = builder_.Finalize();
    } catch (const Error& e) {
      throw Error(index_.file + ": " + e.what());
    }
    out.visuals = std::move(visuals_);
    out.collisions = std::move(collisions_);
    out.warnings = std::move(warnings_);
    return out;
  }

 private:
  std::vector<urdf::JointSharedPtr> SortedChildJoints(const urdf::Link& link) const {
    std::vector<urdf::JointSharedPtr> joints = link.child_joints;
    auto order = [&](const urdf::JointSharedPtr& j) {
      const auto it = index_.joint_order.find(j->name);
      return it == index_.joint_order.end() ? 0 : it->second;
    };
    std::stable_sort(joints.begin(), joints.end(),
                     [&](const auto& a, const auto& b) { return order(a) < order(b); });
    return joints;
  }

  std::string RootJointName() const {
    auto taken = [&](const std::string& n) {
      if (urdf_.joints_.count(n) > 0) return true;
      for (const SphericalMarker& m : index_.sphericals)
        if (m.name == n) return true;
      return false;
    };
    std::string name = options_.root_joint_name;
    for (int k = 1; taken(name); ++k) name = options_.root_joint_name + "_" + std::to_string(k);
    return name;
  }

  const urdf::Joint& FindJoint(const std::string& name, const SphericalMarker& m) const {
    const auto it = urdf_.joints_.find(name);
    if (it == urdf_.joints_.end())
      throw Error(index_.Marker(m) + ": joint " + Quoted(name) + " not found");
    return *it->second;
  }

  // Checks each marked triple and records its first joint.
  void IndexSphericals() {
    std::set<std::string> used;
    for (const SphericalMarker& m : index_.sphericals) {
      const std::string where = index_.Marker(m);
      std::array<const urdf::Joint*, 3> j{};
      for (int k = 0; k < 3; ++k) {
        j[k] = &FindJoint(m.joints[k], m);
        if (!used.insert(m.joints[k]).second)
          throw Error(where + ": joint " + Quoted(m.joints[k]) + " is used twice");
        if (j[k]->type != urdf::Joint::REVOLUTE && j[k]->type != urdf::Joint::CONTINUOUS) {
          throw Error(where + ": joint " + Quoted(m.joints[k]) + " must be revolute or continuous");
        }
      }
      for (int k = 0; k < 2; ++k) {
        if (j[k]->child_link_name != j[k + 1]->parent_link_name) {
          throw Error(where + ": joint " + Quoted(j[k + 1]->name) + " must have the child of " +
                      Quoted(j[k]->name) + " as its parent");
        }
        const urdf::LinkConstSharedPtr link = urdf_.getLink(j[k]->child_link_name);
        if (InertiaOf(*link).mass() != 0.0 || link->child_joints.size() != 1 ||
            !link->visual_array.empty() || !link->collision_array.empty()) {
          throw Error(where + ": intermediate link " + Quoted(link->name) +
                      " must be massless, without geometry and with one child joint");
        }
      }
      for (int k = 1; k < 3; ++k) {
        const Transform origin = ToTransform(j[k]->parent_to_joint_origin_transform);
        if (origin.p.norm() > 1e-9 || (origin.R - Matrix3::Identity()).norm() > 1e-9) {
          throw Error(where + ": joint " + Quoted(j[k]->name) +
                      " must have an identity origin (all three axes through one point)");
        }
      }
      std::array<Vector3, 3> axis;
      for (int k = 0; k < 3; ++k) {
        axis[k] = ToVector(j[k]->axis);
        if (!(axis[k].norm() > 1e-12)) throw Error(where + ": zero axis of " + Quoted(j[k]->name));
        axis[k].normalize();
      }
      // With identity origins the three joint frames coincide at q = 0: the axes compare directly.
      if (std::abs(axis[0].dot(axis[1])) > 1e-9 || std::abs(axis[1].dot(axis[2])) > 1e-9 ||
          std::abs(axis[0].dot(axis[2])) > 1e-9)
        throw Error(where + ": the three joint axes must be mutually orthogonal");
      first_of_triple_.emplace(m.joints[0], &m);
    }
  }

  SpatialInertia InertiaOf(const urdf::Link& link) {
    if (!link.inertial) return SpatialInertia();
    const urdf::Inertial& in = *link.inertial;
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const std::string where = index_.Link(link.name) + " <inertial>";
    if (std::isfinite(in.mass) && in.mass > 0.0 && I.isZero(0.0)) {
      // A point mass: the choice is the caller's (UrdfOptions::zero_inertia).
      const std::string mass = FormatDouble(in.mass) + " kg";
      switch (options_.zero_inertia) {
        case UrdfZeroInertia::kReject:
          throw Error(where + ": mass " + mass +
                      " with an all-zero inertia tensor (a point mass); to read it, choose "
                      "point_mass or accept_zero (UrdfOptions::zero_inertia, docs/urdf.md)");
        case UrdfZeroInertia::kPointMass:
          if (!(options_.point_mass_inertia > 0.0) || !std::isfinite(options_.point_mass_inertia))
            throw Error(index_.file + ": UrdfOptions::point_mass_inertia must be positive, got " +
                        FormatDouble(options_.point_mass_inertia));
          I = Matrix3::Identity() * options_.point_mass_inertia;
          warnings_.push_back(
              where + ": mass " + mass + " with zero inertia read as a point mass (" +
              FormatDouble(options_.point_mass_inertia) + " kg m^2 on the diagonal)");
          break;
        case UrdfZeroInertia::kAcceptZero:
          warnings_.push_back(where + ": mass " + mass +
                              " with zero inertia kept as a point mass (zero inertia)");
          return SpatialInertia(in.mass, ToTransform(in.origin).p, Matrix3::Zero());
      }
    }
    CheckInertia(in.mass, I, where);
    const Transform frame = ToTransform(in.origin);
    return SpatialInertia(in.mass, frame.p, frame.R * I * frame.R.transpose());
  }

  int AddLink(const urdf::Link& link, int parent, const Joint& joint, const Transform& placement,
              const std::string& joint_name, const JointLimits& limits) {
    const SpatialInertia inertia = InertiaOf(link);
    int i = -1;
    try {
      i = builder_.AddLink(link.name, parent, joint, placement, inertia, joint_name);
      builder_.SetLimits(i, limits);
    } catch (const Error& e) {
      throw Error(index_.file + ": " + e.what());
    }
    if (options_.read_geometry) {
      for (const urdf::VisualSharedPtr& v : link.visual_array) {
        std::optional<LinkGeometry> found =
            ToLinkGeometry(*v->geometry, v->origin, i, v->name, link.name, "visual");
        if (!found) continue;
        LinkGeometry& g = *found;
        g.material = v->material_name;
        if (v->material) {
          const urdf::Color& c = v->material->color;
          g.color = Eigen::Vector4d(c.r, c.g, c.b, c.a);
          if (g.material.empty()) g.material = v->material->name;
        }
        visuals_.push_back(std::move(g));
      }
      for (const urdf::CollisionSharedPtr& c : link.collision_array) {
        std::optional<LinkGeometry> g =
            ToLinkGeometry(*c->geometry, c->origin, i, c->name, link.name, "collision");
        if (g) collisions_.push_back(std::move(*g));
      }
    }
    return i;
  }

  Vector3 Axis(const urdf::Joint& joint) const {
    const Vector3 axis = ToVector(joint.axis);
    if (!(axis.norm() > 1e-12) || !axis.allFinite())
      throw Error(index_.Joint(joint.name) + ": axis " + FormatVector(axis) +
                  " is not a direction");
    return axis;
  }

  // Adds the link that `joint` leads to (or, for the first joint of a spherical triple, the child
  // of the third joint) and everything below it.
  void AddSubtree(const urdf::Joint& joint, int parent, bool world_joint = false) {
    const std::string where = index_.Joint(joint.name);
    Joint type;
    std::string joint_name = joint.name;
    std::string child = joint.child_link_name;
    JointLimits limits;
    const auto marker = first_of_triple_.find(joint.name);
    if (marker != first_of_triple_.end()) {
      type = SphericalJoint{};
      joint_name = marker->second->name;
      child = urdf_.getJoint(marker->second->joints[2])->child_link_name;
    } else {
      switch (joint.type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
          type = RevoluteJoint{Axis(joint)};
          break;
        case urdf::Joint::PRISMATIC:
          type = PrismaticJoint{Axis(joint)};
          break;
        case urdf::Joint::FIXED:
          type = FixedJoint{};
          break;
        case urdf::Joint::FLOATING:
          type = FreeJoint{};
          break;
        default:
          throw Error(where + ": unsupported joint type");
      }
      if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::PRISMATIC) {
        limits.lower = FromUrdfLimit(joint.limits->lower);
        limits.upper = FromUrdfLimit(joint.limits->upper);
        if (!(limits.lower <= limits.upper)) {
          throw Error(where + ": lower limit " + FormatDouble(limits.lower) +
                      " exceeds upper limit " + FormatDouble(limits.upper));
        }
      }
      if (joint.limits &&
          (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
           joint.type == urdf::Joint::PRISMATIC)) {
        limits.velocity = FromUrdfLimit(joint.limits->velocity);
        limits.effort = FromUrdfLimit(joint.limits->effort);
      }
    }
    if (world_joint && options_.floating_base) {
      if (std::holds_alternative<FixedJoint>(type))
        type = FreeJoint{};
      else if (!std::holds_alternative<FreeJoint>(type))
        throw Error(where +
                    ": floating_base needs the joints from 'world' to be fixed or floating");
    }
    const urdf::LinkConstSharedPtr link = urdf_.getLink(child);
    const int i = AddLink(*link, parent, type, ToTransform(joint.parent_to_joint_origin_transform),
                          joint_name, limits);
    for (const urdf::JointSharedPtr& j : SortedChildJoints(*link)) AddSubtree(*j, i);
  }

  // The element's geometry, or nullopt for a mesh that is not found and may be skipped.
  std::optional<LinkGeometry> ToLinkGeometry(const urdf::Geometry& geometry,
                                             const urdf::Pose& origin, int link,
                                             const std::string& name, const std::string& link_name,
                                             const char* kind) {
    LinkGeometry g;
    g.link = link;
    g.name = name;
    g.origin = ToTransform(origin);
    switch (geometry.type) {
      case urdf::Geometry::BOX:
        g.geometry = BoxGeometry{ToVector(static_cast<const urdf::Box&>(geometry).dim)};
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(geometry);
        g.geometry = CylinderGeometry{c.radius, c.length};
        break;
      }
      case urdf::Geometry::SPHERE:
        g.geometry = SphereGeometry{static_cast<const urdf::Sphere&>(geometry).radius};
        break;
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(geometry);
        MeshGeometry mesh;
        mesh.filename = m.filename;
        mesh.scale = ToVector(m.scale);
        const std::string where = index_.Link(link_name) + " " + kind;
        try {
          mesh.path = ResolveMesh(m.filename, where);
        } catch (const MissingMesh& e) {
          if (options_.missing_meshes == UrdfMissingMesh::kReject) throw Error(e.message);
          warnings_.push_back(e.message + "; the " + kind + " is skipped");
          return std::nullopt;
        }
        if (options_.load_meshes) mesh.mesh = Load(mesh.path, mesh.scale, where);
        g.geometry = std::move(mesh);
        break;
      }
    }
    return g;
  }

  // Thrown by ResolveMesh for a file that is not there (as opposed to a malformed URI).
  struct MissingMesh {
    std::string message;
  };

  std::string ResolveMesh(const std::string& filename, const std::string& where) {
    constexpr std::string_view kPackage = "package://", kFile = "file://";
    if (filename.rfind(kPackage, 0) == 0) {
      const std::string rest = filename.substr(kPackage.size());
      const size_t slash = rest.find('/');
      if (slash == std::string::npos || slash == 0)
        throw Error(where + ": malformed mesh URI " + Quoted(filename));
      const std::string package = rest.substr(0, slash), relative = rest.substr(slash + 1);
      const std::vector<std::string> dirs = internal::PackageSearchPath(options_);
      auto folder = package_folders_.find(package);
      if (folder == package_folders_.end())
        folder =
            package_folders_.emplace(package, internal::FindPackageFolder(package, dirs)).first;
      std::string searched;
      for (const std::string& d : dirs) searched += (searched.empty() ? "" : ", ") + d;
      if (!folder->second)
        throw MissingMesh{where + ": mesh file " + Quoted(filename) + ": package " +
                          Quoted(package) +
                          " not found (package paths: " + (searched.empty() ? "none" : searched) +
                          "; set MOTID_PACKAGE_PATH or ROS_PACKAGE_PATH)"};
      const fs::path p = fs::path(*folder->second) / relative;
      if (!IsFile(p))
        throw MissingMesh{where + ": mesh file " + Quoted(filename) + " not found (package " +
                          Quoted(package) + " is " + *folder->second + ")"};
      return Absolute(p);
    }
    fs::path p = filename.rfind(kFile, 0) == 0 ? fs::path(filename.substr(kFile.size()))
                                               : fs::path(filename);
    if (p.is_relative()) p = base_directory_ / p;
    if (!IsFile(p)) throw MissingMesh{where + ": mesh file " + Quoted(p.string()) + " not found"};
    return Absolute(p);
  }

  static std::string Absolute(const fs::path& p) {
    std::error_code ec;
    const fs::path a = fs::absolute(p, ec);
    return (ec ? p : a).lexically_normal().string();
  }

  std::shared_ptr<const TriangleMesh> Load(const std::string& path, const Vector3& scale,
                                           const std::string& where) {
    const auto key = std::make_tuple(path, scale.x(), scale.y(), scale.z());
    const auto it = mesh_cache_.find(key);
    if (it != mesh_cache_.end()) return it->second;
    std::shared_ptr<const TriangleMesh> mesh;
    try {
      mesh = std::make_shared<const TriangleMesh>(LoadMesh(path, scale));
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    mesh_cache_.emplace(key, mesh);
    return mesh;
  }

  const urdf::ModelInterface& urdf_;
  const DocumentIndex& index_;
  const UrdfOptions& options_;
  const fs::path base_directory_;
  ModelBuilder builder_;
  std::map<std::string, const SphericalMarker*> first_of_triple_;
  std::map<std::tuple<std::string, double, double, double>, std::shared_ptr<const TriangleMesh>>
      mesh_cache_;
  std::vector<LinkGeometry> visuals_, collisions_;
  std::vector<std::string> warnings_;
  std::map<std::string, std::optional<std::string>> package_folders_;  // found, or not
};

UrdfModel ParseDocument(const std::string& xml, const std::string& file, const UrdfOptions& options,
                        const fs::path& base_directory) {
  const DocumentIndex index = IndexDocument(xml, file);
  const urdf::ModelInterfaceSharedPtr urdf = ParseWithUrdfdom(xml, file);
  return UrdfBuilder(*urdf, index, options, base_directory).Build();
}

}  // namespace

UrdfModel ParseUrdfModel(const std::string& xml, const std::string& display_name,
                         const UrdfOptions& options) {
  return ParseDocument(xml, display_name, options, fs::path(options.base_directory));
}

UrdfModel ReadUrdfModel(const std::string& path, const UrdfOptions& options) {
  const fs::path base = options.base_directory.empty() ? fs::path(path).parent_path()
                                                       : fs::path(options.base_directory);
  return ParseDocument(internal::ReadUrdfText(path), path, options, base);
}

Model ParseUrdf(const std::string& xml, const std::string& display_name,
                const UrdfOptions& options) {
  return ParseUrdfModel(xml, display_name, options).model;
}

Model ReadUrdf(const std::string& path, const UrdfOptions& options) {
  return ReadUrdfModel(path, options).model;
}

}  // namespace motid
