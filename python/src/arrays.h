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

/// A float64 input; other dtypes and layouts are converted (a copy), non-numbers raise TypeError.
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
/// Column-major output matrix (what Eigen writes without a copy).
using FArray = py::array_t<double, py::array::f_style>;

/// "(36,)" or "(36, 108)".
std::string ShapeText(py::ssize_t rows, py::ssize_t cols = -1);

/// Throws ValueError "<name>: expected shape (n,), got (...)" unless `a` is 1-D of size n.
Eigen::Map<const VectorX> VectorArg(const InArray& a, py::ssize_t n, const char* name);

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
