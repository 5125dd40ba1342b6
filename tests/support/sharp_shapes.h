// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shapes with sharp edges (§6.2): samples on the exact surface and points
// on the exact edges and corners, to measure how well a crust keeps them.
#include <cmath>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::test {

struct SharpShape {
  std::vector<Point> samples;
  std::vector<Point> edge_points;  // on every sharp edge, corners included
  double area = 0;
  // The mean sample spacing, sqrt(area / samples).
  double spacing() const { return std::sqrt(area / double(samples.size())); }
};

// The cube [-1, 1]^3: twelve convex edges, eight corners.
SharpShape sampled_cube(std::size_t n, unsigned seed);

// That cube with a cylinder of radius 0.5 standing on its top face, up to
// z = 2: a concave circular edge at its foot, a convex one at its top.
SharpShape sampled_cylinder_on_cube(std::size_t n, unsigned seed);

// Two plates [-half, half]^2, 0.04 thick and 0.04 apart (shapes.py's
// plates, cut to size): two solids whose balls are about 0.02 across.
SharpShape sampled_plates(double half, std::size_t n, unsigned seed);

// The distance from p to the surface of sampled_cube's solid.
double distance_to_cube(const Point& p);

// The distance from p to the surface of sampled_cylinder_on_cube's solid:
// the union of the cube and the cylinder.
double distance_to_cylinder_on_cube(const Point& p);

}  // namespace powercrust::test
