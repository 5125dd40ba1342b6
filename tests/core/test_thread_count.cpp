// SPDX-License-Identifier: GPL-3.0-or-later
// Options::threads changes how fast, never what: the parallel passes (the
// circumcentres, each sample's poles, the skinnyness test, the noise
// handling) give the same solid, poles and medial axis for any count.
#include <gtest/gtest.h>

#include <random>

#include "powercrust/reconstruct.h"
#include "shapes.h"

namespace powercrust::test {
namespace {

Result with_threads(const std::vector<Point>& samples, Options options, unsigned threads) {
  options.threads = threads;
  return reconstruct(samples, options);
}

void expect_same(const Result& a, const Result& b) {
  ASSERT_EQ(a.poles.size(), b.poles.size());
  for (std::size_t p = 0; p < a.poles.size(); ++p) {
    ASSERT_EQ(a.poles[p].center, b.poles[p].center) << "pole " << p;
    ASSERT_EQ(a.poles[p].radius, b.poles[p].radius) << "pole " << p;
    ASSERT_EQ(a.poles[p].label, b.poles[p].label) << "pole " << p;
  }
  EXPECT_EQ(a.pole_samples, b.pole_samples);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.crust.vertices, b.crust.vertices);
  EXPECT_EQ(a.crust.faces.offsets, b.crust.faces.offsets);
  EXPECT_EQ(a.crust.faces.indices, b.crust.faces.indices);
  EXPECT_EQ(a.power_shape.triangles, b.power_shape.triangles);
  EXPECT_EQ(a.stats.poles_thinned, b.stats.poles_thinned);
  EXPECT_EQ(a.stats.poles_discarded_noise, b.stats.poles_discarded_noise);
}

// 80k samples: more than one block of the parallel loops (65536) and many
// tasks of each, so that the threads really split the work.
TEST(ThreadCount, OneTwoAndThreeThreadsGiveTheSameSolid) {
  const auto samples = bumpy().sample(80000, Density::NonUniform, 4);
  const Result one = with_threads(samples, Options{}, 1);
  ASSERT_GT(one.crust.faces.size(), 0u);
  expect_same(one, with_threads(samples, Options{}, 2));
  expect_same(one, with_threads(samples, Options{}, 3));
}

// The skinnyness test runs inside the per-sample pass; --sharp discards
// both poles of a failing sample there. Noise of 1% of the tube radius
// makes samples fail it.
TEST(ThreadCount, TheNoiseTestGivesTheSamePolesOnAnyCount) {
  auto samples = torus().sample(70000, Density::Uniform, 8);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.003);
  for (Point& p : samples) p += Point(noise(rng), noise(rng), noise(rng));
  Options sharp;
  sharp.noise_lambda = 0.1;
  sharp.sharp_corners = true;
  const Result one = with_threads(samples, sharp, 1);
  ASSERT_GT(one.stats.poles_discarded_noise, 0u) << "the test should discard some poles here";
  expect_same(one, with_threads(samples, sharp, 2));
}

}  // namespace
}  // namespace powercrust::test
