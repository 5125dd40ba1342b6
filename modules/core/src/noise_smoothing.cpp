// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <functional>

#include "internal/local_quadric.h"
#include "internal/nearest_samples.h"
#include "internal/parallel_blocks.h"
#include "internal/sample_denoising.h"

namespace powercrust::internal {
namespace {

// Samples per block between progress reports: a fit over 50 neighbours
// takes a few microseconds, so a block is well under 0.5 s (error.h).
constexpr std::size_t kSmoothingBlock = 1u << 14;

// fn(i) for every sample, in blocks, with progress from..to between them.
template <class Fn>
void each_sample(std::size_t n, double from, double to,
                 const std::function<void(double)>& fraction, Fn&& fn) {
  for (std::size_t begin = 0; begin < n; begin += kSmoothingBlock) {
    const std::size_t end = std::min(n, begin + kSmoothingBlock);
    parallel_range(begin, end, fn);
    fraction(from + (to - from) * double(end) / double(n));
  }
}

}  // namespace

// Jet smoothing at degree 2 (as CGAL::jet_smooth_point_set), on all
// cores. The neighbours are searched again each round: reusing the first
// round's (half the time) lost the hole of a 10k torus under noise of 1%
// of the diagonal, where a round moves samples by about the tube's
// spacing. Each round reads the old positions only, so the result is the
// same for any thread count.
double smooth_samples(std::vector<Point>& samples, unsigned neighbors, unsigned rounds,
                      const std::function<void(double)>& fraction) {
  // A degree-2 fit has six coefficients: fewer samples fit nothing.
  if (samples.size() <= std::max(neighbors, 6u)) return 0.0;
  const std::size_t n = samples.size();
  const std::vector<Point> original = samples;
  std::vector<Point> next(n);
  std::vector<std::vector<Index>> nearest(n);
  for (unsigned round = 0; round < rounds; ++round) {
    const double from = double(round) / rounds, mid = (round + 0.5) / rounds,
                 to = double(round + 1) / rounds;
    {
      const NearestSamples tree(samples);
      each_sample(n, from, mid, fraction,
                  [&](std::size_t i) { nearest[i] = tree.of(i, neighbors); });
    }
    each_sample(n, mid, to, fraction, [&](std::size_t i) {
      next[i] = project(fit_quadric(samples, nearest[i]), samples[i]);
    });
    samples.swap(next);
  }
  double shift = 0;
  for (std::size_t i = 0; i < n; ++i) shift += (samples[i] - original[i]).norm();
  return shift / double(n);
}

}  // namespace powercrust::internal
