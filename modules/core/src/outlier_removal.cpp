// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <cstdint>

#include "internal/parallel_blocks.h"
#include "internal/sample_denoising.h"

namespace powercrust::internal {
namespace {

// Enough neighbours that a sample on a surface sees a disc around it, few
// enough that a cluster of a handful of outliers still looks sparse.
constexpr unsigned kOutlierNeighbors = 24;
// Samples per block between progress reports (25 neighbours: about 2 us).
constexpr std::size_t kOutlierBlock = 1u << 16;

struct NeighbourDistances {
  double mean = 0;     // CGAL::compute_average_spacing of the sample
  double squared = 0;  // the mean squared distance of CGAL::remove_outliers
};

// As CGAL defines both: over the sample's k + 1 nearest, itself included
// at distance 0, so that the test flags what CGAL::remove_outliers (with
// threshold_percent 100) flagged before the kd-tree was shared.
NeighbourDistances distances_of(const std::vector<Point>& samples, const NearestSamples& tree,
                                std::size_t i) {
  const std::vector<Index> nearest = tree.of(i, kOutlierNeighbors + 1);
  NeighbourDistances d;
  for (Index j : nearest) {
    const double d2 = (samples[j] - samples[i]).squaredNorm();
    d.mean += std::sqrt(d2);
    d.squared += d2;
  }
  d.mean /= double(nearest.size());
  d.squared /= double(nearest.size());
  return d;
}

}  // namespace

std::vector<std::uint8_t> find_outlier_samples(const std::vector<Point>& samples,
                                               const NearestSamples& tree, double factor,
                                               const std::function<void(double)>& fraction) {
  const std::size_t n = samples.size();
  std::vector<std::uint8_t> outlier(n, 0);
  if (n <= kOutlierNeighbors) return outlier;
  std::vector<NeighbourDistances> d(n);
  const std::vector<Index>& order = tree.spatial_order();
  parallel_blocks(n, kOutlierBlock, 0.0, 1.0, fraction, [&](std::size_t j) {
    d[order[j]] = distances_of(samples, tree, order[j]);
  });
  double spacing = 0;
  for (const NeighbourDistances& di : d) spacing += di.mean;
  spacing /= double(n);
  const double threshold = factor * spacing;
  for (std::size_t i = 0; i < n; ++i) outlier[i] = d[i].squared >= threshold * threshold;
  return outlier;
}

}  // namespace powercrust::internal
