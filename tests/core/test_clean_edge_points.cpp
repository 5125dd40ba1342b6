// SPDX-License-Identifier: GPL-3.0-or-later
// Clean samples of shapes with sharp edges, with outliers in the bounding
// box, at the defaults: the estimate removes the outliers (no smoothing:
// the samples are clean), and points are added where the faces of the
// samples left meet (sample_denoising.h edge_points_of_clean_samples), so
// that the crust no longer cuts the edges off where random samples leave a
// strip along an edge unsampled. Measured against the exact edges and
// surface: the worst edge point and the farthest crust vertex within 1% of
// the diagonal (issue #15's bound with outliers), the mean edge point well
// within half a spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"
#include "sharp_shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

struct EdgeCase {
  const char* name;
  SharpShape (*sample)(std::size_t, unsigned);
  double (*distance)(const Point&);
  double diagonal;
  unsigned seed;
};

class CleanEdgePoints : public testing::TestWithParam<EdgeCase> {};

TEST_P(CleanEdgePoints, KeepTheEdgesOfCleanSamplesWithOutliers) {
  const EdgeCase c = GetParam();
  SharpShape shape = c.sample(20000, c.seed);
  shape.samples = with_noise(shape.samples, 0.0, 0.01, c.seed + 1);
  const Result r = reconstruct(shape.samples);
  const DistanceStats edges = distances(shape.edge_points, MeshDistance(triangulate(r.crust)));
  double farthest = 0;
  for (const Point& v : r.crust.vertices) farthest = std::max(farthest, c.distance(v));
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  std::printf("  %s seed %u: %zu outliers removed, %zu edge points added; edge -> crust mean "
              "%.3f, worst %.3f spacings (%.3f%% of the diagonal); farthest crust vertex %.3f%%\n",
              c.name, c.seed, r.stats.outliers_removed, r.stats.edge_samples_added,
              edges.mean / shape.spacing(), edges.max / shape.spacing(),
              100 * edges.max / c.diagonal, 100 * farthest / c.diagonal);
  EXPECT_EQ(r.options_used.smoothing_neighbors, 0u);
  EXPECT_GT(r.stats.outliers_removed, 0u);
  EXPECT_GT(r.stats.edge_samples_added, 0u);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.genus(), 0);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(r.stats.crust_self_intersections_left, 0u);
  EXPECT_LT(edges.mean, 0.25 * shape.spacing());
  EXPECT_LT(edges.max, 0.01 * c.diagonal);
  EXPECT_LT(farthest, 0.01 * c.diagonal);
}

const double kCubeDiagonal = 2 * std::sqrt(3.0);
const double kCylinderOnCubeDiagonal = std::sqrt(2 * 2 + 2 * 2 + 3 * 3.0);

INSTANTIATE_TEST_SUITE_P(
    Outliers, CleanEdgePoints,
    testing::Values(EdgeCase{"cube", sampled_cube, distance_to_cube, kCubeDiagonal, 31},
                    EdgeCase{"cube", sampled_cube, distance_to_cube, kCubeDiagonal, 32},
                    EdgeCase{"cylinder_on_cube", sampled_cylinder_on_cube,
                             distance_to_cylinder_on_cube, kCylinderOnCubeDiagonal, 33},
                    EdgeCase{"cylinder_on_cube", sampled_cylinder_on_cube,
                             distance_to_cylinder_on_cube, kCylinderOnCubeDiagonal, 34}),
    [](const testing::TestParamInfo<EdgeCase>& info) {
      return std::string(info.param.name) + "_seed" + std::to_string(info.param.seed);
    });

}  // namespace
}  // namespace powercrust::test
