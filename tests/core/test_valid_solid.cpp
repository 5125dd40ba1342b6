// SPDX-License-Identifier: GPL-3.0-or-later
// The output is a valid solid: closed, 2-manifold, oriented, no two
// triangles of its written triangulation crossing or touching (exact
// predicates), one component per object, the object's genus.
#include <gtest/gtest.h>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "self_intersections.h"
#include "shapes.h"
#include "sharp_shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

void expect_valid_solid(const Result& r, long genus, std::size_t components = 1) {
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold())
      << "boundary " << t.boundary_edges << " non-manifold e/v " << t.non_manifold_edges << "/"
      << t.non_manifold_vertices << " misoriented " << t.misoriented_edges;
  EXPECT_EQ(t.components, components);
  EXPECT_EQ(t.genus(), genus);
  EXPECT_GT(enclosed_volume(r.crust), 0) << "faces must point outward";
  const SelfIntersectionCount si = self_intersections(r.crust);
  EXPECT_EQ(si.pairs, 0u) << "crossing or touching triangle pairs";
  EXPECT_EQ(si.degenerate, 0u) << "zero-area triangles";
  EXPECT_EQ(si.not_added, 0u);
}

struct SmoothCase {
  Shape (*shape)();
  Density density;
};

class ValidSolidOnSmoothShape : public testing::TestWithParam<SmoothCase> {};

// 20k samples, a seed no other test uses.
TEST_P(ValidSolidOnSmoothShape, At20k) {
  const Shape shape = GetParam().shape();
  const Result r = reconstruct(shape.sample(20000, GetParam().density, 1234));
  expect_valid_solid(r, shape.genus);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, ValidSolidOnSmoothShape,
    testing::Values(SmoothCase{sphere, Density::Uniform}, SmoothCase{sphere, Density::NonUniform},
                    SmoothCase{ellipsoid, Density::Uniform},
                    SmoothCase{ellipsoid, Density::NonUniform},
                    SmoothCase{torus, Density::Uniform}, SmoothCase{torus, Density::NonUniform},
                    SmoothCase{bumpy, Density::Uniform}, SmoothCase{bumpy, Density::NonUniform}),
    [](const testing::TestParamInfo<SmoothCase>& info) {
      return info.param.shape().name +
             (info.param.density == Density::Uniform ? "_uniform" : "_nonuniform");
    });

TEST(ValidSolidOnSharpShape, CubeAt20k) {
  expect_valid_solid(reconstruct(sampled_cube(20000, 1234).samples), 0);
}

TEST(ValidSolidOnSharpShape, CylinderOnCubeAt20k) {
  expect_valid_solid(reconstruct(sampled_cylinder_on_cube(20000, 1234).samples), 0);
}

}  // namespace
}  // namespace powercrust::test
