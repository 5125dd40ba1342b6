// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>

#include "internal/edge_samples.h"
#include "internal/edge_sides.h"
#include "internal/local_quadric.h"
#include "internal/nearest_samples.h"
#include "internal/noise_estimate.h"
#include "internal/parallel_blocks.h"
#include "internal/sample_denoising.h"

namespace powercrust::internal {
namespace {

// Samples per block between progress reports: a fit over 50 neighbours
// takes a few microseconds, so a block is well under 0.5 s (error.h).
constexpr std::size_t kSmoothingBlock = 1u << 14;
// How far, in the jet's residuals, a sample with no side stands out of the
// jet through all its neighbours when it is an outlier (smoothed() below).
constexpr double kOutlierResiduals = 3.0;
// Samples whose noise ratio sets the normals' neighbourhood, spread evenly.
constexpr std::size_t kLevelProbes = 4000;

// How many neighbours the normals of edge_sides.h are estimated from: 24
// (as the noise estimate's disc) on samples of noise level 0.5 or less,
// more in proportion above, so that noise turns the normals as little as
// at 0.5 (a principal normal's error grows with the noise over the count).
// Measured on 20k shapes under noise of 1% of the diagonal (level 1): with
// 24, a third of the torus's samples lost a fifth of their neighbours to
// normals turned by noise and the Hausdorff distance rose from 0.8% to 2.1%
// of the diagonal; with 48 they kept 99.5%, while the cube's samples next
// to its edges still lost those of the other face.
unsigned normal_neighbours(double level, unsigned most) {
  const double fewest = std::min(24u, most);
  return static_cast<unsigned>(std::lround(std::clamp(48.0 * level, fewest, double(most))));
}

// The samples' noise level (noise_estimate.h), on kLevelProbes of them.
double probed_level(const std::vector<Point>& samples,
                    const std::vector<std::vector<Index>>& nearest) {
  const std::size_t stride = (samples.size() + kLevelProbes - 1) / kLevelProbes;
  std::vector<double> ratios;
  for (std::size_t i = 0; i < samples.size(); i += stride)
    ratios.push_back(noise_ratio(samples, nearest[i]));
  return median(std::move(ratios));
}

// From this noise level of the input on, each smoothing round also moves
// the samples that end beyond the plane of another side of an edge back
// onto the edge (edge_samples.h within_edges). Noise of about a spacing
// leaves them a spacing past the edge, and the crust bulges there; the
// faces' planes, taken across the sharpened normals, are off by less.
// At lower noise the samples stay within a fraction of a spacing of their
// faces and the planes' own error is the larger. Measured on 20k cubes and
// cylinders on cubes, 3 seeds each: under noise of 1% of the diagonal
// (level 0.96-1.02) the Hausdorff distance to the true surface fell from
// 2.4-3.04% of the diagonal to 1.6-2.3%; under 0.2% (level 0.39-0.45) it
// rose from at most 1.03% to 1.44%.
constexpr double kHoldingLevel = 0.7;

// The sharpened normals of edge_sides.h for every sample, at progress `at`.
void edge_normals(const std::vector<Point>& samples, const std::vector<std::vector<Index>>& nearest,
                  const std::vector<Index>& order, unsigned count, double at,
                  const std::function<void(double)>& fraction, std::vector<Point>& normals) {
  const std::size_t n = samples.size();
  normals.resize(n);
  parallel_blocks(n, kSmoothingBlock, at, at, fraction, [&](std::size_t j) {
    normals[order[j]] = principal_normal(samples, nearest[order[j]], count);
  });
  // Each pass reads the last one's normals only: the same on any thread count.
  std::vector<Point> sharpened(n);
  for (int pass = 0; pass < kSharpeningPasses; ++pass) {
    parallel_blocks(n, kSmoothingBlock, at, at, fraction, [&](std::size_t j) {
      sharpened[order[j]] = bilateral_normal(normals, nearest[order[j]], count);
    });
    normals.swap(sharpened);
  }
}

// The input's oriented normals when neighbours agree on their side: at
// most kMostFlipped of the pairs of a probe and its kFacingNeighbours
// nearest point away from each other. A scan's normals, pointing to the
// scanner, flip only across a thin part or a gap, and the 4 nearest lie
// within about a spacing, on the probe's own face of any part 2 spacings
// thick; unoriented normals flip half the time. Else none: same_facing
// would drop half of every fit.
constexpr double kMostFlipped = 0.25;
constexpr std::size_t kFacingNeighbours = 4;
std::vector<Point> facing_normals(std::vector<Point> oriented,
                                  const std::vector<std::vector<Index>>& nearest) {
  if (oriented.size() != nearest.size()) return {};
  const std::size_t stride = (oriented.size() + kLevelProbes - 1) / kLevelProbes;
  std::size_t pairs = 0, flipped = 0;
  for (std::size_t i = 0; i < oriented.size(); i += stride) {
    if (oriented[i].isZero()) continue;
    const std::size_t m = std::min(kFacingNeighbours + 1, nearest[i].size());
    for (std::size_t k = 1; k < m; ++k) {
      const Point& n = oriented[nearest[i][k]];
      if (n.isZero()) continue;
      ++pairs;
      flipped += oriented[i].dot(n) < 0;
    }
  }
  if (pairs == 0 || double(flipped) > kMostFlipped * double(pairs)) return {};
  return oriented;
}

// Sample i moved onto the jet fitted to its side of an edge and its face
// of a thin part, and with oriented normals to the neighbours facing its
// way (edge_sides.h).
// With too few on its side to fit (fewer than 7: no neighbour's normal
// agrees with its own), it lies next to an edge with a normal between the
// faces, where it stays, or it is an outlier the removal left, which the
// jet through all its neighbours pulls onto the surface: it stands out of
// that jet by more than kOutlierResiduals times the jet's own residual.
// Measured: moving every such sample onto that jet put the crust of a 20k
// cube under noise of 0.2% and 1% outliers 1.18% of the diagonal from the
// cube instead of 0.86%; leaving every one in place kept the outliers in
// a 10k torus's hole, and they filled it.
Point smoothed(const std::vector<Point>& samples, const std::vector<Index>& nearest,
               const std::vector<Point>& normals, const std::vector<Point>& oriented) {
  const Point& p = samples[nearest[0]];
  std::vector<Index> side = same_sheet(samples, same_side(nearest, normals), normals[nearest[0]]);
  if (!oriented.empty()) side = same_facing(std::move(side), oriented);
  if (side.size() >= 7) return project(fit_quadric(samples, side), p);
  const LocalQuadric all = fit_quadric(samples, nearest);
  const Point onto = project(all, p);
  return (onto - p).norm() > kOutlierResiduals * all.rms_residual ? onto : p;
}

// The edge points of the samples whose first look said to look wider
// (edge_samples.h), looked for again among kCornerNeighbours times as
// many neighbours.
void look_wider_at_corners(const std::vector<Point>& samples, const std::vector<Index>& order,
                           unsigned neighbors, const std::vector<Point>& normals,
                           const std::vector<Point>& oriented, const std::vector<Search>& wider,
                           SampleNoise noise,
                           std::vector<std::optional<EdgeProposal>>& candidates) {
  std::vector<Index> ends;
  for (Index i : order)
    if (wider[i] != Search::Near) ends.push_back(i);
  if (ends.empty()) return;
  const NearestSamples tree(samples);
  parallel_range(0, ends.size(), [&](std::size_t k) {
    const Index i = ends[k];
    candidates[i] = edge_point(samples, tree.of(i, kCornerNeighbours * neighbors), normals,
                               oriented, nullptr, noise, wider[i]);
  });
}

// Each sample's edge proposal (edge_samples.h), from its neighbours
// `nearest` and, where the first look says so, from more
// (look_wider_at_corners).
std::vector<std::optional<EdgeProposal>> edge_candidates(
    const std::vector<Point>& samples, const std::vector<std::vector<Index>>& nearest,
    const std::vector<Index>& order, unsigned neighbors, const std::vector<Point>& normals,
    const std::vector<Point>& oriented, SampleNoise noise, double from, double to,
    const std::function<void(double)>& fraction) {
  const std::size_t n = samples.size();
  std::vector<std::optional<EdgeProposal>> candidates(n);
  std::vector<Search> wider(n, Search::Near);
  parallel_blocks(n, kSmoothingBlock, from, to, fraction, [&](std::size_t j) {
    const Index i = order[j];
    candidates[i] = edge_point(samples, nearest[i], normals, oriented, &wider[i], noise);
  });
  look_wider_at_corners(samples, order, neighbors, normals, oriented, wider, noise, candidates);
  return candidates;
}

}  // namespace

// Jet smoothing at degree 2 (as CGAL::jet_smooth_point_set), on all
// cores, each jet fitted to the neighbours on the sample's side of a sharp
// edge (edge_sides.h): fitted across the edge it is a rounded edge, and
// the cube and the cylinder on a cube under noise of 0.2% of the diagonal
// and 1% outliers (20k) came out 1.29% and 1.41% of the diagonal from the
// true surface at their edges, 0.86% and 0.89% with the sides. The
// neighbours are searched again each round (the first round's come from
// reconstruct's shared kd-tree): reusing the first round's (half the
// time) lost the hole of a 10k torus under noise of 1% of the diagonal,
// where a round moves samples by about the tube's spacing. Each round
// reads the old positions only, so the result is the same for any thread
// count.
double smooth_samples(std::vector<Point>& samples, unsigned neighbors, unsigned rounds,
                      std::vector<std::vector<Index>> first_nearest,
                      const std::function<void(double)>& fraction, std::vector<Point> oriented,
                      std::vector<Point>* edge_points) {
  // A degree-2 fit has six coefficients: fewer samples fit nothing.
  if (samples.size() <= std::max(neighbors, 6u)) return 0.0;
  const std::size_t n = samples.size();
  const std::vector<Point> original = samples;
  std::vector<Point> next(n);
  std::vector<std::vector<Index>> nearest = std::move(first_nearest);
  const bool first_given = nearest.size() == n;
  nearest.resize(n);
  std::vector<Point> normals;
  // The samples move by a fraction of their spacing: one order serves
  // every round's queries and its tree (nearest_samples.h).
  const std::vector<Index> order = spatial_order(samples);
  // The last round's jets, which the samples end on, say where the edges are.
  std::vector<std::optional<EdgeProposal>> candidates;
  bool holding = false;
  for (unsigned round = 0; round < rounds; ++round) {
    const double from = double(round) / rounds, mid = (round + 0.5) / rounds,
                 to = double(round + 1) / rounds;
    if (round > 0 || !first_given) {
      const NearestSamples tree(samples);
      parallel_blocks(n, kSmoothingBlock, from, mid, fraction, [&](std::size_t j) {
        nearest[order[j]] = tree.of(order[j], neighbors);
      });
    }
    const double level = probed_level(samples, nearest);
    if (round == 0) holding = level >= kHoldingLevel;
    edge_normals(samples, nearest, order, normal_neighbours(level, neighbors), mid, fraction,
                 normals);
    if (round == 0) oriented = facing_normals(std::move(oriented), nearest);
    const bool edges = edge_points && round + 1 == rounds;
    const double smoothed_at = edges ? 0.5 * (mid + to) : to;
    parallel_blocks(n, kSmoothingBlock, mid, smoothed_at, fraction, [&](std::size_t j) {
      const Index i = order[j];
      next[i] = smoothed(samples, nearest[i], normals, oriented);
      if (holding) next[i] = within_edges(samples, nearest[i], normals, oriented, next[i]);
    });
    if (edges)
      candidates = edge_candidates(samples, nearest, order, neighbors, normals, oriented,
                                   SampleNoise::Smoothed, smoothed_at, to, fraction);
    samples.swap(next);
  }
  if (edge_points) *edge_points = spaced_edge_points(samples, nearest, candidates);
  double shift = 0;
  for (std::size_t i = 0; i < n; ++i) shift += (samples[i] - original[i]).norm();
  return shift / double(n);
}

// The last smoothing round's search for edge points, on samples that
// stay where they are: the same neighbours, sharpened normals and sides.
std::vector<Point> edge_points_of_clean_samples(const std::vector<Point>& samples,
                                                unsigned neighbors, std::vector<Point> oriented,
                                                const std::function<void(double)>& fraction) {
  const std::size_t n = samples.size();
  if (n <= std::max(neighbors, 6u)) return {};
  const std::vector<Index> order = spatial_order(samples);
  std::vector<std::vector<Index>> nearest(n);
  const NearestSamples tree(samples);
  parallel_blocks(n, kSmoothingBlock, 0.0, 0.3, fraction,
                  [&](std::size_t j) { nearest[order[j]] = tree.of(order[j], neighbors); });
  std::vector<Point> normals;
  edge_normals(samples, nearest, order, normal_neighbours(probed_level(samples, nearest), neighbors),
               0.5, fraction, normals);
  oriented = facing_normals(std::move(oriented), nearest);
  const auto candidates = edge_candidates(samples, nearest, order, neighbors, normals, oriented,
                                          SampleNoise::OnFaces, 0.5, 0.9, fraction);
  return spaced_edge_points(samples, nearest, candidates);
}

}  // namespace powercrust::internal
