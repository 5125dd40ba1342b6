// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/nearest_samples.h"

#include <algorithm>
#include <mutex>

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
using Splitter = CGAL::Sliding_midpoint<Traits>;
// With the points cache the tree keeps the coordinates of each leaf's
// points together (Kd_tree::build), so the samples need no spatial sort
// for the searches to read nearby memory.
using CachedTree = CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_true>;
using Search = CGAL::Orthogonal_k_neighbor_search<
    Traits, CGAL::internal::Spatial_searching_default_distance<Traits>::type, Splitter, CachedTree>;

std::vector<K::Point_3> cgal_points(const std::vector<Point>& samples) {
  std::vector<K::Point_3> points;
  points.reserve(samples.size());
  for (const Point& p : samples) points.emplace_back(p.x(), p.y(), p.z());
  return points;
}

std::vector<Index> hilbert_order(const std::vector<K::Point_3>& points) {
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  using SortTraits = CGAL::Spatial_sort_traits_adapter_3<K, PointMap>;
  CGAL::hilbert_sort(order.begin(), order.end(), SortTraits(PointMap(points.data())),
                     CGAL::Hilbert_sort_median_policy());
  return std::vector<Index>(order.begin(), order.end());
}

}  // namespace

std::vector<Index> spatial_order(const std::vector<Point>& samples) {
  return hilbert_order(cgal_points(samples));
}

struct NearestSamples::Tree {
  std::vector<K::Point_3> points;  // the samples'
  std::vector<std::size_t> ids;    // sample indices
  std::unique_ptr<CachedTree> tree;
  // The query order, sorted when first asked for (the noise estimate alone,
  // on clean input, never asks: 1M samples, the sort was 0.35 s of 0.7 s).
  std::vector<Index> order;
  std::once_flag ordered;
};

NearestSamples::NearestSamples(const std::vector<Point>& samples) : tree_(new Tree) {
  tree_->points = cgal_points(samples);
  tree_->ids.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) tree_->ids[i] = i;
  tree_->tree = std::make_unique<CachedTree>(tree_->ids.begin(), tree_->ids.end(), Splitter(),
                                             Traits(PointMap(tree_->points.data())));
  tree_->tree->build();  // before threads query it
}

NearestSamples::~NearestSamples() = default;

std::vector<Index> NearestSamples::of(std::size_t i, unsigned k) const {
  const Search search(*tree_->tree, tree_->points[i], k, 0, true,
                      Search::Distance(PointMap(tree_->points.data())));
  std::vector<Index> out;
  out.reserve(k);
  out.push_back(Index(i));
  for (const auto& hit : search)
    if (hit.first != i) out.push_back(Index(hit.first));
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

const std::vector<Index>& NearestSamples::spatial_order() const {
  std::call_once(tree_->ordered, [this] { tree_->order = hilbert_order(tree_->points); });
  return tree_->order;
}

}  // namespace powercrust::internal
