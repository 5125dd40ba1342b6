// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "internal/parallel_blocks.h"
#include "internal/prepared_samples.h"
#include "internal/sample_denoising.h"
#include "internal/thread_limit.h"
#include "powercrust/error.h"

namespace powercrust::internal {
namespace {

// Samples per block of the first round's neighbour search between reports.
constexpr std::size_t kNeighbourBlock = 1u << 14;

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

void require_finite(const std::vector<Point>& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw Error("point " + std::to_string(i) + " has a NaN or infinite coordinate");
}

bool lexicographic_less(const Point& p, const Point& q) {
  return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
}

// The indices by point, lexicographically, equal points by index (the
// order of a stable sort). The keys carry their coordinates, so the sort
// reads them in place, and are distinct, so the parallel sort gives the
// same order on any number of threads (1M points: 0.12 s as an indirect
// stable sort on one thread).
std::vector<Index> lexicographic_order(const std::vector<Point>& points) {
  struct Key {
    Point p;
    Index i;
  };
  std::vector<Key> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) keys[i] = {points[i], static_cast<Index>(i)};
  const auto less = [](const Key& a, const Key& b) {
    return lexicographic_less(a.p, b.p) || (a.p == b.p && a.i < b.i);
  };
  parallel_sort(keys.begin(), keys.end(), less);
  std::vector<Index> order(points.size());
  for (std::size_t k = 0; k < keys.size(); ++k) order[k] = keys[k].i;
  return order;
}

// Merges exact duplicates, keeping the order of first appearance.
void merge_duplicates(const std::vector<Point>& points, PreparedSamples& out) {
  const std::vector<Index> order = lexicographic_order(points);
  std::vector<Index> representative(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && points[order[k]] == points[order[k - 1]];
    representative[order[k]] = same ? representative[order[k - 1]] : order[k];
  }
  std::vector<Index> sample_of(points.size(), 0);
  out.input_to_sample.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (representative[i] == i) {
      sample_of[i] = static_cast<Index>(out.samples.size());
      out.samples.push_back(points[i]);
    }
    out.input_to_sample[i] = sample_of[representative[i]];
  }
  out.duplicates = points.size() - out.samples.size();
}

K::Point_3 to_cgal(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Exact test: some four samples span a tetrahedron.
bool spans_volume(const std::vector<Point>& s) {
  std::size_t i1 = 1;
  while (i1 < s.size() && s[i1] == s[0]) ++i1;
  std::size_t i2 = i1 + 1;
  while (i2 < s.size() && CGAL::collinear(to_cgal(s[0]), to_cgal(s[i1]), to_cgal(s[i2]))) ++i2;
  if (i2 >= s.size()) return false;
  for (std::size_t i = i2 + 1; i < s.size(); ++i)
    if (!CGAL::coplanar(to_cgal(s[0]), to_cgal(s[i1]), to_cgal(s[i2]), to_cgal(s[i]))) return true;
  return false;
}

void require_solid(const std::vector<Point>& samples, const char* after) {
  if (samples.size() < 4)
    throw Error(std::string("need at least 4 distinct points") + after + ", got " +
                std::to_string(samples.size()));
  if (!spans_volume(samples))
    throw Error("all " + std::to_string(samples.size()) + " distinct points" + after +
                " lie on one plane: they bound no solid");
}

// input_to_sample through a second map from the old samples to new ones.
void compose(std::vector<Index>& input_to_sample, const std::vector<Index>& old_to_new) {
  for (Index& s : input_to_sample)
    if (s != kNoSample) s = old_to_new[s];
}

// Returns the old index of each kept sample.
std::vector<Index> drop_outliers(PreparedSamples& prepared,
                                 const std::vector<std::uint8_t>& outlier, Statistics& stats) {
  std::vector<Index> old_to_new(prepared.samples.size(), kNoSample), kept_old;
  std::vector<Point> kept;
  for (std::size_t i = 0; i < prepared.samples.size(); ++i)
    if (!outlier[i]) {
      old_to_new[i] = static_cast<Index>(kept.size());
      kept.push_back(prepared.samples[i]);
      kept_old.push_back(static_cast<Index>(i));
    }
  stats.outliers_removed = prepared.samples.size() - kept.size();
  prepared.samples = std::move(kept);
  compose(prepared.input_to_sample, old_to_new);
  return kept_old;
}

// The first smoothing round's neighbours, from the tree over the samples
// before the outliers went: kept[s] is sample s's index there.
std::vector<std::vector<Index>> first_round_nearest(const NearestSamples& tree,
                                                    const std::vector<std::uint8_t>& outlier,
                                                    const std::vector<Index>& kept,
                                                    unsigned neighbors,
                                                    const std::function<void(double)>& fraction) {
  std::vector<Index> old_to_new(outlier.size(), kNoSample);
  for (std::size_t s = 0; s < kept.size(); ++s) old_to_new[kept[s]] = static_cast<Index>(s);
  std::vector<std::vector<Index>> nearest(kept.size());
  const std::vector<Index>& order = tree.spatial_order();
  parallel_blocks(order.size(), kNeighbourBlock, 0.0, 1.0, fraction, [&](std::size_t r) {
    const Index s = old_to_new[order[r]];
    if (s == kNoSample) return;  // an outlier
    nearest[s] = tree.of(order[r], neighbors, outlier);
    for (Index& j : nearest[s]) j = old_to_new[j];
  });
  return nearest;
}

// The samples with the edge points added, merged again: smoothing may move
// two samples onto one point.
void merge_with(PreparedSamples& prepared, const std::vector<Point>& edge_points,
                Statistics& stats) {
  stats.edge_samples_added = edge_points.size();
  // They stand for no input point: input_to_sample does not reach them.
  prepared.samples.insert(prepared.samples.end(), edge_points.begin(), edge_points.end());
  PreparedSamples merged;
  merge_duplicates(prepared.samples, merged);
  compose(prepared.input_to_sample, merged.input_to_sample);
  prepared.samples = std::move(merged.samples);
  prepared.duplicates += merged.duplicates;
}

void smooth(PreparedSamples& prepared, const Options& o,
            std::vector<std::vector<Index>> first_nearest, std::vector<Point> oriented,
            Statistics& stats, const std::function<void(double)>& fraction) {
  std::vector<Point> edge_points;
  stats.mean_smoothing_shift =
      smooth_samples(prepared.samples, o.smoothing_neighbors, o.smoothing_rounds,
                     std::move(first_nearest), fraction, std::move(oriented), &edge_points);
  stats.samples_smoothed = prepared.samples.size();
  merge_with(prepared, edge_points, stats);
}

// The neighbours the edges of clean samples are looked for among: as many
// as the smoothing's of noisy ones. Random samples leave an edge's strip a
// spacing or more wide unsampled here and there, and the crust cuts the
// edge off there; on a clean input that is the Hausdorff distance that
// --noise 0 gives, by definition, but once outliers were removed the output
// is no longer that, and edge points pay. Measured on 20k cubes and
// cylinders on cubes with 1% outliers, 4 seeds each: 0.87-1.25% of the
// diagonal from the true surface without, 0.51-0.82% with, the worst at
// corners; smooth shapes get none.
constexpr unsigned kCleanEdgeNeighbours = 48;

// The entries of `all` (one per sample before the outliers went, or none)
// of the samples kept.
std::vector<Point> kept_only(const std::vector<Point>& all, const std::vector<Index>& kept) {
  std::vector<Point> out;
  if (all.empty()) return out;
  out.reserve(kept.size());
  for (Index s : kept) out.push_back(all[s]);
  return out;
}

}  // namespace

void denoise_samples(PreparedSamples& prepared, const NearestSamples& tree, const Options& o,
                     const std::vector<Point>& oriented, Statistics& stats,
                     const ProgressCallback& report) {
  if (o.outlier_factor <= 0 && o.smoothing_neighbors == 0) return;
  report(Phase::Denoising, 0.0);
  const ThreadLimit threads(o.threads);
  // Fractions stay inside (0, 1): 0 and 1 start and end the phase's clock.
  const double split = o.outlier_factor > 0 && o.smoothing_neighbors > 0 ? 0.3 : 1.0;
  const auto part = [&](double from, double to) {
    return [&report, from, to](double f) {
      report(Phase::Denoising, std::clamp(from + (to - from) * f, 0.001, 0.999));
    };
  };
  std::vector<std::uint8_t> outlier(prepared.samples.size(), 0);
  std::vector<Index> kept(prepared.samples.size());
  std::iota(kept.begin(), kept.end(), Index{0});
  if (o.outlier_factor > 0) {
    // Only on samples clean enough for no skinnyness test (noise level
    // below 0.1): smoothing moves such samples itself, and on noisier
    // samples the planes of locally clean patches mislead (Berger lord_quas,
    // level 0.23: 31 more samples flagged and a handle, genus 0 -> 1).
    const bool off_surface = o.smoothing_neighbors == 0 && o.noise_lambda == 0;
    const double found = off_surface ? 0.4 * split : split, off = off_surface ? 0.8 * split : split;
    outlier = find_outlier_samples(prepared.samples, tree, o.outlier_factor, part(0.0, found));
    if (off_surface) flag_off_surface_samples(prepared.samples, tree, outlier, part(found, off));
    kept = drop_outliers(prepared, outlier, stats);
    if (off_surface && stats.outliers_removed > 0) {
      const std::vector<Point> edge_points = edge_points_of_clean_samples(
          prepared.samples, kCleanEdgeNeighbours, kept_only(oriented, kept), part(off, split));
      if (!edge_points.empty()) merge_with(prepared, edge_points, stats);
    }
  }
  if (o.smoothing_neighbors > 0) {
    const double from = o.outlier_factor > 0 ? split : 0.0, mid = from + 0.1 * (1.0 - from);
    auto first = first_round_nearest(tree, outlier, kept, o.smoothing_neighbors, part(from, mid));
    smooth(prepared, o, std::move(first), kept_only(oriented, kept), stats, part(mid, 1.0));
  }
  require_solid(prepared.samples, " after denoising");
  prepared.bounds = Eigen::AlignedBox3d();
  for (const Point& p : prepared.samples) prepared.bounds.extend(p);
  report(Phase::Denoising, 1.0);
}

std::vector<std::uint8_t> constructed_samples(const PreparedSamples& prepared) {
  std::vector<std::uint8_t> constructed(prepared.samples.size(), 1);
  for (Index s : prepared.input_to_sample)
    if (s != kNoSample) constructed[s] = 0;
  if (std::find(constructed.begin(), constructed.end(), 1) == constructed.end()) return {};
  return constructed;
}

PreparedSamples prepare_samples(const std::vector<Point>& points) {
  require_finite(points);
  PreparedSamples out;
  merge_duplicates(points, out);
  require_solid(out.samples, "");
  for (const Point& p : out.samples) out.bounds.extend(p);
  return out;
}

}  // namespace powercrust::internal
