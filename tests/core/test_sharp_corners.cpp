// SPDX-License-Identifier: GPL-3.0-or-later
// §6.2 sharp corners: samples whose Voronoi cell fails the skinnyness test
// lose both poles, so the faces of the flat sides extend and meet at the
// edge. Measured as the distance from points on the true edges and corners
// to the crust: closer than without on average; the worst point stays
// about one spacing away with or without: on the 20k cube it is a point of
// an edge whose nearest sample is 1.07 spacings away, a gap in the random
// sample that the crust cuts across.
#include <gtest/gtest.h>

#include <cstdio>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "sharp_shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

struct EdgeFit {
  DistanceStats distance;
  bool closed = false;
  long genus = -1;
};

EdgeFit fit(const SharpShape& shape, bool sharp) {
  Options o;
  o.noise_lambda = sharp ? 0.1 : 0.0;  // as the apps' --sharp
  o.sharp_corners = sharp;
  const Result r = reconstruct(shape.samples, o);
  const MeshDistance to_crust(triangulate(r.crust));
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  return {distances(shape.edge_points, to_crust), t.closed_oriented_manifold(), t.genus()};
}

void expect_sharper(const char* name, const SharpShape& shape) {
  const EdgeFit plain = fit(shape, false), sharp = fit(shape, true);
  std::printf("  %s, spacing %.4f: edge -> crust max %.4f mean %.4f plain, %.4f / %.4f sharp\n",
              name, shape.spacing(), plain.distance.max, plain.distance.mean, sharp.distance.max,
              sharp.distance.mean);
  EXPECT_TRUE(sharp.closed && plain.closed);
  EXPECT_EQ(sharp.genus, 0);
  EXPECT_EQ(plain.genus, 0);
  // The mean is what the sharp edges improve; the worst point (a gap in
  // the sample at an edge) stays about one spacing away (measured 1.0-1.15
  // x sqrt(area / n)).
  EXPECT_LT(sharp.distance.mean, 0.9 * plain.distance.mean);
  EXPECT_LT(sharp.distance.mean, 0.15 * shape.spacing());
  EXPECT_LE(sharp.distance.max, 1.2 * shape.spacing()) << "the worst point, at a gap along an edge";
}

TEST(SharpCorners, CubeEdgesAndCornersComeCloser) {
  expect_sharper("cube 20k", sampled_cube(20000, 1));
}

TEST(SharpCorners, ConvexAndConcaveEdgesOfACylinderOnACube) {
  expect_sharper("cylinder on cube 20k", sampled_cylinder_on_cube(20000, 2));
}

}  // namespace
}  // namespace powercrust::test
