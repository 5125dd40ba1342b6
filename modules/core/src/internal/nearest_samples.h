// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The k nearest samples of a sample, for the noise estimate and the
// smoothing (a CGAL kd-tree over the samples, queried from any thread).
#include <memory>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::internal {

class NearestSamples {
 public:
  explicit NearestSamples(const std::vector<Point>& samples);
  ~NearestSamples();
  NearestSamples(const NearestSamples&) = delete;
  NearestSamples& operator=(const NearestSamples&) = delete;

  // The k samples nearest to sample i, i itself first, nearest first;
  // fewer when there are fewer samples.
  std::vector<Index> of(std::size_t i, unsigned k) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace powercrust::internal
