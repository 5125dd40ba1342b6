// SPDX-License-Identifier: GPL-3.0-or-later
// Poles approximate the medial axis (§3.2): the centre of a sphere, the
// core circle of a torus. Every sample has one inner and one outer pole.
#include <gtest/gtest.h>

#include <cmath>

#include "powercrust/reconstruct.h"
#include "shapes.h"

namespace powercrust::test {
namespace {

double mean_inner(const Result& r, double (*distance_to_axis)(const Point&)) {
  double sum = 0;
  std::size_t n = 0;
  for (const Pole& p : r.poles)
    if (p.label == PoleLabel::Inner) sum += distance_to_axis(p.center), ++n;
  return n ? sum / double(n) : INFINITY;
}

TEST(Poles, InnerPolesOfSphereAreNearItsCentre) {
  const Result r = reconstruct(sphere().sample(5000, Density::Uniform, 3));
  EXPECT_LT(mean_inner(r, [](const Point& p) { return p.norm(); }), 0.1);
}

TEST(Poles, InnerPolesOfTorusAreNearItsCoreCircle) {
  const Result r = reconstruct(torus().sample(5000, Density::Uniform, 3));
  const auto to_core = [](const Point& p) {
    return std::hypot(std::hypot(p.x(), p.y()) - 1.0, p.z());
  };
  EXPECT_LT(mean_inner(r, to_core), 0.1 * 0.3);
}

TEST(Poles, EverySampleHasOneInnerAndOneOuterPole) {
  const Result r = reconstruct(ellipsoid().sample(4000, Density::Uniform, 5));
  std::vector<int> inner(r.samples.size(), 0), outer(r.samples.size(), 0);
  for (std::size_t p = 0; p < r.poles.size(); ++p)
    for (Index k = r.pole_sample_offsets[p]; k < r.pole_sample_offsets[p + 1]; ++k)
      ++(r.poles[p].label == PoleLabel::Inner ? inner : outer)[r.pole_samples[k]];
  for (std::size_t s = 0; s < r.samples.size(); ++s) {
    ASSERT_EQ(inner[s], 1) << "sample " << s;
    ASSERT_EQ(outer[s], 1) << "sample " << s;
  }
}

TEST(Poles, PolarBallsAreEmptyAndTouchTheirSamples) {
  const auto samples = sphere().sample(2000, Density::Uniform, 9);
  Options every_pole;
  every_pole.pole_thinning = 0;
  const Result r = reconstruct(samples, every_pole);
  for (std::size_t p = 0; p < r.poles.size(); ++p)
    for (Index k = r.pole_sample_offsets[p]; k < r.pole_sample_offsets[p + 1]; ++k) {
      const double d = (r.samples[r.pole_samples[k]] - r.poles[p].center).norm();
      ASSERT_NEAR(d, r.poles[p].radius, 1e-9 * (1 + r.poles[p].radius));
    }
}

// A thinned pole's samples go to a ball that stands in for it: still empty
// (no sample inside), and within pole_thinning x the spacing of its surface.
TEST(Poles, HandedOverSamplesLieJustOutsideTheirNewBall) {
  const auto samples = sphere().sample(2000, Density::Uniform, 9);
  const Result r = reconstruct(samples);
  ASSERT_GT(r.stats.poles_thinned, 0u);
  const double spacing = std::sqrt(4 * M_PI / samples.size());  // mean, unit sphere
  for (std::size_t p = 0; p < r.poles.size(); ++p)
    for (Index k = r.pole_sample_offsets[p]; k < r.pole_sample_offsets[p + 1]; ++k) {
      const double gap = (r.samples[r.pole_samples[k]] - r.poles[p].center).norm() -
                         r.poles[p].radius;
      ASSERT_GT(gap, -1e-9 * (1 + r.poles[p].radius)) << "pole " << p;
      ASSERT_LT(gap, Options{}.pole_thinning * spacing) << "pole " << p;
    }
}

TEST(PowerShape, SphereMedialAxisIsNearTheCentreAndTorusIsARing) {
  const Result s = reconstruct(sphere().sample(4000, Density::Uniform, 4));
  for (Index p : s.power_shape.vertex_pole) EXPECT_LT(s.poles[p].center.norm(), 0.2);
  const Result t = reconstruct(torus().sample(4000, Density::Uniform, 4));
  ASSERT_FALSE(t.power_shape.vertex_pole.empty());
  for (Index p : t.power_shape.vertex_pole) {
    const Point& c = t.poles[p].center;
    EXPECT_LT(std::hypot(std::hypot(c.x(), c.y()) - 1.0, c.z()), 0.15);
  }
}

}  // namespace
}  // namespace powercrust::test
