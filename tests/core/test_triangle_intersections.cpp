// SPDX-License-Identifier: GPL-3.0-or-later
// The crust's own exact crossing check (a grid broad phase, exact
// predicates) against CGAL Polygon Mesh Processing, the tests' reference.
#include <random>

#include <gtest/gtest.h>

#include "internal/triangle_intersections.h"
#include "powercrust/reconstruct.h"
#include "self_intersections.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

using internal::find_triangle_intersections;

std::size_t proper_pairs(const std::vector<internal::TriangleIndexPair>& pairs) {
  std::size_t n = 0;
  for (const auto& [a, b] : pairs) n += a != b;
  return n;
}

std::size_t degenerate_pairs(const std::vector<internal::TriangleIndexPair>& pairs) {
  return pairs.size() - proper_pairs(pairs);
}

// A square grid of n x n cells in the plane z = slope * x + offset, split
// into triangles; vertices appended to `mesh`.
void add_grid(TriangleMesh& mesh, int n, double slope, double offset, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const Index base = Index(mesh.vertices.size());
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = double(i) / n + u(rng), y = double(j) / n + u(rng);
      mesh.vertices.emplace_back(x, y, slope * x + offset + u(rng));
    }
  const auto at = [&](int i, int j) { return base + Index(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
}

TEST(TriangleIntersections, CrossingGridsGiveThePairsCgalFinds) {
  for (unsigned seed : {1u, 2u, 3u}) {
    TriangleMesh mesh;
    add_grid(mesh, 40, 0.0, 0.5, 0.004, seed);
    add_grid(mesh, 40, 0.7, 0.1, 0.004, seed + 10);
    const auto pairs = find_triangle_intersections(mesh.vertices, mesh.triangles);
    const SelfIntersectionCount reference = self_intersections(mesh);
    ASSERT_EQ(reference.not_added, 0u);
    EXPECT_GT(reference.pairs, 100u);
    EXPECT_EQ(proper_pairs(pairs), reference.pairs) << "seed " << seed;
    EXPECT_EQ(degenerate_pairs(pairs), reference.degenerate);
  }
}

TEST(TriangleIntersections, LongSliversAcrossAFineGridAreFound) {
  // Triangles of very different sizes take the grid's coarse levels.
  TriangleMesh mesh;
  add_grid(mesh, 60, 0.0, 0.5, 0.0, 7);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 30; ++k) {
    const Index v = Index(mesh.vertices.size());
    mesh.vertices.emplace_back(u(rng), u(rng), 0.2 + 0.2 * u(rng));
    mesh.vertices.emplace_back(u(rng), u(rng), 0.6 + 0.2 * u(rng));
    mesh.vertices.emplace_back(u(rng), u(rng), 0.3 + 0.4 * u(rng));
    mesh.triangles.push_back({v, v + 1, v + 2});
  }
  const auto pairs = find_triangle_intersections(mesh.vertices, mesh.triangles);
  const SelfIntersectionCount reference = self_intersections(mesh);
  EXPECT_GT(reference.pairs, 30u);
  EXPECT_EQ(proper_pairs(pairs), reference.pairs);
}

TEST(TriangleIntersections, ExactTouchIsFoundAndAHairAwayIsNot) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.25, 0.25, 0}, {0.25, 0.25, 1}, {1, 1, 1}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};  // vertex 3 lies on the first triangle
  EXPECT_EQ(find_triangle_intersections(mesh.vertices, mesh.triangles).size(), 1u);
  mesh.vertices[3].z() = 1e-15;
  EXPECT_TRUE(find_triangle_intersections(mesh.vertices, mesh.triangles).empty());
}

TEST(TriangleIntersections, NearSheetsAreFoundWithinTheClearanceOnly) {
  TriangleMesh mesh;
  // A triangle 1e-3 above another, and one sharing a corner with the first
  // that touches the second in a corner.
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.1, 0.1, 1e-3}, {1, 0.1, 1e-3}, {0.1, 1, 1e-3},
                   {0.5, 0.5, 1e-3}, {1, 1, 1}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {0, 6, 7}};
  const std::vector<internal::TriangleIndexPair> touching = {{1, 2}};
  std::vector<internal::TriangleIndexPair> near;
  EXPECT_EQ(find_triangle_intersections(mesh.vertices, mesh.triangles), touching);
  EXPECT_EQ(find_triangle_intersections(mesh.vertices, mesh.triangles, nullptr, 1e-2, &near), touching);
  EXPECT_EQ(near, (std::vector<internal::TriangleIndexPair>{{0, 1}}));  // {0, 2} share a corner
  EXPECT_EQ(find_triangle_intersections(mesh.vertices, mesh.triangles, nullptr, 1e-4, &near), touching);
  EXPECT_TRUE(near.empty());
}

// The widest gap is the distance where a corner is closest to a face; tip
// to tip, where it is below the distance, moving along its axis widens it
// by the move (what the repair relies on to part near sheets).
TEST(TriangleIntersections, WidestGapBoundsTheDistanceAndGrowsAlongItsAxis) {
  const std::array<Point, 3> flat{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  const std::array<Point, 3> above{Point(0.2, 0.2, 0.5), Point(1, 1, 2), Point(0.3, 0.2, 3)};
  const internal::WidestGap face = internal::widest_gap(flat, above);
  EXPECT_NEAR(face.gap, 0.5, 1e-12);
  EXPECT_NEAR(face.axis.z(), -1, 1e-12);  // flat on the far side of the axis
  // Two slivers in one plane, tips 0.02 apart diagonally.
  const std::array<Point, 3> a{Point(0, 0, 0), Point(-1, 0.01, 0), Point(-1, -0.01, 0)};
  const Point tip(0.01, 0.017, 0);
  const std::array<Point, 3> b{tip, tip + Point(1, 0.01, 0), tip + Point(1, -0.01, 0)};
  const internal::WidestGap tips = internal::widest_gap(a, b);
  EXPECT_GE(tips.gap, 0);
  EXPECT_LE(tips.gap, tip.norm() + 1e-15);
  std::array<Point, 3> moved = b;
  for (Point& p : moved) p -= 0.05 * tips.axis;
  EXPECT_GE(internal::widest_gap(a, moved).gap, tips.gap + 0.05 - 1e-12);
  TriangleMesh mesh;
  mesh.vertices = {a[0], a[1], a[2], b[0], b[1], b[2]};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  std::vector<internal::TriangleIndexPair> near;
  EXPECT_TRUE(find_triangle_intersections(mesh.vertices, mesh.triangles, nullptr, tips.gap * 1.01, &near).empty());
  EXPECT_EQ(near.size(), 1u);
}

TEST(TriangleIntersections, FlatTriangleIsItsOwnPair) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2 + 1e-30}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 1, 3}};
  const auto pairs = find_triangle_intersections(mesh.vertices, mesh.triangles);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], internal::TriangleIndexPair(0, 0));
}

TEST(TriangleIntersections, NoisyCrustAsWrittenMatchesCgalAndTheFocusIsASubset) {
  std::vector<Point> pts = sphere().sample(8000, Density::Uniform, 99);
  std::mt19937 rng(99);
  std::normal_distribution<double> g(0, 0.01 * 2 * std::sqrt(3.0));
  for (Point& p : pts) p += Point(g(rng), g(rng), g(rng));
  Options raw;
  raw.noise_auto = false;  // the crossings of the unsmoothed noise are the point
  raw.repair_self_intersections = false;
  TriangleMesh mesh = triangulate(reconstruct(pts, raw).crust);
  for (Point& v : mesh.vertices) v = v.cast<float>().cast<double>();
  mesh = manifold_part(mesh);  // fans from the first corner can repeat an edge
  const auto pairs = find_triangle_intersections(mesh.vertices, mesh.triangles);
  const SelfIntersectionCount reference = self_intersections(mesh);
  ASSERT_EQ(reference.not_added, 0u);
  EXPECT_GT(reference.pairs, 0u) << "the noise must make crossings for the test to mean anything";
  EXPECT_EQ(proper_pairs(pairs), reference.pairs);

  std::vector<std::uint8_t> focus(mesh.triangles.size());
  for (std::size_t t = 0; t < focus.size(); ++t) focus[t] = t % 3 == 0;
  std::vector<internal::TriangleIndexPair> expected;
  for (const auto& p : pairs)
    if (focus[p.first] || focus[p.second]) expected.push_back(p);
  EXPECT_EQ(find_triangle_intersections(mesh.vertices, mesh.triangles, &focus), expected);
}

}  // namespace
}  // namespace powercrust::test
