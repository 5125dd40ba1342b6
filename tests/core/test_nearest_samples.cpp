// SPDX-License-Identifier: GPL-3.0-or-later
// The kd-tree that reconstruct() shares between the noise estimate, the
// outlier test and the first smoothing round: queried past the outliers it
// must give the neighbours a tree without them gives, or the smoothing
// would depend on whether the tree was shared.
#include <gtest/gtest.h>

#include <cstdint>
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

}  // namespace
}  // namespace powercrust::test
