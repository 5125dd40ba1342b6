// SPDX-License-Identifier: GPL-3.0-or-later
// Options::pole_thinning: poles that a larger pole stands in for are dropped
// before the power diagram. On a tube this is what keeps the crust linear in
// the samples; everywhere it must keep the solid, its genus and its accuracy.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "powercrust/error.h"
#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::test {
namespace {

Options without_thinning() {
  Options o;
  o.pole_thinning = 0;
  return o;
}

std::size_t count_inner(const Result& r) {
  std::size_t n = 0;
  for (const Pole& p : r.poles) n += p.label == PoleLabel::Inner;
  return n;
}

TEST(PoleThinning, KeepsATorusLinearClosedAndAccurate) {
  const Shape shape = torus();
  const auto samples = shape.sample(20000, Density::Uniform, 11);
  const Result r = reconstruct(samples);
  const double diag = bbox_diagonal(shape.reference().vertices);

  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.genus(), 1);
  EXPECT_LE(r.crust.faces.size(), 10 * samples.size()) << "crust faces per sample";
  const MeshDistance to_crust(triangulate(r.crust));
  EXPECT_LT(distances(samples, to_crust).max, 0.005 * diag) << "the crust passes by every sample";
  EXPECT_LT(hausdorff(r.crust, shape.reference(), 100000), 0.01 * diag);
}

TEST(PoleThinning, RemovesTheNearlyEqualBallsOfATube) {
  const auto samples = torus().sample(4000, Density::Uniform, 5);
  const Result all = reconstruct(samples, without_thinning());
  const Result thin = reconstruct(samples);
  std::printf("  torus 4k: inner poles %zu -> %zu, crust faces %zu -> %zu\n", count_inner(all),
              count_inner(thin), all.crust.faces.size(), thin.crust.faces.size());
  EXPECT_EQ(all.stats.poles_thinned, 0u);
  EXPECT_EQ(thin.stats.poles + thin.stats.poles_thinned, all.stats.poles);
  EXPECT_LT(10 * count_inner(thin), count_inner(all));
  EXPECT_LT(4 * thin.crust.faces.size(), all.crust.faces.size());
  EXPECT_EQ(check_surface(thin.crust.faces, thin.crust.vertices.size()).genus(), 1);
}

// A sample's two poles lie on opposite sides of a smooth surface; thinning
// hands samples to other poles, and must never hand both to one side.
TEST(PoleThinning, EverySampleKeepsAnInnerAndAnOuterPole) {
  const auto samples = ellipsoid().sample(6000, Density::NonUniform, 2);
  const Result r = reconstruct(samples);
  ASSERT_GT(r.stats.poles_thinned, 0u);
  std::vector<int> inner(r.samples.size(), 0), outer(r.samples.size(), 0);
  for (std::size_t p = 0; p < r.poles.size(); ++p)
    for (Index k = r.pole_sample_offsets[p]; k < r.pole_sample_offsets[p + 1]; ++k) {
      inner[r.pole_samples[k]] += r.poles[p].label == PoleLabel::Inner;
      outer[r.pole_samples[k]] += r.poles[p].label == PoleLabel::Outer;
    }
  for (std::size_t s = 0; s < r.samples.size(); ++s) {
    ASSERT_EQ(inner[s], 1) << "sample " << s;
    ASSERT_EQ(outer[s], 1) << "sample " << s;
  }
}

// A cube of side 2 with a cylinder (radius 0.5, height 1) standing on it:
// convex and concave sharp edges, uniform samples by area.
std::vector<Point> cylinder_on_cube(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double cube_area = 24 - M_PI * 0.25, side_area = M_PI, disc_area = M_PI * 0.25;
  const double total = cube_area + side_area + disc_area;
  std::vector<Point> pts;
  while (pts.size() < n) {
    const double pick = (u(rng) + 1) / 2 * total, a = M_PI * u(rng);
    if (pick < cube_area) {
      const int face = static_cast<int>((u(rng) + 1) * 3) % 6;
      Point p(u(rng), u(rng), u(rng));
      p[face / 2] = face % 2 ? 1.0 : -1.0;
      if (face == 5 && std::hypot(p.x(), p.y()) < 0.5) continue;  // under the cylinder
      pts.push_back(p);
    } else if (pick < cube_area + side_area) {
      pts.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a), 1.5 + 0.5 * u(rng));
    } else {
      const double r = 0.5 * std::sqrt((u(rng) + 1) / 2);
      pts.emplace_back(r * std::cos(a), r * std::sin(a), 2.0);
    }
  }
  return pts;
}

// Hull poles (touching a box corner) are huge; letting one stand in for
// another with a slack of 0.2 of its radius gave this sample a handle.
TEST(PoleThinning, SharpEdgedSolidKeepsGenusZero) {
  const Result r = reconstruct(cylinder_on_cube(100000, 4));
  const SurfaceTopology t = check_surface(r.crust.faces, r.crust.vertices.size());
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.genus(), 0);
  EXPECT_EQ(t.components, 1u);
  EXPECT_LE(r.crust.faces.size(), 10 * r.samples.size());
}

TEST(PoleThinning, FactorOutOfRangeIsAnError) {
  const auto samples = torus().sample(500, Density::Uniform, 1);
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    Options o;
    o.pole_thinning = bad;
    EXPECT_THROW(reconstruct(samples, o), Error) << bad;
  }
}

}  // namespace
}  // namespace powercrust::test
