// URDF reading (urdfdom) and writing, with the link geometry that URDF carries alongside the
// kinematic tree. Conventions are summarised in docs/urdf.md.
//
// Reading maps URDF onto a Model as follows.
//  - Joints: revolute and continuous -> RevoluteJoint, prismatic -> PrismaticJoint, fixed ->
//    FixedJoint, floating -> FreeJoint. planar and unknown types throw. The joint origin (xyz, rpy)
//    becomes Link::placement and the axis (in the joint frame, default x) the joint axis, so the
//    link pose is A(origin) A_J(q) as in Model. Dynamics, safety, calibration and mimic elements
//    are ignored (a mimic joint stays an independent coordinate).
//  - Limits: lower/upper/velocity/effort of revolute and prismatic joints go to Link::limits;
//    continuous joints have no position limits and keep velocity/effort when given. A value of
//    magnitude >= the largest double (1.7976931348623157e308) reads as infinite; the writer uses it
//    for infinite limits, since URDF has no way to write infinity.
//  - Inertia: the URDF inertial frame (origin xyz, rpy) sits at the centre of mass and the tensor
//    is given in its axes; it is rotated into the link frame, Ic_link = R Ic R^T, c = xyz. A link
//    without <inertial> is massless. With mass > 0 the inertia about the centre of mass must be
//    positive definite and its principal moments must satisfy the triangle inequality
//    (I1 + I2 >= I3, within 1e-9 of the trace); a massless link must have zero inertia.
//  - Tree: links are ordered depth-first from the root, children in the document order of their
//    joints, so parent(i) < i. The URDF root link becomes link 0 with a FixedJoint to the world
//    (a FreeJoint if UrdfOptions::floating_base), at the identity placement, named
//    UrdfOptions::root_joint_name. A root link named "world" is dropped and the joints leaving it
//    connect their child links to the world (with floating_base, fixed ones become FreeJoints at
//    the same origin).
//  - Spherical joints, which URDF lacks, are written as three revolute or continuous joints about
//    mutually orthogonal axes through one point, marked by a robot-level element that urdfdom
//    ignores:
//      <motid_spherical name="hip_r" joints="hip_r_x hip_r_y hip_r_z"/>
//    `joints` lists the three joints from parent to child. The second and third joints must have
//    identity origins and the two links between them must be massless, without geometry and
//    without other children. The triple becomes one SphericalJoint named `name`, with the first
//    joint's origin as placement, connecting the first joint's parent to the third joint's child;
//    the two intermediate links disappear, and position limits of the triple do not carry over.
//  - Geometry: <visual> and <collision> elements (box, cylinder, sphere, mesh) are kept per link
//    in UrdfModel. Mesh filenames may be absolute, relative to the URDF file's folder (see
//    UrdfOptions::base_directory), file:// URIs, or package://pkg/path URIs, searched for in
//    UrdfOptions::package_paths, then MOTID_PACKAGE_PATH, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH
//    (see docs/urdf.md). A mesh file that does not exist throws, or is skipped with a warning
//    (UrdfOptions::missing_meshes). Materials are kept as a name and an rgba colour; textures
//    are ignored.
// Errors throw motid::Error with the file (display name), the line where known and the link or
// joint at fault.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "motid/model/mesh.h"
#include "motid/model/model.h"
#include "motid/spatial/transform.h"
#include "motid/spatial/types.h"

namespace motid {

/// What the reader does with a link that has mass but an all-zero inertia tensor (a point mass,
/// as some identification tools write).
enum class UrdfZeroInertia {
  kReject,      ///< an error naming the link (the default)
  kPointMass,   ///< UrdfOptions::point_mass_inertia on the diagonal, so the tensor stays positive
                ///< definite (for algorithms that need every link inertia invertible)
  kAcceptZero,  ///< kept exactly zero: a point mass at the centre of mass
};

/// What the reader does with a mesh file it cannot find.
enum class UrdfMissingMesh {
  kReject,           ///< an error naming the link, the file and the folders searched
  kSkipWithWarning,  ///< the <visual>/<collision> element is dropped and UrdfModel::warnings
                     ///< says so (the kinematics and inertias do not depend on meshes)
};

struct UrdfOptions {
  /// Give the root link a FreeJoint to the world instead of a FixedJoint (a floating base on
  /// request for a fixed-root URDF).
  bool floating_base = false;
  /// Name of the joint between the URDF root link and the world; when a URDF joint already has
  /// this name, "_1", "_2", ... is appended. Unused for a URDF rooted at "world".
  std::string root_joint_name = "root_joint";
  /// Folders searched first, in order, for package://pkg/path (docs/urdf.md): `dir/pkg/path`,
  /// `dir/path` when the folder itself is named `pkg`, `dir/share/pkg/path`, and below `dir` a
  /// package folder of that name (holding package.xml, as ROS finds packages).
  std::vector<std::string> package_paths;
  /// Also search, after package_paths and in this order, the ':'-separated folders of the
  /// environment variables MOTID_PACKAGE_PATH, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH.
  bool use_ros_package_path = true;
  /// A mesh file that cannot be found: error, or skip the element with a warning.
  UrdfMissingMesh missing_meshes = UrdfMissingMesh::kReject;
  /// A link with mass > 0 and an all-zero inertia tensor.
  UrdfZeroInertia zero_inertia = UrdfZeroInertia::kReject;
  /// [kg m^2] diagonal given to such a tensor with UrdfZeroInertia::kPointMass; > 0.
  double point_mass_inertia = 1e-9;
  /// Folder that relative mesh filenames refer to. Empty: the URDF file's folder for ReadUrdf*,
  /// the current directory for ParseUrdf*.
  std::string base_directory;
  /// Read <visual> and <collision> geometry and check that mesh files exist. When false, geometry
  /// is skipped entirely (UrdfModel::visuals and collisions stay empty).
  bool read_geometry = true;
  /// Also load every mesh (scaled) with LoadMesh into MeshGeometry::mesh; a file used with the
  /// same scale several times is loaded once.
  bool load_meshes = false;
};

/// Axis-aligned box centred on the geometry frame; full edge lengths [m].
struct BoxGeometry {
  Vector3 size = Vector3::Zero();
};
/// Cylinder along the z axis of the geometry frame, centred on its origin [m].
struct CylinderGeometry {
  double radius = 0.0;
  double length = 0.0;
};
/// Sphere centred on the geometry frame's origin [m].
struct SphereGeometry {
  double radius = 0.0;
};
/// A mesh file in the geometry frame, its vertices scaled per axis by `scale`.
struct MeshGeometry {
  std::string filename;  ///< as written in the URDF (may be a package:// or file:// URI)
  std::string path;      ///< resolved absolute file path; empty if not resolved
  Vector3 scale = Vector3::Ones();
  std::shared_ptr<const TriangleMesh> mesh;  ///< scaled mesh if UrdfOptions::load_meshes
};
using Geometry = std::variant<BoxGeometry, CylinderGeometry, SphereGeometry, MeshGeometry>;

/// One <visual> or <collision> element of a link.
struct LinkGeometry {
  int link = -1;     ///< index of the link in the Model
  std::string name;  ///< the element's name attribute (may be empty)
  Transform origin;  ///< geometry frame in the link frame
  Geometry geometry;
  std::string material;                  ///< material name (visuals; may be empty)
  std::optional<Eigen::Vector4d> color;  ///< material rgba in [0, 1] (visuals with a material)
};

/// A Model with the geometry a URDF attaches to its links.
struct UrdfModel {
  Model model;
  std::vector<LinkGeometry> visuals;
  std::vector<LinkGeometry> collisions;
  /// What the reader changed on request, one line each naming the file, line and link: meshes
  /// skipped (UrdfMissingMesh::kSkipWithWarning), zero inertias read as point masses. Callers
  /// show them to the user (stderr).
  std::vector<std::string> warnings;
};

/// True if `path` names a URDF file: the extension .urdf in any case (model.URDF), or .xml in any
/// case for a file whose root element is <robot>. Reads at most the start of an .xml file; false
/// when it cannot be read.
bool IsUrdfPath(const std::string& path);

/// Reads the URDF file at `path` (conventions above). Throws motid::Error naming the file, also
/// for a folder, an empty file or one that is not text.
Model ReadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Reads a URDF document held in `xml`; `display_name` stands for the file in error messages.
Model ParseUrdf(const std::string& xml, const std::string& display_name,
                const UrdfOptions& options = {});

/// ReadUrdf, also returning the visual and collision geometry.
UrdfModel ReadUrdfModel(const std::string& path, const UrdfOptions& options = {});

/// ParseUrdf, also returning the visual and collision geometry.
UrdfModel ParseUrdfModel(const std::string& xml, const std::string& display_name,
                         const UrdfOptions& options = {});

/// The model as a URDF document that ReadUrdf maps back to the same model (names, joint types,
/// axes, placements, inertias and limits, up to rounding of the rpy angles).
///  - A single root link with a FixedJoint at the identity placement is written as the URDF root
///    (its joint name is not kept: reading names it UrdfOptions::root_joint_name). Otherwise a
///    massless "world" link is written and every root joint leaves it; a FreeJoint becomes a
///    floating joint. A link of the model may therefore not be named "world".
///  - A SphericalJoint named J becomes continuous joints J_x, J_y, J_z about the x, y, z axes
///    through massless links J_x_link, J_y_link, with a <motid_spherical> marker (names get a
///    numeric suffix where they would clash).
///  - Revolute joints with both position limits infinite are written as continuous joints; other
///    infinite limits as +-1.7976931348623157e308.
///  - Inertials are written at the centre of mass in link axes (rpy zero). Numbers are written in
///    the shortest form that reads back exactly.
/// Throws motid::Error for what URDF cannot hold: a link named "world" when a world link is
/// needed, a massless link with non-zero inertia or first moment, non-finite placements.
std::string UrdfString(const Model& model);

/// UrdfString of the model with its visual and collision geometry. Mesh filenames are written as
/// package:// URIs when they were read as such, otherwise as the resolved absolute path (or the
/// filename when there is none).
std::string UrdfString(const UrdfModel& model);

/// Writes UrdfString(model) to `path` atomically: to a temporary file in the same folder that is
/// then renamed over `path`. Throws motid::Error naming the file on failure.
void WriteUrdf(const Model& model, const std::string& path);

/// Writes UrdfString(model) atomically, but with mesh paths that are not package:// URIs written
/// relative to the folder of `path`.
void WriteUrdf(const UrdfModel& model, const std::string& path);

}  // namespace motid
