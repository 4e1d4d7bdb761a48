#include "arrays.h"

namespace motid::python {

namespace {

std::string ShapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) {
    if (d > 0) s += ", ";
    s += std::to_string(a.shape(d));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// For an ndarray: dtype float64 in native byte order.
bool IsNativeFloat64(PyObject* a) {
  const py::detail::PyArrayDescr_Proxy* descr =
      py::detail::array_descriptor_proxy(py::detail::array_proxy(a)->descr);
  return descr->type_num == py::detail::npy_api::NPY_DOUBLE_ && descr->byteorder != '>';
}

// The checks every out= array passes: float64, writable, the shape, and a layout Eigen can write.
void CheckOut(const py::array& out, py::ssize_t rows, py::ssize_t cols, const char* name) {
  const std::string expected = ShapeText(rows, cols);
  if (!IsNativeFloat64(out.ptr()) || !(out.flags() & py::detail::npy_api::NPY_ARRAY_ALIGNED_))
    throw py::value_error(std::string(name) + ": expected a float64 array of shape " + expected +
                          ", got dtype " + py::str(out.dtype()).cast<std::string>());
  const bool shape_ok = cols < 0 ? out.ndim() == 1 && out.shape(0) == rows
                                 : out.ndim() == 2 && out.shape(0) == rows && out.shape(1) == cols;
  if (!shape_ok)
    throw py::value_error(std::string(name) + ": expected shape " + expected + ", got " +
                          ShapeOf(out));
  if (!out.writeable()) throw py::value_error(std::string(name) + ": the array is read-only");
  const int flag = cols < 0 ? py::array::c_style : py::array::f_style;
  if (!(out.flags() & flag))
    throw py::value_error(std::string(name) + ": expected a " +
                          (cols < 0 ? "contiguous" : "Fortran-ordered (order=\"F\")") +
                          " array of shape " + expected);
}

}  // namespace

bool InArray::IsReady(py::handle src) {
  constexpr int kFlags =
      py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ | py::detail::npy_api::NPY_ARRAY_ALIGNED_;
  PyObject* a = src.ptr();
  if (!py::detail::npy_api::get().PyArray_Check_(a)) return false;
  return (py::detail::array_proxy(a)->flags & kFlags) == kFlags && IsNativeFloat64(a);
}

std::string ShapeText(py::ssize_t rows, py::ssize_t cols) {
  return cols < 0 ? "(" + std::to_string(rows) + ",)"
                  : "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")";
}

Eigen::Map<const VectorX> VectorArg(const InArray& a, py::ssize_t n, const char* name) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(std::string(name) + ": expected shape " + ShapeText(n) + ", got " +
                          ShapeOf(a));
  return Eigen::Map<const VectorX>(a.data(), n);
}

py::array_t<double> VectorOut(const std::optional<py::array>& out, py::ssize_t n) {
  if (!out) return py::array_t<double>(n);
  CheckOut(*out, n, -1, "out");
  return py::reinterpret_borrow<py::array_t<double>>(*out);
}

py::array_t<double> MatrixOut(const std::optional<py::array>& out, py::ssize_t rows,
                              py::ssize_t cols, const char* name) {
  if (!out) return FArray({rows, cols});
  CheckOut(*out, rows, cols, name);
  return py::reinterpret_borrow<py::array_t<double>>(*out);
}

}  // namespace motid::python
