// SPDX-License-Identifier: GPL-3.0-or-later
// The sides of a sharp edge (edge_sides.h), on a noisy cube whose faces are
// known: next to an edge, the sharpened normals are the faces' normals and
// a sample's side leaves out the other face; on a face, away from edges,
// noise does not split the neighbourhood.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "internal/edge_sides.h"
#include "internal/nearest_samples.h"
#include "shapes.h"
#include "sharp_shapes.h"

namespace powercrust::test {
namespace {

using internal::bilateral_normal;
using internal::kSharpeningPasses;
using internal::principal_normal;
using internal::same_side;

constexpr unsigned kNeighbours = 48;   // the smoothing's fewest
constexpr unsigned kNormalCount = 24;  // edge_normals() below noise level 0.5

struct NoisyCube {
  SharpShape clean;
  std::vector<Point> samples;
  std::vector<std::vector<Index>> nearest;
};

NoisyCube noisy_cube(unsigned seed) {
  NoisyCube c{sampled_cube(20000, seed), {}, {}};
  c.samples = with_noise(c.clean.samples, 0.002 * 2 * std::sqrt(3.0), 0.0, seed + 1);
  const internal::NearestSamples tree(c.samples);
  for (std::size_t i = 0; i < c.samples.size(); ++i) c.nearest.push_back(tree.of(i, kNeighbours));
  return c;
}

// The face a clean sample lies on: the axis where it reaches +-1.
int face_axis(const Point& p) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(p[a]) > std::abs(p[axis])) axis = a;
  return axis;
}

// How many of the cube's three coordinates lie within `band` of +-1.
int coordinates_near_faces(const Point& p, double band) {
  int near = 0;
  for (int a = 0; a < 3; ++a) near += std::abs(p[a]) > 1.0 - band;
  return near;
}

std::vector<Point> sharpened(const NoisyCube& c, std::vector<Point> normals) {
  std::vector<Point> next(normals.size());
  for (int pass = 0; pass < kSharpeningPasses; ++pass) {
    for (std::size_t i = 0; i < normals.size(); ++i)
      next[i] = bilateral_normal(normals, c.nearest[i], kNormalCount);
    normals.swap(next);
  }
  return normals;
}

double share_within(const std::vector<Point>& normals, const std::vector<std::size_t>& which,
                    double degrees) {
  std::size_t good = 0;
  for (std::size_t i : which) {
    const double largest = normals[i].cwiseAbs().maxCoeff();  // a face's normal is an axis
    good += largest >= std::cos(degrees * M_PI / 180);
  }
  return double(good) / double(which.size());
}

TEST(EdgeSides, NormalsPartAtAnEdgeAndTheSideLeavesOutTheOtherFace) {
  const NoisyCube c = noisy_cube(21);
  const double spacing = c.clean.spacing();
  std::vector<Point> principal(c.samples.size());
  for (std::size_t i = 0; i < c.samples.size(); ++i)
    principal[i] = principal_normal(c.samples, c.nearest[i], kNormalCount);
  const std::vector<Point> normals = sharpened(c, principal);
  std::vector<std::size_t> at_edges, on_faces;
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const Point& p = c.clean.samples[i];
    if (coordinates_near_faces(p, 1.5 * spacing) == 2) at_edges.push_back(i);
    if (coordinates_near_faces(p, 5 * spacing) == 1) on_faces.push_back(i);
  }
  const double before = share_within(principal, at_edges, 20),
               after = share_within(normals, at_edges, 20);
  std::size_t other_face = 0, left_out = 0, kept = 0, listed = 0;
  for (std::size_t i : at_edges) {
    const auto side = same_side(c.nearest[i], normals);
    for (Index j : c.nearest[i]) {
      // j's face, told by i's normal: the side i's normal chose.
      if (face_axis(c.clean.samples[j]) == face_axis(normals[i])) continue;
      if (coordinates_near_faces(c.clean.samples[j], 1.5 * spacing) == 2) continue;  // in doubt
      ++other_face;
      left_out += std::find(side.begin(), side.end(), j) == side.end();
    }
  }
  for (std::size_t i : on_faces) {
    kept += same_side(c.nearest[i], normals).size();
    listed += c.nearest[i].size();
  }
  std::printf("  noisy cube 20k: %zu samples within 1.5 spacings of an edge, normal within 20 "
              "degrees of a face's: %.1f%% principal, %.1f%% sharpened; other face's "
              "neighbours left out %.1f%%; on the faces %.2f%% of neighbours kept\n",
              at_edges.size(), 100 * before, 100 * after, 100.0 * left_out / other_face,
              100.0 * kept / listed);
  EXPECT_GT(after, 0.5);
  EXPECT_GT(after, before + 0.2);
  EXPECT_GT(double(left_out) / other_face, 0.9);
  EXPECT_GT(double(kept) / listed, 0.99);
}

}  // namespace
}  // namespace powercrust::test
