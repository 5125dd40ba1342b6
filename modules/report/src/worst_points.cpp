// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/report/worst_points.h"

#include <algorithm>
#include <cmath>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>

namespace powercrust::report {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Search = CGAL::Orthogonal_k_neighbor_search<CGAL::Search_traits_3<Kernel>>;

}  // namespace

std::vector<WorstPoint> worst_points(const mesh::PolyMesh& crust,
                                     const std::vector<Point>& reference, std::size_t count) {
  std::vector<WorstPoint> all;
  if (reference.empty()) return all;
  Search::Tree tree;
  for (const Point& p : reference) tree.insert(Kernel::Point_3(p.x(), p.y(), p.z()));
  tree.build();
  all.reserve(crust.n_vertices());
  for (const auto v : crust.vertices()) {
    const auto& p = crust.point(v);
    const Search nearest(tree, Kernel::Point_3(p[0], p[1], p[2]), 1);
    // The search reports squared distances.
    all.push_back({Point(p[0], p[1], p[2]), std::sqrt(nearest.begin()->second)});
  }
  const auto farther = [](const WorstPoint& a, const WorstPoint& b) { return a.distance > b.distance; };
  const std::size_t n = std::min(count, all.size());
  std::partial_sort(all.begin(), all.begin() + std::ptrdiff_t(n), all.end(), farther);
  all.resize(n);
  return all;
}

}  // namespace powercrust::report
