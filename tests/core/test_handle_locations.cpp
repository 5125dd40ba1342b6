// SPDX-License-Identifier: GPL-3.0-or-later
// Options::locate_handles: every loop the labeled solid keeps, at the ball
// where it is thinnest. On a torus (R = 1, r = 0.3 about the z axis) the
// bridge is the tube, thinnest everywhere along its core circle with balls
// of radius r; the tunnel goes through the hole, spanned by the balls on the
// z axis, the ball at height z of radius sqrt(R^2 + z^2) - r: thinnest at
// the centre (R - r), or at the pole on the axis nearest to it.
#include <gtest/gtest.h>

#include <cmath>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"

namespace powercrust::test {
namespace {

Options locating() {
  Options o;
  o.locate_handles = true;
  return o;
}

std::vector<HandleSite> of_kind(const Result& r, HandleSite::Kind kind) {
  std::vector<HandleSite> sites;
  for (const HandleSite& s : r.handles)
    if (s.kind == kind) sites.push_back(s);
  return sites;
}

unsigned loops(const std::vector<HandleSite>& sites) {
  unsigned n = 0;
  for (const HandleSite& s : sites) n += s.loops;
  return n;
}

// Distance from p to the torus's core circle, centred at `centre`.
double to_core(const Point& p, const Point& centre) {
  const Point q = p - centre;
  return std::hypot(std::hypot(q.x(), q.y()) - 1.0, q.z());
}

void expect_torus_sites(const std::vector<HandleSite>& bridges,
                        const std::vector<HandleSite>& tunnels, const Point& centre) {
  ASSERT_EQ(bridges.size(), 1u);
  ASSERT_EQ(tunnels.size(), 1u);
  EXPECT_LT(to_core(bridges[0].center, centre), 0.05);
  EXPECT_NEAR(bridges[0].radius, 0.3, 0.03);
  const Point t = tunnels[0].center - centre;
  EXPECT_LT(std::hypot(t.x(), t.y()), 0.05);
  EXPECT_LT(std::abs(t.z()), 0.4);
  EXPECT_NEAR(tunnels[0].radius, std::sqrt(1 + t.z() * t.z()) - 0.3, 0.03);
  for (const HandleSite* s : {&bridges[0], &tunnels[0]}) {
    EXPECT_EQ(s->loops, 1u);
    EXPECT_GT(s->size, 1.0);  // many spacings: the shape's own handle
  }
}

TEST(HandleLocations, TheTorusHandleIsItsTubeAndItsTunnelTheHole) {
  for (unsigned seed : {3u, 17u}) {
    const Result r = reconstruct(torus().sample(6000, Density::Uniform, seed), locating());
    ASSERT_EQ(check_surface(r.crust.faces, r.crust.vertices.size()).genus(), 1);
    const auto bridges = of_kind(r, HandleSite::Kind::Bridge);
    const auto tunnels = of_kind(r, HandleSite::Kind::Tunnel);
    expect_torus_sites(bridges, tunnels, Point::Zero());
    // Sites name poles: the same ball, as the result holds it.
    const Pole& p = r.poles.at(bridges[0].pole);
    EXPECT_EQ(p.center, bridges[0].center);
    EXPECT_EQ(p.label, PoleLabel::Inner);
    EXPECT_EQ(r.poles.at(tunnels[0].pole).label, PoleLabel::Outer);
  }
}

// Two tori apart: two bridges, one in each tube, and two tunnels, one
// through each hole (the outside of two solid tori has two loops).
TEST(HandleLocations, TwoToriHaveALoopOfEachKindEach) {
  const Point shift(3.0, 0.5, 0.0);
  std::vector<Point> samples = torus().sample(5000, Density::Uniform, 8);
  for (const Point& p : torus().sample(5000, Density::NonUniform, 9)) samples.push_back(p + shift);
  const Result r = reconstruct(samples, locating());
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  ASSERT_EQ(t.components, 2u);
  auto bridges = of_kind(r, HandleSite::Kind::Bridge);
  auto tunnels = of_kind(r, HandleSite::Kind::Tunnel);
  ASSERT_EQ(loops(bridges), 2u);
  ASSERT_EQ(loops(tunnels), 2u);
  for (auto* sites : {&bridges, &tunnels}) {
    ASSERT_EQ(sites->size(), 2u);
    // The first torus's site first.
    if ((*sites)[0].center.x() > (*sites)[1].center.x()) std::swap((*sites)[0], (*sites)[1]);
  }
  expect_torus_sites({bridges[0]}, {tunnels[0]}, Point::Zero());
  expect_torus_sites({bridges[1]}, {tunnels[1]}, shift);
}

TEST(HandleLocations, ASphereHasNoneAndTheOptionOffLocatesNothing) {
  const auto samples = sphere().sample(4000, Density::NonUniform, 4);
  EXPECT_TRUE(reconstruct(samples, locating()).handles.empty());
  const auto torus_samples = torus().sample(4000, Density::Uniform, 4);
  EXPECT_TRUE(reconstruct(torus_samples, Options{}).handles.empty());
}

// Locating reads the labels and changes nothing of the output.
TEST(HandleLocations, LocatingChangesNoOutput) {
  const auto samples = torus().sample(4000, Density::NonUniform, 6);
  const Result with = reconstruct(samples, locating());
  const Result without = reconstruct(samples, Options{});
  EXPECT_EQ(with.crust.vertices, without.crust.vertices);
  EXPECT_EQ(with.crust.faces.offsets, without.crust.faces.offsets);
  EXPECT_EQ(with.crust.faces.indices, without.crust.faces.indices);
  EXPECT_FALSE(with.handles.empty());
}

}  // namespace
}  // namespace powercrust::test
