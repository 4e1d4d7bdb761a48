// The inertial-parameter regressor of libs/ident: tau = Y(q, qd, qdd) phi.
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "motid/ident/regressor.h"

namespace motid::python {

namespace {

/// motid.Regressor: the workspace of ComputeRegressor for one (Model, options).
struct PyRegressor {
  PyRegressor(const Model& m, const RegressorOptions& options) : model(&m), data(m, options) {}
  const Model* model;
  RegressorData data;
};

RegressorOptions MakeOptions(bool viscous, bool coulomb, bool offset, bool rotor, double eps) {
  RegressorOptions options;
  options.viscous_friction = viscous;
  options.coulomb_friction = coulomb;
  options.friction_offset = offset;
  options.rotor_inertia = rotor;
  options.coulomb_velocity = eps;
  std::string why;
  if (!options.IsValid(&why)) throw py::value_error("coulomb_velocity: " + why);
  return options;
}

PyRegressor& RegressorOf(const Model& model, PyRegressor& r) {
  if (r.model != &model)
    throw py::value_error("regressor: created for another model (use motid.Regressor(model))");
  return r;
}

}  // namespace

void BindRegressor(py::module_& m) {
  m.attr("PARAMETERS_PER_LINK") = kParametersPerLink;

  py::class_<PyRegressor>(m, "Regressor", R"doc(
Regressor(model, viscous_friction=False, coulomb_friction=False, friction_offset=False,
          rotor_inertia=False, coulomb_velocity=0.01)

The workspace of motid.regressor() for one model and set of joint terms. Columns: 10 per link,
[m, mcx, mcy, mcz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz] in the link frame about its origin [kg, kg m,
kg m^2], then per 1-DOF joint the enabled terms [fv, fc, fo, Ia]: viscous friction fv qd, Coulomb
friction fc tanh(qd / coulomb_velocity), offset fo, rotor inertia Ia qdd (docs/identification.md).)doc")
      .def(py::init([](const Model& model, bool viscous, bool coulomb, bool offset, bool rotor,
                       double eps) {
             return new PyRegressor(model, MakeOptions(viscous, coulomb, offset, rotor, eps));
           }),
           py::arg("model"), py::arg("viscous_friction") = false,
           py::arg("coulomb_friction") = false, py::arg("friction_offset") = false,
           py::arg("rotor_inertia") = false, py::arg("coulomb_velocity") = 0.01,
           py::keep_alive<1, 2>())
      .def_property_readonly(
          "num_columns", [](const PyRegressor& r) { return r.data.num_columns(); },
          "Number of columns: 10 num_links + the joint terms.")
      .def_property_readonly(
          "column_names",
          [](const PyRegressor& r) { return RegressorColumnNames(*r.model, r.data.options()); },
          "Column names: '<link>.m', ..., '<link>.Izz', then '<joint>.fv', '.fc', '.fo', '.Ia'.")
      .def(
          "standard_parameters",
          [](const PyRegressor& r, const std::optional<InArray>& joint_terms) {
            const Model& model = *r.model;
            const int n_terms = r.data.num_columns() - kParametersPerLink * model.num_links();
            VectorX terms;
            if (joint_terms) terms = VectorArg(*joint_terms, n_terms, "joint_terms");
            return StandardParameters(model, r.data.options(), terms);
          },
          py::arg("joint_terms") = py::none(),
          "standard_parameters(joint_terms=None) -> phi (num_columns,)\n\n"
          "The model's own inertial parameters followed by joint_terms (zeros if None).");

  m.def(
      "regressor",
      [](const Model& model, PyRegressor& reg, const InArray& q, const InArray& qd,
         const InArray& qdd, const std::optional<py::array>& out) {
        RegressorData& r = RegressorOf(model, reg).data;
        const int nv = model.nv();
        const StateArgs x = StateOf(nv, q, qd, qdd);
        py::array_t<double> result = MatrixOut(out, nv, r.num_columns());
        Eigen::Map<MatrixX> Y = MapMatrix(result);
        {
          py::gil_scoped_release release;
          Y = ComputeRegressor(model, x.q, x.qd, x.qdd, &r);
        }
        return result;
      },
      py::arg("model"), py::arg("regressor"), py::arg("q"), py::arg("qd"), py::arg("qdd"),
      py::arg("out") = py::none(),
      R"doc(regressor(model, regressor, q, qd, qdd, out=None) -> Y (nv, num_columns)

The inertial-parameter regressor with tau = Y phi for the inverse dynamics of inverse_dynamics()
(gravity included), q, qd, qdd (nv,). regressor: a motid.Regressor(model, ...). out: a
Fortran-ordered float64 array (nv, num_columns).)doc");

  m.def(
      "model_with_parameters",
      [](const Model& model, const InArray& phi) {
        if (phi.ndim() != 1 || phi.shape(0) < kParametersPerLink * model.num_links())
          throw py::value_error("phi: expected shape (n,) with n >= " +
                                std::to_string(kParametersPerLink * model.num_links()));
        return ModelWithParameters(model, Eigen::Map<const VectorX>(phi.data(), phi.shape(0)));
      },
      py::arg("model"), py::arg("phi"),
      "model_with_parameters(model, phi) -> Model\n\nA copy of model whose link inertias are the\n"
      "first 10 num_links entries of phi (joint terms are ignored). ValueError for an inertia "
      "that\n"
      "is not physically consistent.");
}

}  // namespace motid::python
