// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// numpy arrays in: the samples powercrust::reconstruct takes.
#include <vector>

#include <pybind11/pybind11.h>

#include "powercrust/result.h"

namespace powercrust::python {

// Any (n, 3) float32 or float64 array, in any memory order, is read in
// place and copied once into the std::vector the library takes (its only
// copy of the input). Other number arrays and nested lists go through
// numpy.asarray(float64) first. Throws powercrust::Error on a wrong shape or
// type; NaN and too few points are the library's to report. Call with the
// GIL held; the copy itself runs without it.
// `name` is the argument's, for the message.
std::vector<Point> points_from_array(const pybind11::object& points, const char* name = "points");

}  // namespace powercrust::python
