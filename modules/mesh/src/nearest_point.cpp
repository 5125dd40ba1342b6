// SPDX-License-Identifier: GPL-3.0-or-later
#include "nearest_point.h"

#include <cmath>
#include <limits>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>

namespace powercrust::mesh::internal {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Search = CGAL::Orthogonal_k_neighbor_search<CGAL::Search_traits_3<Kernel>>;

}  // namespace

struct NearestPoint::Tree {
  Search::Tree tree;
};

NearestPoint::NearestPoint(const std::vector<Point>& points) : tree_(std::make_unique<Tree>()) {
  for (const Point& p : points) tree_->tree.insert(Kernel::Point_3(p.x(), p.y(), p.z()));
  tree_->tree.build();  // now, so that queries only read
}

NearestPoint::~NearestPoint() = default;

double NearestPoint::distance(const Point& q) const {
  if (tree_->tree.empty()) return std::numeric_limits<double>::quiet_NaN();
  const Search search(tree_->tree, Kernel::Point_3(q.x(), q.y(), q.z()), 1);
  // The search reports the squared ("transformed") distance.
  return std::sqrt(search.begin()->second);
}

}  // namespace powercrust::mesh::internal
