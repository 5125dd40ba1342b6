// SPDX-License-Identifier: GPL-3.0-or-later
// Where the handles the solid keeps are (not in the paper): persistence of
// the union of same-label power cells, grown in order of decreasing ball
// size, the filtration that the thin-handle removal cuts (see
// thin_handle_removal.cpp). The union of a set of cells has the homotopy
// type of the regular triangulation's full subcomplex on them (nerve
// theorem), so the first persistent homology of that subcomplex, with each
// simplex entering with its last vertex, tells every loop's birth: the cell
// whose addition closes it, which is the smallest ball along the loop's
// best representative. The classes that never die are the solid's handles
// (inner side) and tunnels (outer side, the outside's infinite vertex
// first); a genus-g surface bounding one piece without voids has g of each.
// GUDHI's persistent cohomology does the counting (Z/2 coefficients; the
// triangles are the top dimension: H1 needs no more).
#include <algorithm>
#include <array>
#include <limits>

#include <iostream>  // GUDHI 3.7 uses std::cout without including it

#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_invoke.h>
#endif

#include "internal/handle_locations.h"

namespace powercrust::internal {
namespace {

// Vertices are numbered by their rank in the growth (contiguous, and each
// vertex's filtration value is its number): GUDHI's fast layout.
struct RankedOptions : Gudhi::Simplex_tree_options_full_featured {
  static const bool contiguous_vertices = true;
};
using SimplexTree = Gudhi::Simplex_tree<RankedOptions>;
using Cohomology = Gudhi::persistent_cohomology::Persistent_cohomology<
    SimplexTree, Gudhi::persistent_cohomology::Field_Zp>;

class SideComplex {
 public:
  SideComplex(const PowerDiagram& pd, const LabeledBalls& balls, PoleLabel side)
      : pd_(pd), balls_(balls), side_(side),
        infinite_(static_cast<std::int32_t>(balls.centers.size())),
        rank_(balls.centers.size() + 1, kAbsent) {
    rank_vertices();
  }

  std::vector<HandleSite> essential_loops() {
    SimplexTree tree;
    for (std::int32_t k = 0; k < static_cast<std::int32_t>(ball_.size()); ++k)
      tree.insert_simplex({k}, k);
    insert_edges(tree);
    insert_triangles(tree);
    // Even with no triangle (a ring of balls, as in a thinned torus): edges
    // create loops only below the top dimension.
    tree.set_dimension(2);
    tree.initialize_filtration();
    Cohomology cohomology(tree);
    cohomology.init_coefficients(2);
    cohomology.compute_persistent_cohomology();
    std::vector<HandleSite> sites;
    for (const auto& interval : cohomology.get_persistent_pairs()) {
      const auto birth = std::get<0>(interval);
      if (tree.dimension(birth) != 1 || std::get<1>(interval) != tree.null_simplex()) continue;
      // The loop closes with the edge's later end: the smaller ball.
      sites.push_back(site_of(ball_[static_cast<std::size_t>(tree.filtration(birth))]));
    }
    return sites;
  }

 private:
  static constexpr std::int32_t kAbsent = -1;

  PoleLabel label(std::int32_t v) const {
    return v == infinite_ ? PoleLabel::Outer : balls_.labels[v];
  }

  double size(std::int32_t v) const {
    if (v == infinite_) return std::numeric_limits<double>::infinity();
    const double s = balls_.spacing[v];
    return s > 0 ? balls_.radii[v] / s : std::numeric_limits<double>::infinity();
  }

  // Rank in the growth: 0 for the largest ball; ties keep index order, as
  // the handle removal's growth does.
  void rank_vertices() {
    for (std::int32_t v = 0; v <= infinite_; ++v)
      if (label(v) == side_ && (v == infinite_ || !pd_.hidden[v])) ball_.push_back(v);
    std::stable_sort(ball_.begin(), ball_.end(),
                     [&](std::int32_t a, std::int32_t b) { return size(a) > size(b); });
    for (std::size_t k = 0; k < ball_.size(); ++k) rank_[ball_[k]] = static_cast<std::int32_t>(k);
  }

  std::int32_t rank(std::int32_t v) const { return rank_[v == kInfinite ? infinite_ : v]; }

  void insert_edges(SimplexTree& tree) const {
    for (const PowerDiagram::Edge& e : pd_.edges) insert<2>(tree, {rank(e.a), rank(e.b)});
    if (rank_[infinite_] == kAbsent) return;
    for (std::int32_t v = 0; v < infinite_; ++v)
      if (pd_.on_hull[v]) insert<2>(tree, {rank(v), rank_[infinite_]});
  }

  // Each triangle once: from the cell of lower index on either side.
  void insert_triangles(SimplexTree& tree) const {
    for (std::size_t c = 0; c < pd_.cell_poles.size(); ++c)
      for (int i = 0; i < 4; ++i) {
        if (static_cast<std::size_t>(pd_.cell_neighbors[c][i]) < c) continue;
        const auto& v = pd_.cell_poles[c];
        const int a = (i + 1) % 4, b = (i + 2) % 4, d = (i + 3) % 4;
        insert<3>(tree, {rank(v[a]), rank(v[b]), rank(v[d])});
      }
  }

  // A simplex of the side's full subcomplex enters with its last vertex.
  template <std::size_t N>
  static void insert(SimplexTree& tree, std::array<std::int32_t, N> simplex) {
    for (std::int32_t k : simplex)
      if (k == kAbsent) return;
    const std::int32_t entry = *std::max_element(simplex.begin(), simplex.end());
    tree.insert_simplex(simplex, entry);
  }

  HandleSite site_of(std::int32_t ball) const {
    HandleSite s;
    s.kind = side_ == PoleLabel::Inner ? HandleSite::Kind::Bridge : HandleSite::Kind::Tunnel;
    s.pole = static_cast<Index>(ball);
    s.center = balls_.centers[ball];
    s.radius = balls_.radii[ball];
    s.size = size(ball);
    return s;
  }

  const PowerDiagram& pd_;
  const LabeledBalls& balls_;
  const PoleLabel side_;
  const std::int32_t infinite_;
  std::vector<std::int32_t> rank_;  // per ball (the infinite vertex last)
  std::vector<std::int32_t> ball_;  // per rank
};

// A cell can close several loops at once (a ball where a ring of handles
// meets): one site, its loops counted. Thinnest first, ties by pole, so
// that a ball's sites are neighbours.
std::vector<HandleSite> one_per_ball(std::vector<HandleSite> sites) {
  std::stable_sort(sites.begin(), sites.end(), [](const HandleSite& a, const HandleSite& b) {
    return a.size != b.size ? a.size < b.size : a.pole < b.pole;
  });
  std::vector<HandleSite> merged;
  for (const HandleSite& s : sites) {
    if (!merged.empty() && merged.back().pole == s.pole) ++merged.back().loops;
    else merged.push_back(s);
  }
  return merged;
}

}  // namespace

// The two sides are independent: one on each core where there are two.
std::vector<HandleSite> locate_handles(const PowerDiagram& diagram, const LabeledBalls& balls) {
  std::vector<HandleSite> sites, tunnels;
  auto bridges_side = [&] { sites = SideComplex(diagram, balls, PoleLabel::Inner).essential_loops(); };
  auto tunnels_side = [&] { tunnels = SideComplex(diagram, balls, PoleLabel::Outer).essential_loops(); };
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_invoke(bridges_side, tunnels_side);
#else
  bridges_side();
  tunnels_side();
#endif
  sites.insert(sites.end(), tunnels.begin(), tunnels.end());
  return one_per_ball(std::move(sites));
}

}  // namespace powercrust::internal
