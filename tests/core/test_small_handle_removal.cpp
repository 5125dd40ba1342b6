// SPDX-License-Identifier: GPL-3.0-or-later
// Options::handle_factor: handles thinner than that many sample spacings
// go (one-ball ones by one relabeling, longer ones by the radius-ordered
// growth); handles of the shape itself must stay.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "self_intersections.h"
#include "shapes.h"
#include "sharp_shapes.h"

namespace powercrust::test {
namespace {

Options with_handle_factor(double factor) {
  Options o;
  o.handle_factor = factor;
  return o;
}

SurfaceTopology topology(const Result& r) {
  return check_surface(r.crust.faces, r.crust.vertices.size());
}

// The torus's own handle is a tube of balls about 5.5 spacings across (4k
// samples): below that size it stays, and nothing is relabeled; above it,
// the thin-handle pass cuts it like any other handle, and the solid stays
// closed and oriented.
TEST(SmallHandles, TheTorusKeepsItsHandleBelowItsThickness) {
  const auto samples = torus().sample(4000, Density::Uniform, 5);
  const Result plain = reconstruct(samples, with_handle_factor(2));  // the default
  const Result r = reconstruct(samples, with_handle_factor(3));
  for (const Result* run : {&plain, &r}) {
    EXPECT_EQ(run->stats.tunnels_filled + run->stats.bridges_cut, 0u);
    EXPECT_TRUE(topology(*run).closed_oriented_manifold());
    EXPECT_EQ(topology(*run).genus(), 1);
  }
  EXPECT_EQ(r.crust.faces.size(), plain.crust.faces.size());
}

TEST(SmallHandles, TheTorusLosesItsHandleAboveItsThickness) {
  const auto samples = torus().sample(4000, Density::Uniform, 5);
  const Result r = reconstruct(samples, with_handle_factor(1e9));
  EXPECT_GT(r.stats.tunnels_filled + r.stats.bridges_cut, 0u);
  EXPECT_TRUE(topology(r).closed_oriented_manifold());
  EXPECT_EQ(topology(r).genus(), 0);
  EXPECT_EQ(topology(r).components, 1u);
}

// Two plates whose balls are all about the size limit (0.02 across, 2
// spacings at 25k samples): growing them largest ball first, small cells
// close rings around smaller ones in turn, and kept out one by one they
// tore holes in the plates and filled the gap between them (genus 4 and
// one piece, three seeds). Let back in as clusters, the plates stay two
// pieces of genus 0; and their flat faces, fanned and rounded, fold over
// no neighbour (they did at 4 slivers).
TEST(SmallHandles, PlatesOfBallsAtTheSizeLimitStayTwoPiecesOfGenusZero) {
  for (unsigned seed : {1u, 2u}) {
    const Result r = reconstruct(sampled_plates(0.35, 25000, seed).samples, Options{});
    const SurfaceTopology t = topology(r);
    EXPECT_TRUE(t.closed_oriented_manifold()) << "seed " << seed;
    EXPECT_EQ(t.components, 2u) << "seed " << seed;
    EXPECT_EQ(t.genus(), 0) << "seed " << seed;
    EXPECT_EQ(self_intersections(r.crust).pairs, 0u) << "seed " << seed;
  }
}

// A ball with a ring through it: the ring's outer arc is a handle about a
// hundred sample spacings long. A ring tube 6 spacings thick is a handle of
// the shape; one 1.2 spacings thick is what a scan makes of two surfaces
// almost touching, and goes.
std::vector<Point> ball_with_ring(double tube, std::size_t n, unsigned seed) {
  const Point centre(1.0, 0.0, 0.0);
  const double ring = 0.6;
  auto to_ring = [&](const Point& p) {
    const Point q = p - centre;
    const double rho = std::hypot(q.x(), q.y());
    return std::hypot(rho - ring, q.z());
  };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double pi = 3.14159265358979323846;
  const double ring_area = 4 * pi * pi * ring * tube;
  const double ball_area = 4 * pi;
  std::vector<Point> points;
  while (points.size() < n) {
    if (u(rng) * (ring_area + ball_area) < ball_area) {
      const double z = 2 * u(rng) - 1, phi = 2 * pi * u(rng), s = std::sqrt(1 - z * z);
      const Point p(s * std::cos(phi), s * std::sin(phi), z);
      if (to_ring(p) > tube) points.push_back(p);
    } else {
      const double a = 2 * pi * u(rng), b = 2 * pi * u(rng);
      if (u(rng) * (ring + tube) > ring + tube * std::cos(b)) continue;  // area-uniform
      const double rho = ring + tube * std::cos(b);
      const Point p = centre + Point(rho * std::cos(a), rho * std::sin(a), tube * std::sin(b));
      if (p.norm() > 1.0) points.push_back(p);
    }
  }
  return points;
}

TEST(ThinHandles, AThickRingStays) {
  const Result r = reconstruct(ball_with_ring(0.15, 20000, 11));  // 6 spacings
  EXPECT_TRUE(topology(r).closed_oriented_manifold());
  EXPECT_EQ(topology(r).genus(), 1);
  EXPECT_EQ(topology(r).components, 1u);
}

TEST(ThinHandles, AThinRingGoes) {
  const auto samples = ball_with_ring(0.03, 20000, 12);  // 1.2 spacings
  const Result paper = reconstruct(samples, with_handle_factor(0));
  EXPECT_GT(topology(paper).genus(), 0) << "the handle the test is about";
  const Result r = reconstruct(samples);
  EXPECT_TRUE(topology(r).closed_oriented_manifold());
  EXPECT_EQ(topology(r).genus(), 0);
  EXPECT_EQ(topology(r).components, 1u);
  EXPECT_GT(r.stats.bridges_cut + r.stats.tunnels_filled, 0u);
}

// A sphere has no handle: nothing may be relabeled, whatever the size.
TEST(SmallHandles, ASphereIsLeftAlone) {
  const auto samples = sphere().sample(3000, Density::NonUniform, 3);
  const Result plain = reconstruct(samples);
  const Result r = reconstruct(samples, with_handle_factor(1e9));
  EXPECT_EQ(r.stats.tunnels_filled + r.stats.bridges_cut, 0u);
  EXPECT_EQ(r.crust.faces.size(), plain.crust.faces.size());
  EXPECT_EQ(topology(r).genus(), 0);
}

}  // namespace
}  // namespace powercrust::test
