// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// §6.1: the lower bound on LFS(s) that Lemma 1 gives from one Voronoi vertex
// x of the cell of s, with lambda the user's estimate of r' (arcsin lambda
// approximated by lambda, as in the paper).
#include <cmath>
#include <limits>

#include "powercrust/result.h"

namespace powercrust::internal {

// normal: unit vector from s towards its first pole. Returns +inf where the
// lemma says nothing (beta <= lambda).
inline double lfs_lower_bound(const Point& s, const Point& normal, const Point& x, double lambda) {
  const Point v = x - s;
  const double d = v.norm();
  if (d <= 0) return std::numeric_limits<double>::infinity();
  const double beta = std::acos(std::min(1.0, std::abs(v.dot(normal)) / d));
  if (beta <= lambda) return std::numeric_limits<double>::infinity();
  return d * std::sin(beta - lambda) / lambda;
}

}  // namespace powercrust::internal
