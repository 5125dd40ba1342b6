// SPDX-License-Identifier: GPL-3.0-or-later
#include "nearest_point.h"

#include <cmath>
#include <limits>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>

#include "powercrust/options.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace powercrust::mesh::internal {
namespace {

#ifdef CGAL_LINKED_WITH_TBB
// The arena's threads for a cap of `threads` (0: all, worker_threads).
inline int arena_threads(unsigned threads) {
  const unsigned workers = worker_threads(threads);
  return workers > 0 ? static_cast<int>(workers) : tbb::task_arena::automatic;
}
#endif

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

std::vector<double> NearestPoint::distances(const std::vector<Point>& queries,
                                            unsigned threads) const {
  std::vector<double> out(queries.size());
#ifdef CGAL_LINKED_WITH_TBB
  // Queries only read the tree (built in the constructor).
  tbb::task_arena arena(arena_threads(threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 4096),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i)
                          out[i] = distance(queries[i]);
                      });
  });
#else
  (void)threads;
  for (std::size_t i = 0; i < queries.size(); ++i) out[i] = distance(queries[i]);
#endif
  return out;
}

}  // namespace powercrust::mesh::internal
