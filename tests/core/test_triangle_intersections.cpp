// SPDX-License-Identifier: GPL-3.0-or-later
// The crust's own exact crossing check (a grid broad phase, exact
// predicates) against CGAL Polygon Mesh Processing, the tests' reference.
#include <numeric>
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

TEST(TriangleIntersections, ASoupOfManySizesGivesThePairsCgalFinds) {
  // Loose triangles from 0.005 to 0.2 across, some of them needles along x:
  // a cell's residents differ in width, and each box meets only a window of
  // its neighbours' residents sorted by low x.
  for (unsigned seed : {21u, 22u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1), size(-2.3, -0.7), offset(-1, 1);
    TriangleMesh mesh;
    for (int k = 0; k < 1500; ++k) {
      const Point center(u(rng), u(rng), u(rng));
      const double s = std::pow(10.0, size(rng));
      const Point stretch(k % 7 == 0 ? 8.0 : 1.0, 1.0, 1.0);
      const Index v = Index(mesh.vertices.size());
      for (int c = 0; c < 3; ++c)
        mesh.vertices.push_back(center + s * Point(offset(rng), offset(rng), offset(rng)).cwiseProduct(stretch));
      mesh.triangles.push_back({v, v + 1, v + 2});
    }
    const auto pairs = find_triangle_intersections(mesh.vertices, mesh.triangles);
    const SelfIntersectionCount reference = self_intersections(mesh);
    ASSERT_EQ(reference.not_added, 0u);
    EXPECT_GT(reference.pairs, 200u);
    EXPECT_EQ(proper_pairs(pairs), reference.pairs) << "seed " << seed;
  }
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

// The unrepaired crust of a noisy sphere, fanned and rounded to float as
// written: it crosses itself.
TriangleMesh noisy_crust_as_written(std::size_t samples, unsigned seed) {
  std::vector<Point> pts = sphere().sample(samples, Density::Uniform, seed);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 0.01 * 2 * std::sqrt(3.0));
  for (Point& p : pts) p += Point(g(rng), g(rng), g(rng));
  Options raw;
  raw.noise_auto = false;  // the crossings of the unsmoothed noise are the point
  raw.repair_self_intersections = false;
  TriangleMesh mesh = triangulate(reconstruct(pts, raw).crust);
  for (Point& v : mesh.vertices) v = v.cast<float>().cast<double>();
  return mesh;
}

TEST(TriangleIntersections, NoisyCrustAsWrittenMatchesCgalAndTheFocusIsASubset) {
  // Fans from the first corner can repeat an edge.
  const TriangleMesh mesh = manifold_part(noisy_crust_as_written(8000, 99));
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

// After a local change (corners renumbered, a patch moved, triangles
// taken out and put in, one corner split in two at the same place), the
// pairs found from the earlier ones are the pairs found from scratch.
TEST(TriangleIntersections, UpdatedPairsAreThePairsFoundAfresh) {
  const TriangleMesh before = noisy_crust_as_written(6000, 7);
  std::mt19937 rng(7);
  const double clearance = 2e-3;
  internal::TriangleContacts found;
  found.meeting = find_triangle_intersections(before.vertices, before.triangles, nullptr, clearance, &found.near);
  ASSERT_GT(found.meeting.size(), 0u);
  ASSERT_GT(found.near.size(), 0u);

  TriangleMesh after = before;
  std::vector<Index> order(after.vertices.size());
  std::iota(order.begin(), order.end(), Index(0));
  std::shuffle(order.begin(), order.end(), rng);
  for (std::size_t v = 0; v < order.size(); ++v) after.vertices[order[v]] = before.vertices[v];
  for (auto& t : after.triangles)
    for (Index& c : t) c = order[c];
  const Point centre = after.vertices[after.triangles[0][0]];
  for (Point& v : after.vertices)
    if ((v - centre).norm() < 0.15) v += 0.02 * v.normalized();
  after.triangles.erase(after.triangles.begin() + 100, after.triangles.begin() + 140);
  after.triangles.push_back({after.triangles[500][0], after.triangles[900][1], after.triangles[1300][2]});
  // Split the corner of the first triangle that is also in others: its
  // triangles now meet at a point that is no longer a shared corner.
  const Index split = after.triangles[2000][1];
  after.vertices.push_back(after.vertices[split]);
  after.triangles[2000][1] = Index(after.vertices.size() - 1);
  std::shuffle(after.triangles.begin(), after.triangles.end(), rng);

  internal::TriangleContacts fresh;
  fresh.meeting = find_triangle_intersections(after.vertices, after.triangles, nullptr, clearance, &fresh.near);
  const internal::TriangleContacts updated = internal::updated_triangle_intersections(
      {before.vertices, before.triangles}, found, {after.vertices, after.triangles}, clearance);
  EXPECT_NE(fresh.meeting.size(), found.meeting.size()) << "the change must change the pairs";
  EXPECT_EQ(updated.meeting, fresh.meeting);
  EXPECT_EQ(updated.near, fresh.near);
}

}  // namespace
}  // namespace powercrust::test
