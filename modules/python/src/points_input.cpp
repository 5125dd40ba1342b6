// SPDX-License-Identifier: GPL-3.0-or-later
#include "points_input.h"

#include <string>

#include <pybind11/numpy.h>

#include "powercrust/error.h"

namespace py = pybind11;

namespace powercrust::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// Rows through numpy's byte strides: C order, Fortran order and slices alike.
template <class T>
void copy_rows(const py::array& a, std::vector<Point>& out) {
  const auto* base = static_cast<const char*>(a.data());
  const py::ssize_t n = a.shape(0), row = a.strides(0), col = a.strides(1);
  py::gil_scoped_release release;  // the array stays referenced by the caller
  out.reserve(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    const char* p = base + i * row;
    out.emplace_back(double(*reinterpret_cast<const T*>(p)),
                     double(*reinterpret_cast<const T*>(p + col)),
                     double(*reinterpret_cast<const T*>(p + 2 * col)));
  }
}

bool is_float(const py::array& a, char size) {
  return a.dtype().kind() == 'f' && a.itemsize() == size;
}

}  // namespace

std::vector<Point> points_from_array(const py::object& points, const char* name) {
  const bool is_array = py::isinstance<py::array>(points);
  py::array a = is_array ? points.cast<py::array>() : py::array();
  if (!is_array || !(is_float(a, 4) || is_float(a, 8))) {
    try {
      a = py::module_::import("numpy").attr("asarray")(points, "float64");
    } catch (const py::error_already_set&) {
      throw Error(std::string(name) + " must be an (n, 3) array of numbers");
    }
  }
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw Error(std::string(name) + " must be an (n, 3) array, got shape " + shape_text(a));
  std::vector<Point> out;
  if (is_float(a, 8))
    copy_rows<double>(a, out);
  else
    copy_rows<float>(a, out);
  return out;
}

}  // namespace powercrust::python
