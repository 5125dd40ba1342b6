// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// numpy arrays out: copies that own their memory, so that no array points
// into a Result that may be gone. They are made read-only: they mirror the
// Result that save() writes (edit a .copy()).
#include <array>
#include <vector>

#include <pybind11/numpy.h>

#include "powercrust/result.h"

namespace powercrust::python {

template <class T>
pybind11::array_t<T> read_only(pybind11::array_t<T> a) {
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

// n values.
template <class T, class Source = T>
pybind11::array_t<T> vector_array(const std::vector<Source>& v) {
  pybind11::array_t<T> a(static_cast<pybind11::ssize_t>(v.size()));
  T* out = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<T>(v[i]);
  return read_only(std::move(a));
}

// (n, 3) float64 rows.
inline pybind11::array_t<double> points_array(const std::vector<Point>& v,
                                              bool writable = false) {
  pybind11::array_t<double> a({static_cast<pybind11::ssize_t>(v.size()), pybind11::ssize_t{3}});
  double* out = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + k] = v[i][k];
  return writable ? a : read_only(std::move(a));
}

// (n, K) rows of fixed-size index arrays.
template <std::size_t K>
pybind11::array_t<Index> rows_array(const std::vector<std::array<Index, K>>& v) {
  pybind11::array_t<Index> a({static_cast<pybind11::ssize_t>(v.size()),
                              static_cast<pybind11::ssize_t>(K)});
  Index* out = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t k = 0; k < K; ++k) out[K * i + k] = v[i][k];
  return read_only(std::move(a));
}

}  // namespace powercrust::python
