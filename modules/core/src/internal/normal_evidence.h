// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Oriented normals as labeling evidence (Options::normal_use): a pole on the
// side a sample's normal points to is outside the solid.
#include <cmath>
#include <vector>

#include "internal/pole_set.h"
#include "powercrust/options.h"
#include "powercrust/result.h"

namespace powercrust::internal {

// Per sample, the unit normal of the first input point it stands for; zero
// where that normal is zero or not finite. Empty when `normals` is.
std::vector<Point> sample_normals(const std::vector<Point>& normals,
                                  const std::vector<Index>& input_to_sample, std::size_t samples);

// The cosine of the angle between a sample's unit normal and the direction
// from the sample to a pole centre: > 0 says outer, < 0 inner; 0 when the
// normal is unknown or the pole sits on the sample.
inline double normal_cosine(const Point& normal, const Point& sample, const Point& pole) {
  const Point to_pole = pole - sample;
  const double length = to_pole.norm();
  return length > 0 ? normal.dot(to_pole) / length : 0.0;
}

// Compares the normals with the labels of Fig. 8 over every sample's poles
// and decides, by options.normals, whether the settling uses them.
NormalCheck check_normals(const std::vector<Point>& samples, const std::vector<Point>& normals,
                          const PoleSet& poles, const std::vector<PoleLabel>& labels,
                          const Options& options);

// What the normals say of each pole, for the settling: the sums of
// |normal_cosine| over the four samples on its ball that put it inside and
// that put it outside (negated normals when the check flipped them). Empty
// when the check did not pass them.
struct NormalVotes {
  std::vector<double> inner, outer;
  bool empty() const { return inner.empty(); }
};
NormalVotes pole_normal_votes(const std::vector<Point>& samples, const std::vector<Point>& normals,
                              const PoleSet& poles, const NormalCheck& check);

}  // namespace powercrust::internal
