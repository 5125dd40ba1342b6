// SPDX-License-Identifier: GPL-3.0-or-later
// Inputs that break sampling assumptions or general position: each must give
// a clear powercrust::Error or a valid closed solid, never a crash or hang.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "powercrust/error.h"
#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

// Either an Error with a message, or a closed oriented manifold crust.
void expect_error_or_solid(const std::vector<Point>& points, const Options& options = {}) {
  try {
    const Result r = reconstruct(points, options);
    const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
    EXPECT_TRUE(t.closed_oriented_manifold())
        << "boundary " << t.boundary_edges << " nm-edges " << t.non_manifold_edges
        << " nm-vertices " << t.non_manifold_vertices << " misoriented " << t.misoriented_edges;
  } catch (const Error& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
  }
}

void expect_error(const std::vector<Point>& points, const std::string& fragment) {
  try {
    reconstruct(points);
    FAIL() << "expected an error mentioning '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(DegenerateInput, TooFewPoints) {
  expect_error({}, "at least 4");
  expect_error({Point(0, 0, 0)}, "at least 4");
  expect_error({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}, "at least 4");
}

TEST(DegenerateInput, FourPointsOfATetrahedron) {
  expect_error_or_solid({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)});
}

TEST(DegenerateInput, CoplanarAndCollinear) {
  std::vector<Point> plane, line;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) plane.emplace_back(i * 0.1, j * 0.13 + 0.01 * i, 0.0);
  for (int i = 0; i < 50; ++i) line.emplace_back(i, 2.0 * i, -3.0 * i);
  expect_error(plane, "one plane");
  expect_error(line, "one plane");
}

TEST(DegenerateInput, NaNAndInfinity) {
  auto pts = sphere().sample(100, Density::Uniform, 1);
  pts[17].y() = std::numeric_limits<double>::quiet_NaN();
  expect_error(pts, "point 17");
  pts[17].y() = std::numeric_limits<double>::infinity();
  expect_error(pts, "point 17");
}

TEST(DegenerateInput, EveryPointDuplicatedIsMerged) {
  const auto once = sphere().sample(2000, Density::Uniform, 2);
  std::vector<Point> thrice;
  for (int k = 0; k < 3; ++k) thrice.insert(thrice.end(), once.begin(), once.end());
  const Result r = reconstruct(thrice);
  EXPECT_EQ(r.stats.duplicates_merged, 2 * once.size());
  EXPECT_EQ(r.samples.size(), once.size());
  EXPECT_TRUE(check_surface(r.crust.faces, r.crust.vertices.size()).closed_oriented_manifold());
  EXPECT_EQ(r.input_to_sample[once.size() + 5], r.input_to_sample[5]);
}

TEST(DegenerateInput, CubicLatticeIsCosphericalEverywhere) {
  std::vector<Point> lattice;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) lattice.emplace_back(i, j, k);
  expect_error_or_solid(lattice);
}

TEST(DegenerateInput, CubeSurfaceLattice) {
  std::vector<Point> pts;
  const int n = 12;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k)
        if (i == 0 || j == 0 || k == 0 || i == n || j == n || k == n) pts.emplace_back(i, j, k);
  expect_error_or_solid(pts);
}

TEST(DegenerateInput, LatitudeLongitudeSphereGrid) {
  std::vector<Point> pts;
  const double pi = 3.14159265358979323846;
  for (int i = 1; i < 40; ++i)
    for (int j = 0; j < 80; ++j) {
      const double th = pi * i / 40, ph = 2 * pi * j / 80;
      pts.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  pts.emplace_back(0, 0, 1);
  pts.emplace_back(0, 0, -1);
  expect_error_or_solid(pts);
  const Result r = reconstruct(pts);
  EXPECT_EQ(check_surface(r.crust.faces, r.crust.vertices.size()).genus(), 0);
}

TEST(DegenerateInput, TwoFarApartClusters) {
  auto a = sphere().sample(1500, Density::Uniform, 3);
  for (Point p : sphere().sample(1500, Density::Uniform, 4)) a.push_back(p + Point(1000, 0, 0));
  const Result r = reconstruct(a);
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.components, 2u);
}

TEST(DegenerateInput, FarFromTheOriginAndTinyOrHugeScale) {
  const auto base = ellipsoid().sample(3000, Density::Uniform, 5);
  for (double scale : {1e-6, 1e6})
    for (double offset : {0.0, 1e7}) {
      std::vector<Point> pts;
      for (const Point& p : base) pts.push_back(p * scale + Point::Constant(offset));
      const Result r = reconstruct(pts);
      const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
      EXPECT_TRUE(t.closed_oriented_manifold())
          << "scale " << scale << " offset " << offset << ": boundary " << t.boundary_edges
          << " nm-edges " << t.non_manifold_edges << " nm-vertices " << t.non_manifold_vertices
          << " misoriented " << t.misoriented_edges << " degenerate " << t.degenerate_faces;
    }
}

// A pancake (1 : 1 : 1e-4) and a needle (1e-4 : 1e-4 : 1): far thinner than
// the sample spacing, so no reconstruction can be right; it must still be an
// error or a closed solid facing outward.
TEST(DegenerateInput, AnisotropicBoxes) {
  const auto base = ellipsoid().sample(3000, Density::Uniform, 8);
  for (const Point& scale : {Point(1, 1, 1e-4), Point(1e-4, 1e-4, 1)}) {
    std::vector<Point> pts;
    for (const Point& p : base) pts.push_back(p.cwiseProduct(scale));
    try {
      const Result r = reconstruct(pts);
      const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
      EXPECT_TRUE(t.closed_oriented_manifold()) << "scale " << scale.transpose();
      EXPECT_GT(enclosed_volume(r.crust), 0) << "scale " << scale.transpose();
    } catch (const Error& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
}

// Smoothing fits jets to neighbourhoods that may be flat, collinear or all
// one point; outlier removal may leave too few points.
TEST(DegenerateInput, NoiseHandlingOnDegenerateClouds) {
  Options noisy;
  enable_noise_handling(noisy);
  std::vector<Point> lattice, cube_surface, tetrahedron = {Point(0, 0, 0), Point(1, 0, 0),
                                                           Point(0, 1, 0), Point(0, 0, 1)};
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) {
        lattice.emplace_back(i, j, k);
        if (i % 7 == 0 || j % 7 == 0 || k % 7 == 0) cube_surface.emplace_back(i, j, k);
      }
  expect_error_or_solid(lattice, noisy);
  expect_error_or_solid(cube_surface, noisy);
  expect_error_or_solid(tetrahedron, noisy);
  auto two_clusters = sphere().sample(60, Density::Uniform, 2);
  for (int i = 0; i < 30; ++i) two_clusters.push_back(two_clusters[i] * 1e-9);
  expect_error_or_solid(two_clusters, noisy);
  std::vector<Point> plane;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) plane.emplace_back(i * 0.1, j * 0.1, 0.0);
  try {
    reconstruct(plane, noisy);
    FAIL() << "a plane bounds no solid";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("one plane"), std::string::npos) << e.what();
  }
}

TEST(DegenerateInput, BadOptions) {
  const auto pts = sphere().sample(100, Density::Uniform, 1);
  Options o;
  o.deep_intersection_cos = 1.5;
  EXPECT_THROW(reconstruct(pts, o), Error);
  o = Options{};
  o.box_scale = 0.5;
  EXPECT_THROW(reconstruct(pts, o), Error);
  o = Options{};
  o.smoothing_neighbors = 3;
  EXPECT_THROW(reconstruct(pts, o), Error);
  o = Options{};
  o.outlier_factor = -1;
  EXPECT_THROW(reconstruct(pts, o), Error);
}

}  // namespace
}  // namespace powercrust::test
