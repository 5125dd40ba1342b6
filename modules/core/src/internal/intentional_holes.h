// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/pole_set.h"

namespace powercrust::internal {

// The local sample spacing at each pole: the largest nearest-neighbour
// distance among the samples on its ball.
std::vector<double> pole_spacing(const PoleSet& poles);

// §7.1: does the face between these two balls span a hole in the data?
bool is_hole_face(const Point& c_in, double r_in, double spacing_in, const Point& c_out,
                  double r_out, double spacing_out, const Options& options);

}  // namespace powercrust::internal
