// SPDX-License-Identifier: GPL-3.0-or-later
// The kd-tree that reconstruct() shares between the noise estimate, the
// outlier test and the first smoothing round: queried past the outliers it
// must give the neighbours a tree without them gives, or the smoothing
// would depend on whether the tree was shared. The tree keeps its points
// in Hilbert order and hands that order to the loops that query every
// sample: the neighbours must not depend on it, and the order must keep
// consecutive samples close, or it does not do its job.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>

#include "internal/nearest_samples.h"
#include "shapes.h"

namespace powercrust::test {
namespace {

TEST(NearestSamples, SkippingFlaggedSamplesFindsWhatATreeWithoutThemFinds) {
  // Outliers in the box, and a dense clump of them, which a query of k plus
  // a few cannot get past: the doubling must.
  std::vector<Point> samples = with_noise(torus().sample(5000, Density::Uniform, 3), 0.0, 0.02, 4);
  for (int k = 0; k < 100; ++k) samples.push_back(samples[17] + Point(1e-4 * (k + 1), 0, 0));
  std::vector<std::uint8_t> skip(samples.size(), 0);
  std::mt19937 rng(5);
  for (std::size_t i = 4900; i < samples.size(); ++i) skip[i] = 1;
  for (int k = 0; k < 200; ++k) skip[rng() % 4900] = 1;
  skip[17] = 0;
  std::vector<Point> kept;
  std::vector<Index> old_of;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!skip[i]) {
      old_of.push_back(Index(i));
      kept.push_back(samples[i]);
    }
  const internal::NearestSamples shared(samples), own(kept);
  std::size_t differ = 0;
  for (std::size_t s = 0; s < kept.size(); ++s) {
    const std::vector<Index> a = shared.of(old_of[s], 48, skip), b = own.of(s, 48);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t j = 0; j < a.size(); ++j) differ += a[j] != old_of[b[j]];
  }
  EXPECT_EQ(differ, 0u);
}


// A shuffled cloud, as a sampler or a merge of scans delivers it.
std::vector<Point> shuffled_torus(std::size_t n, unsigned seed) {
  std::vector<Point> samples = torus().sample(n, Density::Uniform, seed);
  std::shuffle(samples.begin(), samples.end(), std::mt19937(seed));
  return samples;
}

TEST(NearestSamples, FindsTheNeighboursABruteForceSearchFinds) {
  const std::vector<Point> samples = shuffled_torus(3000, 11);
  const internal::NearestSamples tree(samples);
  for (std::size_t i = 0; i < samples.size(); i += 37) {
    std::vector<Index> all(samples.size());
    std::iota(all.begin(), all.end(), Index{0});
    std::sort(all.begin(), all.end(), [&](Index a, Index b) {
      return (samples[a] - samples[i]).squaredNorm() < (samples[b] - samples[i]).squaredNorm();
    });
    const std::vector<Index> found = tree.of(i, 24);
    ASSERT_EQ(found.size(), 24u);
    EXPECT_EQ(found[0], Index(i));
    for (std::size_t k = 1; k < found.size(); ++k) EXPECT_EQ(found[k], all[k]) << "sample " << i;
  }
}

TEST(NearestSamples, SpatialOrderVisitsEverySampleOnceAndStepsShort) {
  const std::vector<Point> samples = shuffled_torus(20000, 12);
  const internal::NearestSamples tree(samples);
  const std::vector<Index>& order = tree.spatial_order();
  ASSERT_EQ(order.size(), samples.size());
  std::vector<std::uint8_t> seen(samples.size(), 0);
  for (Index i : order) {
    ASSERT_LT(i, samples.size());
    EXPECT_EQ(seen[i]++, 0) << "sample " << i << " twice";
  }
  auto mean_step = [&](auto index) {
    double sum = 0;
    for (std::size_t k = 1; k < samples.size(); ++k)
      sum += (samples[index(k)] - samples[index(k - 1)]).norm();
    return sum / double(samples.size() - 1);
  };
  double spacing = 0;
  for (std::size_t i = 0; i < samples.size(); i += 97)
    spacing += (samples[tree.of(i, 2)[1]] - samples[i]).norm();
  spacing /= double((samples.size() + 96) / 97);
  const double in_order = mean_step([&](std::size_t k) { return order[k]; });
  const double as_given = mean_step([](std::size_t k) { return k; });
  // A Hilbert curve through surface samples steps a few spacings at a time
  // (3.4 measured: the 3D curve jumps where it leaves the surface); the
  // shuffled input steps across the torus (about its size).
  EXPECT_LT(in_order, 5.0 * spacing);
  EXPECT_GT(as_given, 50.0 * spacing);
}

}  // namespace
}  // namespace powercrust::test
