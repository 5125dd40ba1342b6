// SPDX-License-Identifier: GPL-3.0-or-later
// Normals from a range grid: exact on a plane, never mixing surfaces across
// a depth jump, left to PCA where the grid has too few samples.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "powercrust/error.h"
#include "powercrust/scan/range_grid_normals.h"
#include "powercrust/scan/scan_chain.h"
#include "powercrust/scan/scan_surface.h"

namespace powercrust::scan {
namespace {

constexpr double kPixel = 0.001;

// A width x height range image of z = height_of(x, y): pixel (r, c) sees
// (c, r) * kPixel. Pixels where `empty(r, c)` saw nothing.
template <typename Height, typename Empty>
RangeGrid scan_of(int width, int height, Height height_of, Empty empty, std::vector<Point>& points) {
  RangeGrid grid{width, height, {}};
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      if (empty(r, c)) {
        grid.cells.push_back(-1);
        continue;
      }
      const double x = c * kPixel, y = r * kPixel;
      grid.cells.push_back(std::int32_t(points.size()));
      points.emplace_back(x, y, height_of(x, y, c));
    }
  return grid;
}

double sine_to(const Eigen::Vector3d& n, const Eigen::Vector3d& expected) {
  return n.normalized().cross(expected.normalized()).norm();
}

TEST(RangeGridNormals, TiltedPlaneWithHolesIsExact) {
  std::vector<Point> points;
  const RangeGrid grid = scan_of(
      40, 30, [](double x, double y, int) { return 0.3 * x + 0.2 * y; },
      [](int r, int c) { return (r * 7 + c * 3) % 11 == 0; }, points);
  const auto normals = range_grid_normals(points, grid);
  ASSERT_EQ(normals.size(), points.size());
  const Eigen::Vector3d plane(-0.3, -0.2, 1.0);
  for (const Eigen::Vector3d& n : normals) {
    ASSERT_NEAR(n.norm(), 1.0, 1e-9);
    EXPECT_LT(sine_to(n, plane), 1e-6);
  }
}

// The normals face the scanner: up the +z axis for a Stanford range image,
// towards the origin for a camera frame (the plane lifted to z = 1..1.04
// in front of the camera, whose normals then point down towards it).
TEST(RangeGridNormals, NormalsFaceTheScanner) {
  std::vector<Point> points;
  const RangeGrid grid = scan_of(
      40, 30, [](double x, double y, int) { return 0.3 * x + 0.2 * y; },
      [](int, int) { return false; }, points);
  for (const Eigen::Vector3d& n : range_grid_normals(points, grid)) EXPECT_GT(n.z(), 0);
  for (Point& p : points) p.z() += 1;
  for (const Eigen::Vector3d& n : range_grid_normals(points, grid, 2, ScannerAt::Origin))
    EXPECT_LT(n.z(), 0);
}

TEST(RangeGridNormals, DepthJumpKeepsEachSideToItself) {
  // Columns 0-19 on the plane z = 0, columns 20-39 on z = 0.05 + x (50
  // pixels nearer the scanner, tilted 45 degrees): neighbours in the grid,
  // far apart in space.
  std::vector<Point> points;
  const RangeGrid grid = scan_of(
      40, 20, [](double x, double, int c) { return c < 20 ? 0.0 : 0.05 + x; },
      [](int, int) { return false; }, points);
  const auto normals = range_grid_normals(points, grid);
  for (int r = 0; r < 20; ++r) {
    const std::size_t left = std::size_t(grid.cells[std::size_t(r * 40 + 19)]);
    const std::size_t right = std::size_t(grid.cells[std::size_t(r * 40 + 20)]);
    EXPECT_LT(sine_to(normals[left], {0, 0, 1}), 1e-9);
    EXPECT_LT(sine_to(normals[right], {-1, 0, 1}), 1e-9);
  }
}

TEST(RangeGridNormals, LoneSamplesAreLeftToAFitInSpace) {
  // A full plane, plus samples in a sparse corner of the grid whose pixels
  // have no seen neighbours: no grid normal, and ScanSurface fits them.
  std::vector<Point> points;
  RangeGrid grid = scan_of(
      30, 30, [](double x, double, int) { return 0.5 * x; },
      [](int r, int c) { return r >= 20 && c >= 20 && (r % 4 != 0 || c % 4 != 0); }, points);
  const auto normals = range_grid_normals(points, grid);
  std::size_t lone = 0;
  for (const Eigen::Vector3d& n : normals) lone += n.isZero() ? 1 : 0;
  EXPECT_EQ(lone, 4u);  // rows and columns 24 and 28 (20 borders the full plane)
  const ScanSurface surface(points, 16, normals);
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_LT(sine_to(surface.normal(i), {-0.5, 0, 1}), 1e-4) << i;
}

TEST(RangeGridNormals, GridThatDoesNotFitThePointsIsAnError) {
  std::vector<Point> points(4, Point::Zero());
  EXPECT_THROW(range_grid_normals(points, {2, 3, {0, 1, 2, 3}}), powercrust::Error);
  EXPECT_THROW(range_grid_normals(points, {2, 2, {0, 1, 2, 4}}), powercrust::Error);
  EXPECT_THROW(ScanSurface(points, 16, std::vector<Eigen::Vector3d>(3)), powercrust::Error);
}

TEST(RangeGridNormals, AnOrganisedPclCloudIsARangeImage) {
  // 20 x 10 pixels of z = 0.4 y, every seventh pixel unseen (NaN).
  pcl::PointCloud<pcl::PointXYZ> cloud(20, 10);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 20; ++c) {
      const float nan = std::numeric_limits<float>::quiet_NaN();
      const bool seen = (r * 20 + c) % 7 != 0;
      cloud.at(c, r) = seen ? pcl::PointXYZ(float(c * kPixel), float(r * kPixel),
                                            float(0.4 * r * kPixel))
                            : pcl::PointXYZ(nan, nan, nan);
    }
  const ScanPoints organised = scan_points_of(cloud);
  ASSERT_EQ(organised.points.size(), 200u - 29u);  // 29 multiples of 7 below 200
  ASSERT_EQ(organised.normals.size(), organised.points.size());
  for (const Eigen::Vector3d& n : organised.normals) EXPECT_LT(sine_to(n, {0, -0.4, 1}), 1e-5);

  cloud.width = 200;  // the same points as one row: no grid, no normals
  cloud.height = 1;
  const ScanPoints flat = scan_points_of(cloud);
  EXPECT_EQ(flat.points.size(), organised.points.size());
  EXPECT_TRUE(flat.normals.empty());
}

}  // namespace
}  // namespace powercrust::scan
