// SPDX-License-Identifier: GPL-3.0-or-later
// Outliers a few spacings off a cleanly sampled surface
// (sample_denoising.h flag_off_surface_samples): their distances to their
// nearest look like anyone's, so the RMS-distance test keeps them, and the
// crust spikes out to each. On a clean cube and a cylinder standing on it,
// with such outliers next to random samples, faces, edges and corners
// alike, the outliers go and all but one or two in 20k of the shape's own
// samples stay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "internal/nearest_samples.h"
#include "internal/sample_denoising.h"
#include "sharp_shapes.h"

namespace powercrust::test {
namespace {

struct Flagged {
  std::size_t outliers = 0, off_by_a_spacing = 0, of_them_flagged = 0, samples_flagged = 0;
};

// `count` outliers, each 1.5 to 4 spacings from a random sample in a random
// direction, added to the shape's clean samples, then flagged.
Flagged flag(const SharpShape& shape, double (*distance)(const Point&), std::size_t count,
             unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, shape.samples.size() - 1);
  std::uniform_real_distribution<double> length(1.5 * shape.spacing(), 4.0 * shape.spacing());
  std::normal_distribution<double> g;
  std::vector<Point> samples = shape.samples;
  for (std::size_t k = 0; k < count; ++k) {
    const Point direction = Point(g(rng), g(rng), g(rng)).normalized();
    samples.push_back(shape.samples[pick(rng)] + length(rng) * direction);
  }
  const internal::NearestSamples tree(samples);
  std::vector<std::uint8_t> outlier(samples.size(), 0);
  internal::flag_off_surface_samples(samples, tree, outlier, [](double) {});
  Flagged f;
  f.outliers = count;
  for (std::size_t i = 0; i < shape.samples.size(); ++i) f.samples_flagged += outlier[i];
  for (std::size_t i = shape.samples.size(); i < samples.size(); ++i) {
    const double d = distance(samples[i]) / shape.spacing();
    if (d < 1.0) continue;  // landed next to the surface
    ++f.off_by_a_spacing;
    f.of_them_flagged += outlier[i];
  }
  return f;
}

void expect_found(const char* name, const Flagged& f) {
  std::printf("  %s: %zu outliers, %zu of them a spacing or more off the surface, %zu of those "
              "flagged; samples of the surface flagged: %zu\n",
              name, f.outliers, f.off_by_a_spacing, f.of_them_flagged, f.samples_flagged);
  EXPECT_GT(f.off_by_a_spacing, f.outliers / 2);
  // Over 10 draws of each shape: 87-96% found; 0 samples flagged on 15 of
  // the 20, 1 or 2 (next to an edge) on the others.
  EXPECT_GE(f.of_them_flagged, 0.8 * double(f.off_by_a_spacing));
  EXPECT_LE(f.samples_flagged, 2u);
}

TEST(OffSurfaceOutliers, GoFromACleanCubeWhoseSamplesAlmostAllStay) {
  expect_found("cube 20k", flag(sampled_cube(20000, 31), distance_to_cube, 200, 32));
}

TEST(OffSurfaceOutliers, GoFromACleanCylinderOnACubeWhoseSamplesAlmostAllStay) {
  expect_found("cylinder on a cube 20k",
               flag(sampled_cylinder_on_cube(20000, 33), distance_to_cylinder_on_cube, 200, 34));
}

}  // namespace
}  // namespace powercrust::test
