// SPDX-License-Identifier: GPL-3.0-or-later
// Stray pieces: a floater far smaller than the object is removed, an empty
// void inside it is filled, each by relabeling whole pieces, so the crust
// stays closed and oriented; both can be kept.
#include <gtest/gtest.h>

#include <cmath>

#include "powercrust/error.h"
#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Point> scaled_sphere(std::size_t n, double radius, const Point& centre,
                                 unsigned seed) {
  auto points = sphere().sample(n, Density::Uniform, seed);
  for (Point& p : points) p = centre + radius * p;
  return points;
}

SurfaceTopology topology(const Result& r) {
  return check_surface(r.crust.faces, r.crust.vertices.size());
}

std::size_t repairs_of(const Result& r, Repair::Kind kind) {
  std::size_t n = 0;
  for (const Repair& repair : r.repairs) n += repair.kind == kind;
  return n;
}

// Samples of a unit sphere at the origin and of a second sphere.
std::vector<Point> unit_sphere_and(std::size_t n, double radius, const Point& centre,
                                   unsigned seed) {
  auto points = scaled_sphere(8000, 1.0, Point::Zero(), seed);
  const auto second = scaled_sphere(n, radius, centre, seed + 1);
  points.insert(points.end(), second.begin(), second.end());
  return points;
}

// A unit sphere and a floater of radius 0.05 (volume ratio 1.25e-4).
std::vector<Point> sphere_with_floater() {
  return unit_sphere_and(300, 0.05, Point(1.6, 0.3, 0.2), 3);
}

TEST(StrayPieces, AFloaterIsRemoved) {
  const Result r = reconstruct(sphere_with_floater());
  const SurfaceTopology t = topology(r);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.genus(), 0);
  EXPECT_EQ(r.stats.components_removed, 1u);
  EXPECT_GT(repairs_of(r, Repair::Kind::ComponentRemoved), 0u);
  for (const Point& v : r.crust.vertices) EXPECT_LT(v.norm(), 1.05) << "no crust at the floater";
}

TEST(StrayPieces, AFloaterIsKeptOnRequest) {
  Options o;
  o.min_component_volume = 0;
  const Result r = reconstruct(sphere_with_floater(), o);
  EXPECT_EQ(topology(r).components, 2u);
  EXPECT_EQ(r.stats.components_removed, 0u);
}

TEST(StrayPieces, AnObjectAboveTheFractionStays) {
  Options o;
  o.min_component_volume = 1e-4;  // below the floater's 1.25e-4
  const Result r = reconstruct(sphere_with_floater(), o);
  EXPECT_EQ(topology(r).components, 2u);
}

// A hollow ball: samples on the unit sphere and on a sphere of radius 0.3
// inside it. The shell between them is the solid, the inner ball a void.
std::vector<Point> hollow_ball() { return unit_sphere_and(2000, 0.3, Point::Zero(), 5); }

TEST(StrayPieces, AVoidIsFilled) {
  const Result r = reconstruct(hollow_ball());
  const SurfaceTopology t = topology(r);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(r.stats.voids_filled, 1u);
  EXPECT_GT(repairs_of(r, Repair::Kind::VoidFilled), 0u);
  EXPECT_NEAR(enclosed_volume(r.crust), 4.0 / 3.0 * kPi, 0.03 * 4.0 / 3.0 * kPi);
}

TEST(StrayPieces, AVoidIsKeptOnRequest) {
  Options o;
  o.keep_voids = true;
  const Result r = reconstruct(hollow_ball(), o);
  const SurfaceTopology t = topology(r);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.components, 2u) << "the outer sphere and the void's inward-facing sphere";
  EXPECT_EQ(r.stats.voids_filled, 0u);
  const double shell = 4.0 / 3.0 * kPi * (1.0 - 0.027);
  EXPECT_NEAR(enclosed_volume(r.crust), shell, 0.03 * shell);
}

TEST(StrayPieces, BadFractionIsAnError) {
  Options o;
  o.min_component_volume = 1.0;
  EXPECT_THROW(reconstruct(sphere_with_floater(), o), Error);
}

}  // namespace
}  // namespace powercrust::test
