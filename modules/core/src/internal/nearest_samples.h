// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The k nearest samples of a sample (a CGAL kd-tree over the samples,
// queried from any thread). reconstruct() builds one over the prepared
// samples and shares it: the noise estimate, the outlier test and the
// first smoothing round query it; later rounds need one over the moved
// samples.
//
// The samples may come in any order (a sampler's random order, a merge of
// scans); queries made one after another for samples far apart miss the
// cache at every node. So the tree keeps each leaf's coordinates together
// (CGAL's points cache), and spatial_order() gives the loops that query
// every sample an order in which consecutive queries walk the same part of
// the tree (measured: the smoothing of a 1M ellipsoid given in random
// order took 61 s, 23 s with the same points given in Morton order). The
// order is sorted when first asked for: the noise estimate's few probes
// need none, and on clean input nothing else asks (1M ellipsoid: the tree
// in 0.36 s instead of 0.68 s with the sort).
#include <cstdint>
#include <memory>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::internal {

// The indices of `samples` in Hilbert order (CGAL::hilbert_sort, median
// policy: deterministic, no random shuffle).
std::vector<Index> spatial_order(const std::vector<Point>& samples);

class NearestSamples {
 public:
  explicit NearestSamples(const std::vector<Point>& samples);
  ~NearestSamples();
  NearestSamples(const NearestSamples&) = delete;
  NearestSamples& operator=(const NearestSamples&) = delete;

  // The k samples nearest to sample i, i itself first, nearest first;
  // fewer when there are fewer samples.
  std::vector<Index> of(std::size_t i, unsigned k) const;
  // The same among the samples j with skip[j] == 0 (i among them): the
  // neighbours a tree over those samples alone would find.
  std::vector<Index> of(std::size_t i, unsigned k, const std::vector<std::uint8_t>& skip) const;
  std::size_t size() const;
  // Every sample once, in Hilbert order: the order to query them in
  // (sorted on the first call; safe from any thread).
  const std::vector<Index>& spatial_order() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace powercrust::internal
