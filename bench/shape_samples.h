// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::bench {

// n points on "ellipsoid" (semi-axes 1, 0.7, 0.5), "bumpy" (a unit sphere
// with a sin^3 bump pattern of height 0.1) or "torus" (R 1, r 0.3, uniform
// by area), deterministic (seed 1). Empty for an unknown shape.
std::vector<Point> sample_shape(const std::string& shape, std::size_t n);

bool is_shape(const std::string& name);

}  // namespace powercrust::bench
