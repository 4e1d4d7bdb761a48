// motid's exceptions as Python ones, with the same message text as the motid command prints:
// motid::Error of bad input (a file, configuration, model or argument) -> ValueError; an Error of a
// computation that failed, and any other std::exception, -> RuntimeError.
#include <exception>

#include "bindings.h"
#include "motid/core/error.h"

namespace motid::python {

void BindErrors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      const bool bad_input = e.tier() == ErrorTier::kBadInput;
      PyErr_SetString(bad_input ? PyExc_ValueError : PyExc_RuntimeError, e.what());
    }
  });
}

Data& DataOf(const Model& model, ModelData& data) {
  if (data.model != &model)
    throw py::value_error("data: created by another model (use model.create_data())");
  return data.data;
}

int LinkIndex(const Model& model, const LinkArg& link) {
  if (const auto* name = std::get_if<std::string>(&link)) {
    const int i = model.FindLink(*name);
    if (i < 0) throw py::value_error("link: no link named '" + *name + "' in " + model.name());
    return i;
  }
  const int n = model.num_links();
  int i = std::get<int>(link);
  if (i < -n || i >= n)
    throw py::value_error("link: index " + std::to_string(i) + " out of range for " +
                          std::to_string(n) + " links");
  return i < 0 ? i + n : i;
}

}  // namespace motid::python
