// Kinematics, inverse dynamics and the O(N) Jacobians of paper Sec. IV. Each function checks its
// arrays, then releases the GIL while the C++ algorithm runs on the caller's Data.
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "motid/cmtm/inverse_dynamics.h"
#include "motid/cmtm/jacobians.h"
#include "motid/cmtm/kinematics.h"

namespace motid::python {

namespace {

using OptArray = std::optional<py::array>;
using OptIn = std::optional<InArray>;

JacobianVariables Variables(bool tangent) {
  return tangent ? JacobianVariables::kTangent : JacobianVariables::kCoordinates;
}

// The data of a Jacobian read-out, after checking that its terms are there (and with forces).
Data& TermsOf(const Model& model, ModelData& data, bool need_dynamics, const char* what) {
  Data& d = DataOf(model, data);
  if (data.terms == TermsState::kNone)
    throw py::value_error(std::string("data: ") + what +
                          " needs compute_jacobian_terms(model, data, q, qd, qdd) first");
  if (need_dynamics && data.terms != TermsState::kDynamics)
    throw py::value_error(
        std::string("data: ") + what +
        " needs the terms of dynamics (compute_jacobian_terms with dynamics=True)");
  return d;
}

using Getter = void (*)(const Model&, const Data&, int, JacobianVariables, Eigen::Ref<MatrixX>);

// A Jacobian read out of the prepared terms for one link.
struct ReadOut {
  const char* name;
  Getter get;
  int rows;  // -1: the joint's number of coordinates
  bool dynamics;
  const char* shape;
  const char* doc;
};

constexpr ReadOut kReadOuts[] = {
    {"link_motion_jacobian", &GetLinkMotionJacobian, 18, false, "J (18, 3nv)",
     "J_j of Eq. 51 for link j (index or name): rows [dalpha; dv; dvdot] (Eq. 18), each 6 rows\n"
     "[linear; angular] in the link frame. With the terms of dynamics the dvdot rows are those of\n"
     "the acceleration relative to free fall (gravity as base acceleration)."},
    {"link_force_jacobian", &GetLinkForceJacobian, 6, true, "L (6, 3nv)",
     "L_j of Eqs. 60, 64: the variation of the link's inertial force f_j (Eq. 13, gravity\n"
     "included) in the link frame [N, N m]."},
    {"joint_force_jacobian", &GetJointForceJacobian, 6, true, "N (6, 3nv)",
     "N_j of Eqs. 66, 78: the variation of the constraint force f_j^{p(j)} of the link's joint,\n"
     "link frame, in O(N)."},
    {"torque_jacobian_rows", &GetTorqueJacobianRows, -1, true, "(n_j, 3nv)",
     "The rows of dtau/dx of the link's joint (n_j its coordinates), K_j^T N_j (Eq. 78), in O(N)."},
};

py::array_t<double> ReadJacobian(const Model& model, ModelData& data, const LinkArg& link,
                                 bool tangent, const OptArray& out, const ReadOut& r) {
  const Data& d = TermsOf(model, data, r.dynamics, r.name);
  const int i = LinkIndex(model, link);
  const int rows = r.rows < 0 ? model.link(i).nv : r.rows;
  py::array_t<double> result = MatrixOut(out, rows, 3 * model.nv());
  Eigen::Map<MatrixX> J = MapMatrix(result);
  py::gil_scoped_release release;
  r.get(model, d, i, Variables(tangent), J);
  return result;
}

constexpr const char* kColumns =
    "Columns [q | qd | qdd] (tangent=False) or [theta | psi | psidot] (tangent=True, Eq. 49), "
    "each\n"
    "block nv wide in coordinate order.";

}  // namespace

void BindDynamics(py::module_& m) {
  m.def(
      "forward_kinematics",
      [](const Model& model, ModelData& data, const InArray& q, const OptIn& qd, const OptIn& qdd) {
        Data& d = DataOf(model, data);
        const int nv = model.nv();
        const auto q_ = VectorArg(q, nv, "q");
        if (qd.has_value() != qdd.has_value())
          throw py::value_error("qd, qdd: give both or neither");
        data.terms = TermsState::kNone;
        if (!qd) {
          py::gil_scoped_release release;
          ComputeForwardKinematics(model, q_, &d);
          return;
        }
        const StateArgs x = StateOf(nv, q, *qd, *qdd);
        py::gil_scoped_release release;
        ComputeForwardKinematics(model, x.q, x.qd, x.qdd, &d);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("qd") = py::none(),
      py::arg("qdd") = py::none(),
      R"doc(forward_kinematics(model, data, q, qd=None, qdd=None) -> None

Link poses A_i for coordinates q (nv,) [rad or m], and with qd, qdd (nv,) also the body twists v_i
and their derivatives vdot_i by the recursions of Eqs. 44, 46, 48 (world at rest, no gravity).
Read them with data.pose(link), data.velocity(link), data.acceleration(link).)doc");

  m.def(
      "inverse_dynamics",
      [](const Model& model, ModelData& data, const InArray& q, const InArray& qd,
         const InArray& qdd, const OptArray& out) {
        Data& d = DataOf(model, data);
        const int nv = model.nv();
        const StateArgs x = StateOf(nv, q, qd, qdd);
        py::array_t<double> tau = VectorOut(out, nv);
        Eigen::Map<VectorX> tau_ = MapVector(tau);
        data.terms = TermsState::kNone;
        {
          py::gil_scoped_release release;
          tau_ = ComputeInverseDynamics(model, x.q, x.qd, x.qdd, &d);
        }
        return tau;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      py::arg("out") = py::none(),
      R"doc(inverse_dynamics(model, data, q, qd, qdd, out=None) -> tau

Joint torques tau (nv,) [N m or N] for q, qd, qdd (nv,) [rad, rad/s, rad/s^2] by the Newton-Euler
recursion (Eqs. 13, 38, 39), gravity included. A free root joint's entry is the 6-D wrench
[force; moment] needed from outside, in the root link frame. out: a float64 array (nv,) to write
into (then returned).)doc");

  m.def(
      "compute_jacobian_terms",
      [](const Model& model, ModelData& data, const InArray& q, const InArray& qd,
         const InArray& qdd, bool dynamics) {
        Data& d = DataOf(model, data);
        const int nv = model.nv();
        const StateArgs x = StateOf(nv, q, qd, qdd);
        data.terms = TermsState::kNone;
        {
          py::gil_scoped_release release;
          ComputeJacobianTerms(
              model, x.q, x.qd, x.qdd,
              dynamics ? JacobianTermsKind::kDynamics : JacobianTermsKind::kKinematics, &d);
        }
        data.terms = dynamics ? TermsState::kDynamics : TermsState::kKinematics;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      py::arg("dynamics") = true,
      R"doc(compute_jacobian_terms(model, data, q, qd, qdd, dynamics=True) -> None

The O(N) pass every Jacobian read-out needs (Sec. IV, Appendix D): inverse dynamics (dynamics=True,
gravity as base acceleration: all Jacobians) or kinematics with the world at rest (dynamics=False:
link-motion Jacobians only). Then call link_motion_jacobian, link_force_jacobian,
joint_force_jacobian, torque_jacobian_rows or torque_jacobian_transpose_product any number of times.)doc");

  for (const ReadOut& r : kReadOuts) {
    const ReadOut* read_out = &r;
    m.def(
        r.name,
        [read_out](const Model& model, ModelData& data, const LinkArg& link, bool tangent,
                   const OptArray& out) {
          return ReadJacobian(model, data, link, tangent, out, *read_out);
        },
        py::arg("model"), py::arg("data"), py::arg("link"), py::arg("tangent") = false,
        py::arg("out") = py::none(),
        (std::string(r.name) + "(model, data, link, tangent=False, out=None) -> " + r.shape +
         "\n\n" + r.doc + "\n" + kColumns + "\nAfter compute_jacobian_terms" +
         (r.dynamics ? "(dynamics=True)" : "") + ". out: a Fortran-ordered float64 array " +
         r.shape + ".")
            .c_str());
  }

  m.def(
      "torque_jacobian",
      [](const Model& model, ModelData& data, const InArray& q, const InArray& qd,
         const InArray& qdd, bool tangent, const OptArray& out) {
        Data& d = DataOf(model, data);
        const int nv = model.nv();
        const StateArgs x = StateOf(nv, q, qd, qdd);
        py::array_t<double> result = MatrixOut(out, nv, 3 * nv);
        Eigen::Map<MatrixX> J = MapMatrix(result);
        data.terms = TermsState::kNone;
        {
          py::gil_scoped_release release;
          ComputeJacobianTerms(model, x.q, x.qd, x.qdd, JacobianTermsKind::kDynamics, &d);
          GetTorqueJacobian(model, &d, Variables(tangent), J);
        }
        data.terms = TermsState::kDynamics;
        return result;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      py::arg("tangent") = false, py::arg("out") = py::none(),
      (std::string(
           R"doc(torque_jacobian(model, data, q, qd, qdd, tangent=False, out=None) -> (nv, 3nv)

The full joint-torque Jacobian dtau/dx at (q, qd, qdd) (Eq. 78 for every joint), by one O(N) pass
and blocked products over ancestors and descendants; data then also holds the Jacobian terms of
dynamics and the torques. )doc") +
       kColumns + "\nout: a Fortran-ordered float64 array (nv, 3nv).")
          .c_str());

  m.def(
      "torque_jacobian_transpose_product",
      [](const Model& model, ModelData& data, const InArray& g, bool tangent, const OptArray& out) {
        Data& d = TermsOf(model, data, true, "torque_jacobian_transpose_product");
        const int nv = model.nv();
        const auto g_ = VectorArg(g, nv, "g");
        py::array_t<double> result = VectorOut(out, 3 * nv);
        Eigen::Map<VectorX> r = MapVector(result);
        py::gil_scoped_release release;
        GetTorqueJacobianTransposeProduct(model, &d, g_, Variables(tangent), r);
        return result;
      },
      py::arg("model"), py::arg("data"), py::arg("g"), py::arg("tangent") = false,
      py::arg("out") = py::none(),
      R"doc(torque_jacobian_transpose_product(model, data, g, tangent=False, out=None) -> (3nv,)

g^T dtau/dx for weights g (nv,) in O(N) without forming the Jacobian (Eq. 78): the gradient of a
scalar function c(tau) with g = dc/dtau. After compute_jacobian_terms(dynamics=True).)doc");
}

}  // namespace motid::python
