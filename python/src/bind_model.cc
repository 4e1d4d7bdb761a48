// motid.Model, motid.Data and the model sources: URDF files and the built-in models.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/model/builders.h"
#include "motid/model/coordinate_names.h"
#include "motid/model/model_file.h"
#include "motid/model/urdf.h"

namespace motid::python {

namespace {

// Per coordinate: a limit of the joint that owns it (1-DOF joints; others are unbounded).
VectorX CoordinateLimits(const Model& model, double JointLimits::*field, double unbounded) {
  VectorX out = VectorX::Constant(model.nv(), unbounded);
  for (const Link& link : model.links())
    if (link.nv == 1) out[link.idx_v] = link.limits.*field;
  return out;
}

// A Model property listing one field of every link.
template <typename Field>
auto PerLink(Field field) {
  return [field](const Model& model) {
    std::vector<std::decay_t<decltype(model.link(0).*field)>> values;
    for (const Link& link : model.links()) values.push_back(link.*field);
    return values;
  };
}

// A Data method returning the 6-vector of one link from a per-link array of Data.
auto LinkVector(std::vector<Vector6> Data::*field) {
  return [field](const ModelData& d, const LinkArg& link) {
    return Vector6((d.data.*field)[LinkIndex(*d.model, link)]);
  };
}

Eigen::Matrix4d Homogeneous(const Transform& A) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = A.R;
  T.topRightCorner<3, 1>() = A.p;
  return T;
}

}  // namespace

void BindModel(py::module_& m) {
  py::class_<Model>(m, "Model", py::dynamic_attr(), R"doc(
A kinematic tree, constant once built (links ordered parent before child). Create one with
motid.load(), motid.read_urdf() or a built-in model (motid.humanoid(), motid.serial_chain(), ...),
then a workspace with model.create_data(). Coordinates q, qd, qdd and torques tau have nv entries;
spherical joints use rotation vectors, free joints translation + rotation vector (paper Eq. 36).)doc")
      .def_property_readonly("name", &Model::name, "The model's name.")
      .def_property_readonly("nv", &Model::nv,
                             "Number of joint coordinates (= velocity variables).")
      .def_property_readonly("nq", &Model::nq, "Number of joint coordinates (equal to nv).")
      .def_property_readonly("num_links", &Model::num_links, "Number of links.")
      .def_property_readonly("is_chain", &Model::is_chain, "True for a serial chain.")
      .def_property_readonly(
          "gravity", [](const Model& model) { return Vector3(model.gravity()); },
          "Gravity in the world frame, shape (3,) [m/s^2].")
      .def_property_readonly(
          "coordinate_names",
          [](const py::object& self) -> py::object {
            // A model read from a file keeps the file's names (OpenSim's coordinates).
            const py::dict own = self.attr("__dict__");
            if (own.contains("_coordinate_names")) return own["_coordinate_names"];
            return py::cast(CoordinateNames(self.cast<const Model&>()));
          },
          "Names of the coordinates, one per entry of q (nv): a .osim file's coordinate names;\n"
          "otherwise the joint's name for a 1-DOF joint and '<joint>[k]' for coordinate k of a\n"
          "spherical or free joint, as motid's tables name them.")
      .def_property_readonly("link_names", PerLink(&Link::name),
                             "Names of the links, in link order.")
      .def_property_readonly(
          "joint_names", PerLink(&Link::joint_name),
          "Names of the joints, one per link (the joint between the link and its parent).")
      .def_property_readonly(
          "joint_types",
          [](const Model& model) {
            std::vector<std::string> types;
            for (int i = 0; i < model.num_links(); ++i)
              types.emplace_back(JointTypeName(model.joint_type(i)));
            return types;
          },
          "Joint type per link: 'fixed', 'revolute', 'prismatic', 'spherical' or 'free'.")
      .def_property_readonly("parents", PerLink(&Link::parent),
                             "Parent link index per link (-1: the world).")
      .def_property_readonly(
          "idx_v", PerLink(&Link::idx_v),
          "Per link: the first index of its joint's coordinates in q, qd, qdd and tau.")
      .def_property_readonly("nv_per_link", PerLink(&Link::nv),
                             "Per link: the number of coordinates of its joint (0, 1, 3 or 6).")
      .def_property_readonly(
          "lower_limits",
          [](const Model& m) { return CoordinateLimits(m, &JointLimits::lower, -INFINITY); },
          "Lower position limits per coordinate, shape (nv,) [rad or m]; -inf where none.")
      .def_property_readonly(
          "upper_limits",
          [](const Model& m) { return CoordinateLimits(m, &JointLimits::upper, INFINITY); },
          "Upper position limits per coordinate, shape (nv,) [rad or m]; inf where none.")
      .def_property_readonly(
          "velocity_limits",
          [](const Model& m) { return CoordinateLimits(m, &JointLimits::velocity, INFINITY); },
          "Velocity limits per coordinate, shape (nv,) [rad/s or m/s]; inf where none.")
      .def_property_readonly(
          "effort_limits",
          [](const Model& m) { return CoordinateLimits(m, &JointLimits::effort, INFINITY); },
          "Effort limits per coordinate, shape (nv,) [N m or N]; inf where none.")
      .def(
          "link_index",
          [](const Model& model, const LinkArg& link) { return LinkIndex(model, link); },
          py::arg("link"),
          "link_index(link: int | str) -> int\n\nIndex of a link given by name or index.")
      .def(
          "joint_index",
          [](const Model& model, const std::string& name) {
            const int i = model.FindJoint(name);
            if (i < 0)
              throw py::value_error("joint: no joint named '" + name + "' in " + model.name());
            return i;
          },
          py::arg("name"),
          "joint_index(name: str) -> int\n\nIndex of the link whose joint is `name`.")
      .def(
          "with_gravity",
          [](const Model& model, const InArray& g) {
            return model.WithGravity(VectorArg(g, 3, "g"));
          },
          py::arg("g"), "with_gravity(g: array (3,)) -> Model\n\nA copy with gravity g [m/s^2].")
      .def(
          "create_data", [](const Model& model) { return ModelData(model); },
          py::keep_alive<0, 1>(),
          "create_data() -> Data\n\nA workspace for this model. Allocates once; every algorithm\n"
          "reuses it. One Data per thread; the Model may be shared.")
      .def(
          "to_urdf", [](const Model& model) { return UrdfString(model); },
          "to_urdf() -> str\n\nThe model as a URDF document that read_urdf maps back to it.")
      .def("__repr__", [](const Model& model) {
        return "<motid.Model '" + model.name() + "': " + std::to_string(model.num_links()) +
               " links, nv=" + std::to_string(model.nv()) + ">";
      });

  py::class_<ModelData>(m, "Data", R"doc(
The workspace of one Model (model.create_data()): link poses, twists, accelerations and forces of
the last computation, all in link frames; 6-vectors are [linear; angular] (paper Eq. 7).)doc")
      .def_property_readonly(
          "tau", [](const ModelData& d) { return VectorX(d.data.tau); },
          "Joint torques of the last inverse_dynamics call, shape (nv,) (a copy).")
      .def(
          "pose",
          [](const ModelData& d, const LinkArg& link) {
            return Homogeneous(d.data.pose[LinkIndex(*d.model, link)]);
          },
          py::arg("link"),
          "pose(link: int | str) -> array (4, 4)\n\nA_i: the link frame in the world as a "
          "homogeneous transform [m], after forward_kinematics.")
      .def("velocity", LinkVector(&Data::v), py::arg("link"),
           "velocity(link: int | str) -> array (6,)\n\nv_i (Eq. 7): body twist [v; omega] in the "
           "link frame [m/s, rad/s], after forward_kinematics with qd.")
      .def("acceleration", LinkVector(&Data::vdot), py::arg("link"),
           "acceleration(link: int | str) -> array (6,)\n\nvdot_i: its time derivative in the "
           "link frame [m/s^2, rad/s^2]; after inverse_dynamics it is relative to free fall.")
      .def("link_force", LinkVector(&Data::f), py::arg("link"),
           "link_force(link: int | str) -> array (6,)\n\nf_i (Eq. 13): inertial force [N, N m] of "
           "the link in its frame, gravity included, after inverse_dynamics.")
      .def("joint_force", LinkVector(&Data::f_joint), py::arg("link"),
           "joint_force(link: int | str) -> array (6,)\n\nf_i^{p(i)} (Eq. 38): the constraint "
           "force of the link's joint [N, N m], link frame, after inverse_dynamics.")
      .def_property_readonly(
          "model", [](const ModelData& d) { return d.model; }, py::return_value_policy::reference,
          "The Model this workspace belongs to.");

  m.def(
      "_load_model",
      [](const std::string& path, bool floating_base,
         const std::vector<std::string>& package_paths) {
        ModelLoadOptions options;
        options.urdf.floating_base = floating_base;
        options.urdf.package_paths = package_paths;
        options.urdf.read_geometry = false;
        LoadedModel loaded;
        {
          py::gil_scoped_release release;
          loaded = LoadModel(path, options);
        }
        std::vector<std::string> names;
        for (const OsimCoordinate& c : loaded.coordinates) names.push_back(c.name);
        return py::make_tuple(std::move(loaded.model), names, loaded.format);
      },
      py::arg("path"), py::arg("floating_base") = false,
      py::arg("package_paths") = std::vector<std::string>{},
      "_load_model(path, floating_base, package_paths) -> (Model, coordinate names, format)\n\n"
      "motid::LoadModel: a .urdf or .osim file by its extension; motid.load() wraps it.");
  m.def(
      "read_urdf",
      [](const std::string& path, bool floating_base,
         const std::vector<std::string>& package_paths) {
        UrdfOptions options;
        options.floating_base = floating_base;
        options.package_paths = package_paths;
        options.read_geometry = false;
        py::gil_scoped_release release;
        return ReadUrdf(path, options);
      },
      py::arg("path"), py::arg("floating_base") = false,
      py::arg("package_paths") = std::vector<std::string>{},
      "read_urdf(path: str, floating_base: bool = False, package_paths: list[str] = []) -> "
      "Model\n\n"
      "Reads a URDF file (conventions in docs/urdf.md). floating_base gives the root link a free\n"
      "joint. Raises ValueError naming the file, line and element on bad input.");
  m.def(
      "parse_urdf",
      [](const std::string& xml, const std::string& display_name, bool floating_base) {
        UrdfOptions options;
        options.floating_base = floating_base;
        options.read_geometry = false;
        return ParseUrdf(xml, display_name, options);
      },
      py::arg("xml"), py::arg("display_name") = "<string>", py::arg("floating_base") = false,
      "parse_urdf(xml: str, display_name: str = '<string>', floating_base: bool = False) -> "
      "Model\n\n"
      "Reads a URDF document held in a string; display_name stands for the file in errors.");
  m.def("humanoid", &MakeHumanoid,
        "humanoid() -> Model\n\nA humanoid-like tree: free-floating pelvis, legs 2 x 6, torso 2,\n"
        "arms 2 x 7, head 2 revolute joints (nv = 36).");
  m.def(
      "serial_chain",
      [](int n, std::uint64_t seed) {
        if (n < 1)
          throw py::value_error("n: expected a number of joints >= 1, got " + std::to_string(n));
        return MakeSerialRevoluteChain(n, seed);
      },
      py::arg("n"), py::arg("seed") = 0,
      "serial_chain(n: int, seed: int = 0) -> Model\n\nA serial chain of n revolute joints; seed "
      "0:\n"
      "axes cycle z, y, x with 0.1 m offsets and identical links, else drawn from the seed.");
  m.def(
      "spherical5_arm", &MakeSpherical5Arm,
      "spherical5_arm() -> Model\n\nThe 5-spherical-joint arm of the paper's Sec. V (nv = 15, no\n"
      "gravity).");
  m.def(
      "random_tree",
      [](int n, std::uint64_t seed, bool free_base, bool allow_spherical, bool allow_prismatic,
         bool allow_fixed, double branch_probability) {
        if (n < 1)
          throw py::value_error("n: expected a number of links >= 1, got " + std::to_string(n));
        RandomTreeOptions options;
        options.free_base = free_base;
        options.allow_spherical = allow_spherical;
        options.allow_prismatic = allow_prismatic;
        options.allow_fixed = allow_fixed;
        options.branch_probability = branch_probability;
        return MakeRandomTree(n, seed, options);
      },
      py::arg("n"), py::arg("seed"), py::arg("free_base") = false,
      py::arg("allow_spherical") = true, py::arg("allow_prismatic") = true,
      py::arg("allow_fixed") = false, py::arg("branch_probability") = 0.3,
      "random_tree(n: int, seed: int, free_base=False, allow_spherical=True, "
      "allow_prismatic=True,\n"
      "            allow_fixed=False, branch_probability=0.3) -> Model\n\n"
      "A random tree of n links with mixed joint types, reproducible from seed.");
  m.def(
      "kinetic_energy",
      [](const Model& model, ModelData& data) {
        return ComputeKineticEnergy(model, DataOf(model, data));
      },
      py::arg("model"), py::arg("data"),
      "kinetic_energy(model, data) -> float\n\nsum_i 1/2 v_i^T M_i v_i [J] after "
      "forward_kinematics\n"
      "with velocities or inverse_dynamics.");
}

}  // namespace motid::python
