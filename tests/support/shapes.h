// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test shapes with known truth: samples drawn on the exact surface, and a
// fine reference triangulation to measure distances against.
#include <array>
#include <random>
#include <string>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::test {

struct TriangleMesh {
  std::vector<Point> vertices;
  std::vector<std::array<Index, 3>> triangles;
};

enum class Density { Uniform, NonUniform };  // NonUniform: 10:1 from -x to +x

struct Shape {
  std::string name;
  int genus = 0;
  // Samples n points on the surface, deterministically from seed.
  std::vector<Point> (*sample)(std::size_t n, Density density, unsigned seed) = nullptr;
  TriangleMesh (*reference)() = nullptr;
};

Shape sphere();     // radius 1 at the origin
Shape ellipsoid();  // semi-axes (1, 0.7, 0.5)
Shape torus();      // R = 1, r = 0.3, around the z axis
Shape bumpy();      // unit sphere with twelve smooth bumps of height 0.15

double bbox_diagonal(const std::vector<Point>& points);

// Gaussian noise of deviation sigma on every coordinate, then
// outlier_fraction x pts.size() points uniform in the samples' bounding box.
std::vector<Point> with_noise(std::vector<Point> pts, double sigma, double outlier_fraction,
                              unsigned seed);

}  // namespace powercrust::test
