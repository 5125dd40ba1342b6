// SPDX-License-Identifier: GPL-3.0-or-later
// Options::normal_use: oriented normals given with the points vote in the
// settling, after a check against the labeling of Fig. 8.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "powercrust/error.h"
#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "self_intersections.h"
#include "shapes.h"

namespace powercrust::test {
namespace {

SurfaceTopology topology(const Result& r) {
  return check_surface(r.crust.faces, r.crust.vertices.size());
}

bool same_crust(const Result& a, const Result& b) {
  return a.crust.vertices == b.crust.vertices && a.crust.faces.offsets == b.crust.faces.offsets &&
         a.crust.faces.indices == b.crust.faces.indices;
}

// The unit sphere's outward normals.
std::vector<Point> sphere_normals(const std::vector<Point>& points) {
  std::vector<Point> normals;
  for (const Point& p : points) normals.push_back(p.normalized());
  return normals;
}

TEST(NormalEvidence, OutwardNormalsAgreeAndAreUsed) {
  const std::vector<Point> points = sphere().sample(4000, Density::Uniform, 31);
  const Result r = reconstruct_with_normals(points, sphere_normals(points));
  EXPECT_EQ(r.normals.samples, points.size());
  EXPECT_GT(r.normals.agreement, 0.95);
  EXPECT_TRUE(r.normals.used);
  EXPECT_FALSE(r.normals.flipped);
  const SurfaceTopology t = topology(r);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.genus(), 0);
  EXPECT_EQ(t.components, 1u);
}

// Normals pointing into the solid are turned round: the same crust.
TEST(NormalEvidence, InwardNormalsAreUsedFlipped) {
  const std::vector<Point> points = torus().sample(6000, Density::Uniform, 32);
  std::vector<Point> outward;
  for (const Point& p : points) {  // away from the tube's core circle
    const Point core = Point(p.x(), p.y(), 0).normalized();
    outward.push_back((p - core).normalized());
  }
  std::vector<Point> inward = outward;
  for (Point& n : inward) n = -n;
  const Result out = reconstruct_with_normals(points, outward);
  const Result in = reconstruct_with_normals(points, inward);
  EXPECT_TRUE(out.normals.used && !out.normals.flipped);
  EXPECT_TRUE(in.normals.used && in.normals.flipped);
  EXPECT_LT(in.normals.agreement, 0.05);
  EXPECT_TRUE(same_crust(out, in));
  EXPECT_EQ(topology(in).genus(), 1);
  EXPECT_TRUE(topology(in).closed_oriented_manifold());
}

// Normals of random sign agree half the time: ignored, the crust is the
// one without normals; --normals off ignores good ones the same way.
TEST(NormalEvidence, UnorientedNormalsAreIgnored) {
  const std::vector<Point> points = sphere().sample(4000, Density::Uniform, 33);
  std::vector<Point> normals = sphere_normals(points);
  std::mt19937 random(5);
  for (Point& n : normals)
    if (random() & 1) n = -n;
  const Result without = reconstruct(points, Options{});
  const Result unoriented = reconstruct_with_normals(points, normals);
  EXPECT_FALSE(unoriented.normals.used);
  EXPECT_NEAR(unoriented.normals.agreement, 0.5, 0.05);
  EXPECT_TRUE(same_crust(unoriented, without));
  Options off;
  off.normal_use = Options::NormalUse::Off;
  const Result ignored = reconstruct_with_normals(points, sphere_normals(points), off);
  EXPECT_FALSE(ignored.normals.used);
  EXPECT_TRUE(same_crust(ignored, without));
}

TEST(NormalEvidence, ZeroAndNonFiniteNormalsAreUnknownAndCountsMustMatch) {
  const std::vector<Point> points = sphere().sample(4000, Density::Uniform, 34);
  std::vector<Point> normals = sphere_normals(points);
  for (std::size_t i = 0; i < normals.size(); i += 3) normals[i] = Point::Zero();
  normals[1] = Point(std::nan(""), 0, 0);
  const Result r = reconstruct_with_normals(points, normals);
  EXPECT_EQ(r.normals.samples, points.size() - (points.size() + 2) / 3 - 1);
  EXPECT_TRUE(r.normals.used);
  normals.pop_back();
  EXPECT_THROW(reconstruct_with_normals(points, normals), Error);
}

// A ball of radius 0.5 resting `gap` above the box [-1, 1]^2 x [-1, 0],
// samples with their outward normals, Gaussian noise of `sigma`.
struct Cloud {
  std::vector<Point> points, normals;
};
Cloud ball_above_box(std::size_t n, double gap, double sigma, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);
  const double ball_area = M_PI, box_area = 16;  // 4 pi r^2; 2 x 4 + 4 x 2
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    Point p, normal;
    if (unit(random) * (ball_area + box_area) < ball_area) {
      normal = Point(gauss(random), gauss(random), gauss(random)).normalized();
      p = 0.5 * normal + Point(0, 0, 0.5 + gap);
    } else {
      const double pick = unit(random) * box_area;  // top/bottom 4 each, sides 2 each
      const int face = pick < 8 ? int(pick / 4) : 2 + int((pick - 8) / 2);
      p = Point(2 * unit(random) - 1, 2 * unit(random) - 1, -unit(random));
      const int axis = face < 2 ? 2 : (face - 2) / 2, side = face < 2 ? face : (face - 2) % 2;
      normal = Point::Zero();
      normal[axis] = side ? 1 : -1;
      p[axis] = axis == 2 ? (side ? 0 : -1) : (side ? 1 : -1);
    }
    c.points.push_back(p + sigma * Point(gauss(random), gauss(random), gauss(random)));
    c.normals.push_back(normal);
  }
  return c;
}

// Across a noisy gap of 1.5 spacings, Fig. 8 and the settling join the ball
// to the box through balls in the gap; the normals of the samples on those
// balls put them outside. Measured: apart on 5 of seeds 1-6 with the
// normals, 2 without; on seeds 7-12, 6 and 2.
TEST(NormalEvidence, ABallAboveABoxAcrossANoisyGapStaysApart) {
  const std::size_t n = 20000;
  const double spacing = std::sqrt((M_PI + 16) / double(n));
  int apart_with = 0, apart_without = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Cloud c = ball_above_box(n, 1.5 * spacing, 0.26 * spacing, seed);
    const Result with = reconstruct_with_normals(c.points, c.normals);
    const Result without = reconstruct(c.points, Options{});
    ASSERT_TRUE(with.normals.used) << "seed " << seed;
    const SurfaceTopology t = topology(with);
    EXPECT_TRUE(t.closed_oriented_manifold()) << "seed " << seed;
    EXPECT_EQ(t.genus(), 0) << "seed " << seed;
    EXPECT_EQ(self_intersections(with.crust).pairs, 0u) << "seed " << seed;
    apart_with += t.components == 2;
    apart_without += topology(without).components == 2;
  }
  EXPECT_GE(apart_with, 4);
  EXPECT_GT(apart_with, apart_without);
}

}  // namespace
}  // namespace powercrust::test
