// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A degree-2 height function fitted to a few samples in their principal
// frame (the jet of Cazals and Pouget at degree 2): the noise estimate reads
// its residual, the smoothing projects samples onto it.
#include <vector>

#include <Eigen/Core>

#include "powercrust/result.h"

namespace powercrust::internal {

struct LocalQuadric {
  Point centre = Point::Zero();
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // column 0: the normal
  double scale = 1;  // u, v, h are in units of the samples' spread
  Eigen::Matrix<double, 6, 1> coefficients = Eigen::Matrix<double, 6, 1>::Zero();
  double rms_residual = 0;  // along the normal, over the fitted samples
  bool valid = false;       // false: fewer than 7 samples
};

// Fits h(u, v) = c0 + c1 u + c2 v + c3 u^2 + c4 uv + c5 v^2 to the samples
// `subset` of `samples`, by least squares.
LocalQuadric fit_quadric(const std::vector<Point>& samples, const std::vector<Index>& subset);

// p moved along the normal onto the fitted surface.
Point project(const LocalQuadric& q, const Point& p);

}  // namespace powercrust::internal
