// SPDX-License-Identifier: GPL-3.0-or-later
// check_surface on hand-made polygon surfaces whose topology is known.
#include <gtest/gtest.h>

#include "powercrust/surface_check.h"

namespace powercrust {
namespace {

// A unit cube as six outward quads over vertices 0..7 (bit i = axis i).
Polygons cube(std::uint32_t base = 0) {
  const std::uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                 {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  Polygons p;
  for (const auto& f : q) {
    std::uint32_t v[4] = {f[0] + base, f[1] + base, f[2] + base, f[3] + base};
    p.add(v, v + 4);
  }
  return p;
}

TEST(SurfaceCheck, CubeIsAClosedOrientedSphere) {
  const SurfaceTopology t = check_surface(cube(), 8);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.genus(), 0);
  EXPECT_EQ(t.components, 1u);
}

TEST(SurfaceCheck, MissingFaceLeavesBoundary) {
  Polygons p = cube();
  p.offsets.pop_back();
  p.indices.resize(p.offsets.back());
  const SurfaceTopology t = check_surface(p, 8);
  EXPECT_EQ(t.boundary_edges, 4u);
  EXPECT_FALSE(t.closed_oriented_manifold());
}

TEST(SurfaceCheck, FlippedFaceIsMisoriented) {
  Polygons p = cube();
  std::reverse(p.indices.begin(), p.indices.begin() + 4);
  const SurfaceTopology t = check_surface(p, 8);
  EXPECT_EQ(t.misoriented_edges, 4u);
  EXPECT_FALSE(t.oriented());
}

TEST(SurfaceCheck, CubesSharingOneVertexAreNonManifoldThere) {
  Polygons p = cube();
  const Polygons second = cube(7);  // vertex 7 of the first is vertex 0 of the second
  for (std::size_t f = 0; f < second.size(); ++f) p.add(second.begin(f), second.end(f));
  const SurfaceTopology t = check_surface(p, 15);
  EXPECT_EQ(t.non_manifold_vertices, 1u);
  EXPECT_EQ(t.non_manifold_edges, 0u);
  EXPECT_EQ(t.components, 2u);
}

TEST(SurfaceCheck, ThreeFacesOnAnEdgeAreNonManifold) {
  Polygons p = cube();
  const std::uint32_t fin[3] = {0, 1, 8};
  p.add(fin, fin + 3);
  EXPECT_GE(check_surface(p, 9).non_manifold_edges, 1u);
}

}  // namespace
}  // namespace powercrust
