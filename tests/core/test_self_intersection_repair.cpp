// SPDX-License-Identifier: GPL-3.0-or-later
// The repair of the written crust where the extracted power crust crosses
// itself: a noisy sphere at the defaults without noise handling (which
// would smooth it) makes crossing and touching triangles (rounded power
// vertices, welded clusters, float coordinates).
#include <random>

#include <gtest/gtest.h>

#include "internal/triangle_intersections.h"
#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "self_intersections.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

std::vector<Point> noisy_sphere(double sigma_of_diagonal, unsigned seed) {
  std::vector<Point> pts = sphere().sample(20000, Density::Uniform, seed);
  Eigen::AlignedBox3d box;
  for (const Point& p : pts) box.extend(p);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, sigma_of_diagonal * box.diagonal().norm());
  for (Point& p : pts) p += Point(g(rng), g(rng), g(rng));
  return pts;
}

// The defaults, but the noise left in: these tests need the crust it makes.
Options unsmoothed() {
  Options o;
  o.noise_auto = false;
  return o;
}

bool float_representable(const Point& p) {
  return p.cast<float>().cast<double>() == p;
}

std::size_t near_pairs(const Crust& crust, double of_diagonal) {
  const TriangleMesh mesh = triangulate(crust);
  Eigen::AlignedBox3d box;
  for (const Point& v : mesh.vertices) box.extend(v);
  std::vector<internal::TriangleIndexPair> near;
  internal::find_triangle_intersections(mesh.vertices, mesh.triangles, nullptr,
                                        of_diagonal * box.diagonal().norm(), &near);
  return near.size();
}

TEST(SelfIntersectionRepair, NoisySphereLosesAllCrossingsAndKeepsItsTopology) {
  const std::vector<Point> pts = noisy_sphere(0.01, 4321);
  Options raw = unsmoothed();
  raw.repair_self_intersections = false;
  const Result before = reconstruct(pts, raw);
  ASSERT_GT(self_intersections(before.crust).pairs, 0u)
      << "the input must make crossings for this test to mean anything";

  const Result r = reconstruct(pts, unsmoothed());
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold());
  // What the float formats write is what was checked and repaired.
  for (const Point& v : r.crust.vertices) ASSERT_TRUE(float_representable(v)) << v.transpose();
  // The reported count of pairs left is the truth, by the tests' own
  // checker, plus the pairs sharing no corner nearer than 2e-9 of the
  // diagonal (which tolerance-based checkers count as touching).
  const SelfIntersectionCount si = self_intersections(r.crust);
  EXPECT_EQ(si.pairs + si.degenerate + near_pairs(r.crust, 2e-9), r.stats.crust_self_intersections_left);
  EXPECT_EQ(si.not_added, 0u);
  // All of them cleared (the last 4 were near pairs across a fold CGAL's
  // fill made, until folds were flipped).
  EXPECT_GT(r.stats.crust_self_intersections_found, 0u);
  EXPECT_EQ(r.stats.crust_self_intersections_left, 0u)
      << r.stats.crust_self_intersections_left << " of " << r.stats.crust_self_intersections_found
      << " left";
  // The repair is local: it keeps the topology and nearly every polygon.
  const SurfaceTopology t0 = check_surface(before.crust.faces, before.crust.vertices.size());
  EXPECT_EQ(t.genus(), t0.genus());
  EXPECT_EQ(t.components, t0.components);
  EXPECT_LT(r.stats.crust_faces_retriangulated, before.crust.faces.size() / 20);
}

}  // namespace
}  // namespace powercrust::test
