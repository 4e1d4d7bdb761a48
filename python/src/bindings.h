// The pieces of the _motid extension module, one file each, and the Data wrapper they share.
#pragma once

#include <string>
#include <variant>

#include <pybind11/pybind11.h>

#include "motid/cmtm/data.h"
#include "motid/model/model.h"

namespace motid::python {

namespace py = pybind11;

/// What the Jacobian terms in a ModelData describe (set by compute_jacobian_terms, cleared by
/// every other computation that overwrites Data).
enum class TermsState { kNone, kKinematics, kDynamics };

/// motid.Data: the workspace of one Model, with the Model it belongs to (kept alive by Python) and
/// the state of its Jacobian terms.
struct ModelData {
  explicit ModelData(const Model& m) : model(&m), data(m) {}
  const Model* model;
  Data data;
  TermsState terms = TermsState::kNone;
};

/// `data` after checking that it was created by `model` (ValueError otherwise).
Data& DataOf(const Model& model, ModelData& data);

/// A link given by index (negative counts from the end, as in Python) or by name; ValueError when
/// out of range or unknown.
using LinkArg = std::variant<int, std::string>;
int LinkIndex(const Model& model, const LinkArg& link);

void BindErrors(py::module_& m);
void BindModel(py::module_& m);
void BindDynamics(py::module_& m);
void BindRegressor(py::module_& m);
void BindTrajectories(py::module_& m);
void BindPipelines(py::module_& m);
void BindCommands(py::module_& m);

}  // namespace motid::python
