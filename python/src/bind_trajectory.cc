// B-spline and Fourier joint trajectories of libs/bspline and their parameter Jacobians (Eq. 2).
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "motid/bspline/bspline_trajectory.h"
#include "motid/bspline/fourier_trajectory.h"
#include "motid/bspline/trajectory_grid.h"

namespace motid::python {

namespace {

using OptIn = std::optional<InArray>;

BoundaryCondition Condition(const std::string& name, const char* what) {
  if (name == "free") return BoundaryCondition::kFree;
  if (name == "clamped") return BoundaryCondition::kClamped;
  throw py::value_error(std::string(what) + ": expected 'free' or 'clamped', got '" + name + "'");
}

VectorX OptionalVector(const OptIn& a, int n, const char* name) {
  return a ? VectorX(VectorArg(*a, n, name)) : VectorX();
}

// (rows, cols) of a C-ordered float64 input, checked (ValueError naming it otherwise).
Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> MatrixArg(
    const InArray& a, py::ssize_t rows, py::ssize_t cols, const char* name) {
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols)
    throw py::value_error(std::string(name) + ": expected shape " + ShapeText(rows, cols));
  return {a.data(), rows, cols};
}

VectorX TimesArg(const InArray& times) {
  if (times.ndim() != 1 || times.shape(0) < 1)
    throw py::value_error("times: expected shape (N,) with N >= 1");
  return Eigen::Map<const VectorX>(times.data(), times.shape(0));
}

}  // namespace

void BindTrajectories(py::module_& m) {
  py::class_<JointTrajectory, std::shared_ptr<JointTrajectory>>(m, "JointTrajectory", R"doc(
A trajectory of dof joint coordinates on [t_start, t_end], affine in a parameter vector a
(num_parameters,), joint-major: joint j owns a[j * parameters_per_joint : (j + 1) *
parameters_per_joint] (paper Sec. II, Eq. 2). Base of BSplineTrajectory and FourierTrajectory.)doc")
      .def_property_readonly("dof", &JointTrajectory::dof, "Number of joint coordinates.")
      .def_property_readonly("num_parameters", &JointTrajectory::num_parameters,
                             "dof * parameters_per_joint.")
      .def_property_readonly("parameters_per_joint", &JointTrajectory::parameters_per_joint,
                             "Parameters of one joint.")
      .def_property_readonly("support_width", &JointTrajectory::support_width,
                             "Parameters of a joint that can be non-zero at one time.")
      .def_property_readonly("t_start", &JointTrajectory::t_start, "Start of the span [s].")
      .def_property_readonly("t_end", &JointTrajectory::t_end, "End of the span [s].")
      .def(
          "evaluate",
          [](const JointTrajectory& traj, const InArray& params, double t) {
            const auto a = VectorArg(params, traj.num_parameters(), "params");
            VectorX q, qd, qdd;
            traj.Evaluate(a, t, &q, &qd, &qdd);
            return std::make_tuple(q, qd, qdd);
          },
          py::arg("params"), py::arg("t"),
          "evaluate(params, t) -> (q, qd, qdd)\n\nq, qd, qdd (dof,) [rad, rad/s, rad/s^2] at time "
          "t "
          "[s]; ValueError\nfor t outside [t_start, t_end].")
      .def(
          "sample",
          [](const JointTrajectory& traj, const InArray& params, const InArray& times) {
            const auto a = VectorArg(params, traj.num_parameters(), "params");
            const TrajectoryGrid grid(traj, TimesArg(times));
            MatrixX q, qd, qdd;
            grid.Evaluate(a, &q, &qd, &qdd);
            return std::make_tuple(q, qd, qdd);
          },
          py::arg("params"), py::arg("times"),
          "sample(params, times) -> (q, qd, qdd)\n\nq, qd, qdd at every time of times (N,), each "
          "(N, dof).")
      .def("jacobian", &JointTrajectory::Jacobian, py::arg("t"),
           "jacobian(t) -> (3 dof, num_parameters)\n\ndx/da at time t, rows [q; qd; qdd] (Eq. 2); "
           "exact and\nindependent of a, since x is affine in a.")
      .def(
          "fit_positions",
          [](const JointTrajectory& traj, const InArray& times, const InArray& q_samples) {
            const VectorX t = TimesArg(times);
            const MatrixX q = MatrixArg(q_samples, t.size(), traj.dof(), "q_samples");
            const TrajectoryGrid grid(traj, t);
            return grid.FitPositions(q);
          },
          py::arg("times"), py::arg("q_samples"),
          "fit_positions(times, q_samples) -> params\n\nLeast-squares parameters whose positions "
          "best match q_samples (N, dof) at\ntimes (N,).");

  py::class_<BSplineTrajectory, JointTrajectory, std::shared_ptr<BSplineTrajectory>>(
      m, "BSplineTrajectory", R"doc(
BSplineTrajectory(dof, degree=4, num_bases=24, spacing=0.1, t_start=0.0, start='free', end='free',
                  start_position=None, end_position=None)

A uniform B-spline q_j(t) = sum_i c_ji B_i(t) of degree p, n bases, knot spacing h [s], defined on
[t_start, t_start + (n - p) h]. Ends 'clamped' rest at start_position / end_position (dof,) with
qd = qdd = 0; their three control points are eliminated from the parameters. The defaults are the
paper's example (Sec. V: 24 quartic bases 0.1 s apart, a 2 s motion).)doc")
      .def(py::init([](int dof, int degree, int num_bases, double spacing, double t_start,
                       const std::string& start, const std::string& end,
                       const OptIn& start_position, const OptIn& end_position) {
             if (dof < 1) throw py::value_error("dof: expected >= 1, got " + std::to_string(dof));
             BSplineOptions o;
             o.dof = dof;
             o.degree = degree;
             o.num_bases = num_bases;
             o.spacing = spacing;
             o.t_start = t_start;
             o.start = Condition(start, "start");
             o.end = Condition(end, "end");
             o.start_position = OptionalVector(start_position, dof, "start_position");
             o.end_position = OptionalVector(end_position, dof, "end_position");
             return std::make_shared<BSplineTrajectory>(o);
           }),
           py::arg("dof"), py::arg("degree") = 4, py::arg("num_bases") = 24,
           py::arg("spacing") = 0.1, py::arg("t_start") = 0.0, py::arg("start") = "free",
           py::arg("end") = "free", py::arg("start_position") = py::none(),
           py::arg("end_position") = py::none())
      .def_property_readonly("degree", &BSplineTrajectory::degree, "p.")
      .def_property_readonly("num_bases", &BSplineTrajectory::num_bases, "n.")
      .def_property_readonly("spacing", &BSplineTrajectory::spacing, "Knot spacing h [s].")
      .def(
          "coefficients",
          [](const BSplineTrajectory& traj, const InArray& params) {
            return traj.Coefficients(VectorArg(params, traj.num_parameters(), "params"));
          },
          py::arg("params"),
          "coefficients(params) -> (dof, num_bases)\n\nAll control points, eliminated ones "
          "included.")
      .def(
          "parameters_from_coefficients",
          [](const BSplineTrajectory& traj, const InArray& c) {
            const MatrixX coefficients = MatrixArg(c, traj.dof(), traj.num_bases(), "coefficients");
            return traj.ParametersFromCoefficients(coefficients);
          },
          py::arg("coefficients"),
          "parameters_from_coefficients(coefficients) -> params\n\nThe free control points of "
          "coefficients (dof, num_bases).");

  py::class_<FourierTrajectory, JointTrajectory, std::shared_ptr<FourierTrajectory>>(
      m, "FourierTrajectory", R"doc(
FourierTrajectory(dof, num_harmonics=5, base_frequency=0.2*pi, t_start=0.0, t_end=10.0,
                  rest_at_ends=False, start_position=None)

A finite Fourier series (Swevers): q_j = q0_j + sum_l a_jl / (w_f l) sin(w_f l tau) - b_jl /
(w_f l) cos(w_f l tau), tau = t - t_start, w_f [rad/s]. Free: parameters [q0_j, a_j1..a_jL,
b_j1..b_jL] per joint. rest_at_ends: qd = qdd = 0 at both ends and q(t_start) = start_position
(dof,), parameters the coordinates in the rest subspace (null_space_basis).)doc")
      .def(py::init([](int dof, int num_harmonics, double base_frequency, double t_start,
                       double t_end, bool rest_at_ends, const OptIn& start_position) {
             if (dof < 1) throw py::value_error("dof: expected >= 1, got " + std::to_string(dof));
             FourierOptions o;
             o.dof = dof;
             o.num_harmonics = num_harmonics;
             o.base_frequency = base_frequency;
             o.t_start = t_start;
             o.t_end = t_end;
             o.rest_at_ends = rest_at_ends;
             o.start_position = OptionalVector(start_position, dof, "start_position");
             return std::make_shared<FourierTrajectory>(o);
           }),
           py::arg("dof"), py::arg("num_harmonics") = 5,
           py::arg("base_frequency") = 0.2 * 3.14159265358979323846, py::arg("t_start") = 0.0,
           py::arg("t_end") = 10.0, py::arg("rest_at_ends") = false,
           py::arg("start_position") = py::none())
      .def_property_readonly("num_harmonics", &FourierTrajectory::num_harmonics, "L.")
      .def_property_readonly("base_frequency", &FourierTrajectory::base_frequency, "w_f [rad/s].")
      .def_property_readonly("rest_at_ends", &FourierTrajectory::rest_at_ends,
                             "True if qd = qdd = 0 at both ends and q(t_start) = start_position.")
      .def_property_readonly("periodic_span", &FourierTrajectory::periodic_span,
                             "True if the span is a whole number of base periods.")
      .def_property_readonly("null_space_basis", &FourierTrajectory::null_space_basis,
                             "N (2L, parameters_per_joint) with rest_at_ends, else empty.")
      .def(
          "coefficients",
          [](const FourierTrajectory& traj, const InArray& params) {
            return traj.Coefficients(VectorArg(params, traj.num_parameters(), "params"));
          },
          py::arg("params"),
          "coefficients(params) -> (dof, 2L + 1)\n\nSwevers coefficients, row j = [q0_j, "
          "a_j1..a_jL, "
          "b_j1..b_jL].")
      .def(
          "parameters_from_coefficients",
          [](const FourierTrajectory& traj, const InArray& c) {
            const MatrixX coefficients =
                MatrixArg(c, traj.dof(), 2 * traj.num_harmonics() + 1, "coefficients");
            return traj.ParametersFromCoefficients(coefficients);
          },
          py::arg("coefficients"),
          "parameters_from_coefficients(coefficients) -> params\n\nParameters from Swevers "
          "coefficients (dof, 2L + 1).");

  m.def("bspline_num_bases", &BSplineNumBases, py::arg("degree"), py::arg("t_start"),
        py::arg("t_end"), py::arg("spacing"),
        "bspline_num_bases(degree, t_start, t_end, spacing) -> int\n\nn = (t_end - t_start) / "
        "spacing + degree, so that the spline covers [t_start, t_end].");
}

}  // namespace motid::python
