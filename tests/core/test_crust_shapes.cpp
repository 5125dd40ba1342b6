// SPDX-License-Identifier: GPL-3.0-or-later
// The crust of well-sampled smooth shapes: a closed, oriented 2-manifold of
// the right genus, through the samples, close to the true surface.
#include <gtest/gtest.h>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

struct Case {
  Shape (*shape)();
  Density density;
  std::size_t n;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  return info.param.shape().name +
         (info.param.density == Density::Uniform ? "_uniform" : "_nonuniform");
}

// Every corner of a crust face is a power vertex on the radical plane of
// the face's inner and outer polar balls.
double worst_power_gap(const Result& r) {
  auto power = [&](const Point& x, Index p) {
    return (x - r.poles[p].center).squaredNorm() - r.poles[p].radius * r.poles[p].radius;
  };
  double worst = 0;
  for (std::size_t f = 0; f < r.crust.faces.size(); ++f)
    for (const Index* c = r.crust.faces.begin(f); c != r.crust.faces.end(f); ++c) {
      const Point& x = r.crust.vertices[*c];
      worst = std::max(worst, std::abs(power(x, r.crust.inner_pole[f]) -
                                       power(x, r.crust.outer_pole[f])));
    }
  return worst;
}

class CrustOnShape : public testing::TestWithParam<Case> {};

TEST_P(CrustOnShape, IsClosedOrientedManifoldNearTheSurface) {
  const Shape shape = GetParam().shape();
  const auto samples = shape.sample(GetParam().n, GetParam().density, 7);
  const Result r = reconstruct(samples);
  const TriangleMesh reference = shape.reference();
  const double diag = bbox_diagonal(reference.vertices);

  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold())
      << "boundary " << t.boundary_edges << " non-manifold e/v " << t.non_manifold_edges << "/"
      << t.non_manifold_vertices << " misoriented " << t.misoriented_edges;
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.genus(), shape.genus);
  EXPECT_EQ(r.stats.non_manifold_vertices_split, 0u) << "smooth, well sampled: no pinches";
  EXPECT_GT(enclosed_volume(r.crust), 0) << "faces must point outward";
  // Welding moves corners by about weld_tolerance; a misplaced power
  // vertex is off by orders of magnitude more.
  EXPECT_LT(worst_power_gap(r), 1e-4 * diag * diag);

  const MeshDistance to_crust(triangulate(r.crust));
  EXPECT_LT(distances(samples, to_crust).max, 0.005 * diag) << "samples lie on the crust";
  EXPECT_LT(hausdorff(r.crust, reference, 100000), 0.01 * diag);
  EXPECT_LE(r.crust.faces.size(), 10 * samples.size()) << "crust faces per sample";
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, CrustOnShape,
    testing::Values(Case{sphere, Density::Uniform, 8000}, Case{sphere, Density::NonUniform, 8000},
                    Case{ellipsoid, Density::Uniform, 8000},
                    Case{ellipsoid, Density::NonUniform, 8000},
                    Case{torus, Density::Uniform, 6000}, Case{torus, Density::NonUniform, 6000},
                    Case{bumpy, Density::Uniform, 10000},
                    Case{bumpy, Density::NonUniform, 10000}),
    case_name);

}  // namespace
}  // namespace powercrust::test
