// NumPy <-> Eigen at the boundary of the Python module: float64 arrays checked for shape (a
// ValueError naming the argument and the expected shape), mapped without copies, and outputs
// either allocated or written into a caller's `out=` array.
#pragma once

#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>

#include "motid/spatial/types.h"

namespace motid::python {

namespace py = pybind11;

/// A float64 input array. An aligned, C-contiguous, native float64 ndarray is taken as it is
/// (checked in a few loads, so that a call costs little); anything else that NumPy can convert
/// (lists, other dtypes or layouts) is converted to one (a copy); the rest raises TypeError.
class InArray : public py::array {
 public:
  InArray() = default;
  InArray(py::array a) : py::array(std::move(a)) {}  // NOLINT: from the type caster
  const double* data() const { return static_cast<const double*>(py::array::data()); }

  /// True if `src` is an ndarray usable without conversion.
  static bool IsReady(py::handle src);
};
/// Column-major output matrix (what Eigen writes without a copy).
using FArray = py::array_t<double, py::array::f_style>;

/// "(36,)" or "(36, 108)".
std::string ShapeText(py::ssize_t rows, py::ssize_t cols = -1);

/// Throws ValueError "<name>: expected shape (n,), got (...)" unless `a` is 1-D of size n.
Eigen::Map<const VectorX> VectorArg(const InArray& a, py::ssize_t n, const char* name);

/// A state (q, qd, qdd), each checked to be (nv,).
struct StateArgs {
  Eigen::Map<const VectorX> q, qd, qdd;
};
inline StateArgs StateOf(py::ssize_t nv, const InArray& q, const InArray& qd, const InArray& qdd) {
  return {VectorArg(q, nv, "q"), VectorArg(qd, nv, "qd"), VectorArg(qdd, nv, "qdd")};
}

/// A new 1-D array of size n, or `out` after checking it is a writable, contiguous float64 array
/// of shape (n,) (ValueError naming "out" otherwise).
py::array_t<double> VectorOut(const std::optional<py::array>& out, py::ssize_t n);

/// A new Fortran-ordered rows x cols array, or `out` after the checks of VectorOut (it must be
/// Fortran-ordered, so that the result is written in place).
py::array_t<double> MatrixOut(const std::optional<py::array>& out, py::ssize_t rows,
                              py::ssize_t cols, const char* name = "out");

inline Eigen::Map<VectorX> MapVector(py::array_t<double>& a) {
  return Eigen::Map<VectorX>(a.mutable_data(), a.shape(0));
}
inline Eigen::Map<MatrixX> MapMatrix(py::array_t<double>& a) {
  return Eigen::Map<MatrixX>(a.mutable_data(), a.shape(0), a.shape(1));
}

}  // namespace motid::python

namespace pybind11::detail {

template <>
struct type_caster<motid::python::InArray> {
  PYBIND11_TYPE_CASTER(motid::python::InArray, const_name("numpy.ndarray[numpy.float64]"));
  bool load(handle src, bool convert) {
    if (motid::python::InArray::IsReady(src)) {
      value = reinterpret_borrow<array>(src);
      return true;
    }
    if (!convert) return false;
    auto converted = array_t<double, array::c_style | array::forcecast>::ensure(src);
    if (!converted) {
      PyErr_Clear();
      return false;
    }
    value = std::move(converted);
    return true;
  }
  static handle cast(const motid::python::InArray& a, return_value_policy, handle) {
    return a.inc_ref();
  }
};

}  // namespace pybind11::detail
