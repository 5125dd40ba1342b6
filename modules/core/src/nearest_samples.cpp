// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/nearest_samples.h"

#include <algorithm>
#include <utility>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

namespace powercrust::internal {
namespace {

using K = CGAL::Simple_cartesian<double>;
using PointMap = CGAL::Pointer_property_map<K::Point_3>::const_type;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, CGAL::Search_traits_3<K>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;

std::vector<K::Point_3> cgal_points(const std::vector<Point>& samples) {
  std::vector<K::Point_3> points;
  points.reserve(samples.size());
  for (const Point& p : samples) points.emplace_back(p.x(), p.y(), p.z());
  return points;
}

}  // namespace

std::vector<Index> spatial_order(const std::vector<Point>& samples) {
  const std::vector<K::Point_3> points = cgal_points(samples);
  std::vector<std::size_t> order(samples.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  using SortTraits = CGAL::Spatial_sort_traits_adapter_3<K, PointMap>;
  CGAL::hilbert_sort(order.begin(), order.end(), SortTraits(PointMap(points.data())),
                     CGAL::Hilbert_sort_median_policy());
  return std::vector<Index>(order.begin(), order.end());
}

// The tree's points are the samples by rank in spatial_order(): a leaf's
// points lie together in memory.
struct NearestSamples::Tree {
  std::vector<Index> sample_of_rank;
  std::vector<Index> rank_of_sample;
  std::vector<K::Point_3> points;  // by rank
  std::vector<std::size_t> ids;    // ranks
  std::unique_ptr<Search::Tree> tree;
};

NearestSamples::NearestSamples(const std::vector<Point>& samples)
    : NearestSamples(samples, internal::spatial_order(samples)) {}

NearestSamples::NearestSamples(const std::vector<Point>& samples, std::vector<Index> order)
    : tree_(new Tree) {
  tree_->sample_of_rank = std::move(order);
  tree_->rank_of_sample.resize(samples.size());
  tree_->points.reserve(samples.size());
  for (std::size_t r = 0; r < samples.size(); ++r) {
    const Point& p = samples[tree_->sample_of_rank[r]];
    tree_->rank_of_sample[tree_->sample_of_rank[r]] = Index(r);
    tree_->points.emplace_back(p.x(), p.y(), p.z());
  }
  tree_->ids.resize(samples.size());
  for (std::size_t r = 0; r < samples.size(); ++r) tree_->ids[r] = r;
  tree_->tree = std::make_unique<Search::Tree>(tree_->ids.begin(), tree_->ids.end(),
                                               Search::Tree::Splitter(),
                                               Traits(PointMap(tree_->points.data())));
  tree_->tree->build();  // before threads query it
}

NearestSamples::~NearestSamples() = default;

std::vector<Index> NearestSamples::of(std::size_t i, unsigned k) const {
  const std::size_t rank = tree_->rank_of_sample[i];
  const Search search(*tree_->tree, tree_->points[rank], k, 0, true,
                      Search::Distance(PointMap(tree_->points.data())));
  std::vector<Index> out;
  out.reserve(k);
  out.push_back(Index(i));
  for (const auto& hit : search)
    if (hit.first != rank) out.push_back(tree_->sample_of_rank[hit.first]);
  // Another sample at i's own point (none after merging) would take i's place.
  if (out.size() > k) out.resize(k);
  return out;
}

std::vector<Index> NearestSamples::of(std::size_t i, unsigned k,
                                      const std::vector<std::uint8_t>& skip) const {
  // Skipped samples are few (outliers), so k plus a few usually suffices;
  // else the query doubles until it has k or has seen every sample.
  for (std::size_t asked = std::size_t(k) + 8;; asked *= 2) {
    const unsigned ask = unsigned(std::min(asked, size()));
    std::vector<Index> out = of(i, ask);
    out.erase(std::remove_if(out.begin() + 1, out.end(), [&](Index j) { return skip[j] != 0; }),
              out.end());
    if (out.size() >= k || ask == size()) {
      if (out.size() > k) out.resize(k);
      return out;
    }
  }
}

std::size_t NearestSamples::size() const { return tree_->points.size(); }

const std::vector<Index>& NearestSamples::spatial_order() const { return tree_->sample_of_rank; }

}  // namespace powercrust::internal
