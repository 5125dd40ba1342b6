// SPDX-License-Identifier: GPL-3.0-or-later
// §6 and §7 on inputs whose truth is known: noise, sharp corners, holes,
// offsets, medial axis simplification.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

struct NoiseCase {
  Shape (*shape)();
  double sigma;      // fraction of the diagonal
  double outliers;   // fraction of the samples
  double tolerance;  // Hausdorff bound, fraction of the diagonal
};

class NoisyShape : public testing::TestWithParam<NoiseCase> {};

// The whole noise handling (enable_noise_handling: outliers, smoothing, the
// skinnyness test) against the paper's algorithm on the same points.
TEST_P(NoisyShape, NoiseHandlingKeepsASolidNearTheSurface) {
  const NoiseCase c = GetParam();
  const Shape shape = c.shape();
  const TriangleMesh reference = shape.reference();
  const double diag = bbox_diagonal(reference.vertices);
  const auto pts = with_noise(shape.sample(10000, Density::Uniform, 11), c.sigma * diag, c.outliers, 5);
  Options o;
  enable_noise_handling(o);
  const Result r = reconstruct(pts, o);
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.genus(), shape.genus);
  const double with_handling = hausdorff(r.crust, reference, 50000);
  EXPECT_LT(with_handling, c.tolerance * diag);
  Options paper;
  paper.noise_auto = false;
  const Result plain = reconstruct(pts, paper);
  const double without = hausdorff(plain.crust, reference, 50000);
  EXPECT_LT(with_handling, without);
  if (c.outliers > 0) {
    EXPECT_GT(r.stats.outliers_removed, 0u);
  }
  std::printf("  %s sigma %.3f outliers %.2f: hausdorff %.4f (plain %.4f, genus %ld) of diagonal, "
              "%zu outliers removed, %zu poles discarded\n",
              shape.name.c_str(), c.sigma, c.outliers, with_handling / diag, without / diag,
              check_surface(plain.crust.faces, plain.crust.vertices.size()).genus(),
              r.stats.outliers_removed, r.stats.poles_discarded_noise);
}

INSTANTIATE_TEST_SUITE_P(Noise, NoisyShape,
                         testing::Values(NoiseCase{bumpy, 0.002, 0.0, 0.01},
                                         NoiseCase{torus, 0.002, 0.0, 0.01},
                                         NoiseCase{bumpy, 0.002, 0.01, 0.01},
                                         NoiseCase{torus, 0.002, 0.01, 0.01},
                                         NoiseCase{bumpy, 0.01, 0.0, 0.03},
                                         NoiseCase{torus, 0.01, 0.0, 0.03},
                                         NoiseCase{bumpy, 0.01, 0.01, 0.03},
                                         NoiseCase{torus, 0.01, 0.01, 0.03}),
                         [](const testing::TestParamInfo<NoiseCase>& info) {
                           const NoiseCase& c = info.param;
                           return c.shape().name + "_sigma" + std::to_string(int(c.sigma * 1000)) +
                                  "permille" + (c.outliers > 0 ? "_outliers" : "");
                         });

// Outlier removal and smoothing in the result: dropped input points map to
// kNoSample, every other one to a sample; the samples were moved.
TEST(Noise, OutliersMapToNoSample) {
  auto pts = sphere().sample(3000, Density::Uniform, 4);
  pts.emplace_back(3.0, 0.0, 0.0);
  pts.emplace_back(0.0, -4.0, 0.0);
  Options o;
  enable_noise_handling(o);
  const Result r = reconstruct(pts, o);
  EXPECT_EQ(r.stats.outliers_removed, 2u);
  EXPECT_EQ(r.input_to_sample[pts.size() - 1], kNoSample);
  EXPECT_EQ(r.input_to_sample[pts.size() - 2], kNoSample);
  for (std::size_t i = 0; i + 2 < pts.size(); ++i) ASSERT_LT(r.input_to_sample[i], r.samples.size());
  EXPECT_EQ(r.samples.size(), pts.size() - 2);
  EXPECT_GT(r.stats.mean_smoothing_shift, 0.0);
  EXPECT_LT(r.stats.mean_smoothing_shift, 0.01);  // clean samples of a sphere barely move
}

// On clean samples of a smooth surface every Voronoi cell is skinny: where
// all its vertices lie within lambda of the normal, Lemma 1 bounds nothing
// and no pole may go (a bug once discarded both poles of such samples).
TEST(Noise, CleanSmoothSamplesKeepTheirPoles) {
  const auto samples = sphere().sample(5000, Density::Uniform, 8);
  Options o;
  o.noise_lambda = 0.2;
  o.sharp_corners = true;
  const Result r = reconstruct(samples, o);
  std::printf("  clean sphere 5k: %zu poles discarded, %zu samples without poles\n",
              r.stats.poles_discarded_noise, r.stats.samples_without_poles);
  EXPECT_LT(r.stats.samples_without_poles, samples.size() / 100);
}

TEST(Offset, InwardOffsetOfTheUnitSphereIsASphereOfRadius09) {
  Options o;
  o.offset = -0.1;
  const Result r = reconstruct(sphere().sample(6000, Density::Uniform, 2), o);
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold());
  for (const Point& v : r.crust.vertices) ASSERT_NEAR(v.norm(), 0.9, 0.009);
}

TEST(Offset, OffsetTorusStaysGenusOne) {
  for (double offset : {-0.05, 0.05}) {
    Options o;
    o.offset = offset;
    const Result r = reconstruct(torus().sample(5000, Density::Uniform, 2), o);
    const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
    EXPECT_TRUE(t.closed_oriented_manifold()) << offset;
    EXPECT_EQ(t.genus(), 1) << offset;
    for (const Point& v : r.crust.vertices)
      ASSERT_NEAR(std::hypot(std::hypot(v.x(), v.y()) - 1, v.z()), 0.3 + offset, 0.02) << offset;
  }
}

int boundary_loops(const Crust& crust) {
  // Count boundary edges' connected loops via a vertex-successor map.
  std::map<std::pair<Index, Index>, int> directed;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    const Index* c = crust.faces.begin(f);
    const std::uint32_t n = crust.faces.degree(f);
    for (std::uint32_t k = 0; k < n; ++k) directed[{c[k], c[(k + 1) % n]}]++;
  }
  std::map<Index, Index> next;
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) next[e.first] = e.second;
  int loops = 0;
  while (!next.empty()) {
    Index start = next.begin()->first, v = start;
    do {
      auto it = next.find(v);
      if (it == next.end()) break;
      v = it->second;
      next.erase(it);
    } while (v != start);
    ++loops;
  }
  return loops;
}

// A unit sphere's samples below z = cut.
std::vector<Point> sphere_without_cap(std::size_t n, unsigned seed, double cut) {
  std::vector<Point> pts;
  for (const Point& p : sphere().sample(n, Density::Uniform, seed))
    if (p.z() < cut) pts.push_back(p);
  return pts;
}

// With --holes: a manifold, oriented crust with exactly one boundary loop.
Result open_at_one_loop(const std::vector<Point>& pts) {
  Options o;
  o.hole_factor = 4.0;
  Result open = reconstruct(pts, o);
  const SurfaceTopology t = check_surface(open.crust.faces, open.crust.vertices.size());
  EXPECT_TRUE(t.manifold());
  EXPECT_TRUE(t.oriented());
  EXPECT_GT(t.boundary_edges, 0u);
  EXPECT_EQ(boundary_loops(open.crust), 1);
  std::printf("  holes: %zu faces omitted, %zu boundary edges\n", open.stats.faces_omitted_holes,
              t.boundary_edges);
  return open;
}

// The vertices on edges of one face only.
std::vector<Point> boundary_vertices(const Crust& crust) {
  std::map<std::pair<Index, Index>, int> edges;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    const Index* c = crust.faces.begin(f);
    const std::uint32_t n = crust.faces.degree(f);
    for (std::uint32_t k = 0; k < n; ++k)
      ++edges[{std::min(c[k], c[(k + 1) % n]), std::max(c[k], c[(k + 1) % n])}];
  }
  std::vector<Point> out;
  for (const auto& [e, count] : edges)
    if (count == 1) out.insert(out.end(), {crust.vertices[e.first], crust.vertices[e.second]});
  return out;
}

TEST(Holes, SphereWithAMissingCapHasOneBoundaryLoop) {
  const auto pts = sphere_without_cap(8000, 8, 0.6);
  const Result closed = reconstruct(pts);
  EXPECT_TRUE(check_surface(closed.crust.faces, closed.crust.vertices.size()).closed_oriented_manifold());
  open_at_one_loop(pts);
}

// A cap of radius 0.5 (30 degrees seen from the centre) cut from a unit
// sphere, 20k samples. The face spanning the opening joins the sphere's one
// inner ball with an outer ball far above, at -cos(alpha) about -0.84: a
// hole at the default angle, and one loop along the rim.
TEST(Holes, SphereWithACapOfRadiusHalfOpensAtTheRim) {
  const double rim_z = std::sqrt(0.75);
  const auto pts = sphere_without_cap(21500, 21, rim_z);
  const Result closed = reconstruct(pts);
  const SurfaceTopology tc = check_surface(closed.crust.faces, closed.crust.vertices.size());
  EXPECT_TRUE(tc.closed_oriented_manifold());
  EXPECT_EQ(tc.genus(), 0);
  for (const Point& v : closed.crust.vertices) EXPECT_LT(std::abs(v.norm() - 1.0), 0.15);
  // The whole opening is open: every boundary vertex lies on the rim.
  for (const Point& p : boundary_vertices(open_at_one_loop(pts).crust)) {
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.5, 0.03);
    EXPECT_NEAR(p.z(), rim_z, 0.03);
  }
}

TEST(Simplification, RemovesMostOfTheMedialAxisAndKeepsASolid) {
  const auto pts = bumpy().sample(8000, Density::Uniform, 3);
  // Against the paper's unsimplified power shape: every pole kept.
  Options all_poles;
  all_poles.pole_thinning = 0;
  const Result full = reconstruct(pts, all_poles);
  Options o;
  o.simplify_epsilon = 0.1;
  o.simplify_delta = 0.02;
  const Result simple = reconstruct(pts, o);
  std::printf("  simplification: %zu -> %zu power shape triangles, %zu unstable, %zu redundant\n",
              full.power_shape.triangles.size(), simple.power_shape.triangles.size(),
              simple.stats.poles_unstable, simple.stats.poles_redundant);
  EXPECT_TRUE(check_surface(simple.crust.faces, simple.crust.vertices.size()).closed_oriented_manifold());
  EXPECT_GT(simple.stats.poles_unstable + simple.stats.poles_redundant, 0u);
  EXPECT_LT(simple.power_shape.triangles.size() * 20, full.power_shape.triangles.size());
}


// The power shape as triangles over its pole centres; its lone edges are
// added to `edge_points` as points along them.
TriangleMesh power_shape_mesh(const Result& r, std::vector<Point>& edge_points) {
  TriangleMesh m;
  for (Index p : r.power_shape.vertex_pole) m.vertices.push_back(r.poles[p].center);
  m.triangles = r.power_shape.triangles;
  for (const auto& e : r.power_shape.edges)
    for (int k = 0; k <= 10; ++k)
      edge_points.push_back(m.vertices[e[0]] + (m.vertices[e[1]] - m.vertices[e[0]]) * (k / 10.0));
  return m;
}

// Largest distance from points on one power shape to the triangles of the
// other (an upper bound where the other has lone edges).
double power_shape_hausdorff(const Result& a, const Result& b) {
  std::vector<Point> edges_a, edges_b;
  const TriangleMesh ma = power_shape_mesh(a, edges_a), mb = power_shape_mesh(b, edges_b);
  auto from_a = surface_points(ma, 50000, 1), from_b = surface_points(mb, 50000, 2);
  from_a.insert(from_a.end(), edges_a.begin(), edges_a.end());
  from_b.insert(from_b.end(), edges_b.begin(), edges_b.end());
  return std::max(distances(from_a, MeshDistance(mb)).max, distances(from_b, MeshDistance(ma)).max);
}

// Paper Fig. 16: simplification keeps the stable part of the medial axis,
// so a clean and a noisy sample give nearly the same simplified axis.
TEST(Simplification, NoisyAndCleanSamplesGiveTheSameSimplifiedAxis) {
  const Shape shape = ellipsoid();
  const double diag = bbox_diagonal(shape.reference().vertices);
  const auto clean = shape.sample(20000, Density::Uniform, 21);
  const auto noisy = with_noise(shape.sample(20000, Density::Uniform, 22), 0.002 * diag, 0.0, 5);
  Options paper;
  paper.pole_thinning = 0;
  paper.noise_auto = false;
  const std::size_t unsimplified = reconstruct(noisy, paper).power_shape.triangles.size();
  Options o;
  enable_noise_handling(o);
  o.simplify_epsilon = 0.3;
  o.simplify_delta = 0.01;
  const Result a = reconstruct(clean, o), b = reconstruct(noisy, o);
  ASSERT_FALSE(a.power_shape.triangles.empty());
  ASSERT_FALSE(b.power_shape.triangles.empty());
  const double apart = power_shape_hausdorff(a, b);
  std::printf("  simplified axes %.4f of the diagonal apart; triangles %zu -> %zu (clean %zu)\n",
              apart / diag, unsimplified, b.power_shape.triangles.size(),
              a.power_shape.triangles.size());
  EXPECT_LT(apart, 0.02 * diag);
  EXPECT_GE(unsimplified, 20 * b.power_shape.triangles.size());
  EXPECT_GE(unsimplified, 20 * a.power_shape.triangles.size());
  EXPECT_TRUE(check_surface(b.crust.faces, b.crust.vertices.size()).closed_oriented_manifold());
}

}  // namespace
}  // namespace powercrust::test
