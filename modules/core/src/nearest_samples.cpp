// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/nearest_samples.h"

#include <algorithm>

#include <CGAL/Orthogonal_k_neighbor_search.h>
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

}  // namespace

struct NearestSamples::Tree {
  std::vector<K::Point_3> points;
  std::vector<std::size_t> ids;
  std::unique_ptr<Search::Tree> tree;
};

NearestSamples::NearestSamples(const std::vector<Point>& samples) : tree_(new Tree) {
  tree_->points.reserve(samples.size());
  for (const Point& p : samples) tree_->points.emplace_back(p.x(), p.y(), p.z());
  tree_->ids.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) tree_->ids[i] = i;
  tree_->tree = std::make_unique<Search::Tree>(tree_->ids.begin(), tree_->ids.end(),
                                               Search::Tree::Splitter(),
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

}  // namespace powercrust::internal
