// SPDX-License-Identifier: GPL-3.0-or-later
// Spurious handles of any length (not in the paper), by persistence of the
// union of same-label power cells grown in order of decreasing ball size.
//
// The union of the cells of a set S of poles has the topology of the
// regular triangulation's subcomplex spanned by S (nerve theorem). Adding
// one cell v to S joins it to the parts of S its link touches: by
// Mayer-Vietoris, the union gains (parts of the link in S) - (components of
// S they belong to) independent loops. Growing S by radius / local spacing,
// largest first, a loop is born at the cell that closes it, and that cell's
// size is the loop's thinnest cut: no cycle of the class avoids balls that
// small. A handle of the shape is spanned by large balls; a scan's spurious
// bridge or tunnel closes only through balls about one sample spacing
// across. So a cell that would close a loop and is smaller than
// size_factor spacings is kept out (relabeled), and the growth goes on
// without it; later, smaller cells that close the same loop are kept out
// too. Some loops the growth sees die again later (a later cell fills
// them); a cell kept out for such a loop closes nothing in the finished
// set, and is let back in.
//
// Inner cells give the solid's bridges, outer cells (with the outside, the
// infinite vertex, first) its tunnels.
#include <algorithm>
#include <limits>

#include "internal/cluster_join.h"
#include "internal/intentional_holes.h"
#include "internal/power_diagram_stars.h"
#include "internal/progress_ticker.h"
#include "internal/thin_handle_removal.h"
#include "internal/union_find.h"

namespace powercrust::internal {
namespace {

class LoopFreeGrowth {
 public:
  LoopFreeGrowth(const PoleSet& poles, const PowerDiagram& pd, const Stars& stars,
                 const std::vector<double>& spacing, std::vector<PoleLabel>& labels)
      : poles_(poles), pd_(pd), stars_(stars), spacing_(spacing), labels_(labels),
        infinite_(static_cast<std::int32_t>(poles.size())), member_(poles.size() + 1, 0),
        parts_(poles.size() + 1) {}

  // Grows the cells of label `side`; returns the cells kept out.
  // Cells in `settled` are never kept out: the outer growth must not
  // fill back what the inner growth cut.
  std::vector<std::int32_t> run(PoleLabel side, double factor, ProgressTicker& ticker,
                                const std::vector<std::int32_t>& settled = {}) {
    std::vector<std::uint8_t> fixed(member_.size(), 0);
    for (std::int32_t v : settled) fixed[v] = 1;
    std::vector<std::int32_t> kept_out;
    for (std::int32_t v : growth_order(side)) {
      ticker.step();
      if (!fixed[v] && can_keep_out(v, factor) && closes_loop(v)) kept_out.push_back(v);
      else join(v);
    }
    let_back_in(kept_out);
    return kept_out;
  }

 private:
  PoleLabel label(std::int32_t v) const { return v == infinite_ ? PoleLabel::Outer : labels_[v]; }

  double size(std::int32_t v) const {
    if (v == infinite_) return std::numeric_limits<double>::infinity();
    return spacing_[v] > 0 ? poles_.radii[v] / spacing_[v]
                           : std::numeric_limits<double>::infinity();
  }

  bool can_keep_out(std::int32_t v, double factor) const {
    return v != infinite_ && !pd_.on_hull[v] && !poles_.touches_box[v] && size(v) < factor;
  }

  std::vector<std::int32_t> growth_order(PoleLabel side) const {
    std::vector<std::int32_t> order;
    for (std::int32_t v = 0; v <= infinite_; ++v)
      if (label(v) == side && (v == infinite_ || !pd_.hidden[v])) order.push_back(v);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::int32_t a, std::int32_t b) { return size(a) > size(b); });
    return order;
  }

  // The link vertices of v already grown, sorted.
  std::vector<std::int32_t> grown_link(std::int32_t v) const {
    std::vector<std::int32_t> link;
    stars_.for_cells(v, [&](std::int32_t c) {
      for (std::int32_t u0 : pd_.cell_poles[c]) {
        const std::int32_t u = vertex_id(u0, infinite_);
        if (u != v && member_[u]) link.push_back(u);
      }
    });
    std::sort(link.begin(), link.end());
    link.erase(std::unique(link.begin(), link.end()), link.end());
    return link;
  }

  // Would adding v surely make a new loop? Its grown link must fall into
  // parts that are all discs (Euler characteristic 1: nothing of S's own
  // loops is filled, and the rest of the link stays one piece, so no cavity
  // appears either), two of them in one component of the grown set. A link
  // in stripes (a disc and an annulus, say), common in noise, may make and
  // fill a loop at once: such a cell is never kept out, so the inner and the
  // outer growth cannot undo each other.
  bool closes_loop(std::int32_t v) {
    const std::vector<std::int32_t> link = grown_link(v);
    if (link.size() < 2) return false;
    auto local = [&](std::int32_t u) {
      if (!member_[u]) return UINT32_MAX;
      return static_cast<std::uint32_t>(std::lower_bound(link.begin(), link.end(), u) -
                                        link.begin());
    };
    // The link triangle of each cell around v, in local indices (UINT32_MAX
    // for a vertex not grown).
    auto for_triangles = [&](auto&& visit) {
      stars_.for_cells(v, [&](std::int32_t c) {
        std::uint32_t t[3];
        int n = 0;
        for (std::int32_t u0 : pd_.cell_poles[c])
          if (vertex_id(u0, infinite_) != v) t[n++] = local(vertex_id(u0, infinite_));
        visit(t);
      });
    };
    UnionFind link_parts(link.size());
    for_triangles([&](const std::uint32_t* t) {
      for (int i = 0; i < 3; ++i)
        if (t[i] != UINT32_MAX && t[(i + 1) % 3] != UINT32_MAX) link_parts.unite(t[i], t[(i + 1) % 3]);
    });
    std::size_t part_count = 0;
    for (std::uint32_t i = 0; i < link.size(); ++i) part_count += link_parts.find(i) == i;
    if (part_count < 2) return false;  // the common case: no loop, nothing more to count
    return all_discs(link.size(), link_parts, for_triangles) &&
           part_count > grown_components(link, link_parts);
  }

  // Does every part of the grown link have Euler characteristic 1?
  template <class ForTriangles>
  static bool all_discs(std::size_t n, UnionFind& link_parts, ForTriangles&& for_triangles) {
    std::vector<std::uint64_t> edges;
    std::vector<long> euler(n, 0);
    for (std::uint32_t i = 0; i < n; ++i) ++euler[link_parts.find(i)];
    for_triangles([&](const std::uint32_t* t) {
      int grown = 0;
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = t[i], b = t[(i + 1) % 3];
        grown += a != UINT32_MAX;
        if (a != UINT32_MAX && b != UINT32_MAX)
          edges.push_back((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b));
      }
      if (grown == 3) ++euler[link_parts.find(t[0])];
    });
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (std::uint64_t e : edges) --euler[link_parts.find(static_cast<std::uint32_t>(e >> 32))];
    for (std::uint32_t i = 0; i < n; ++i)
      if (link_parts.find(i) == i && euler[i] != 1) return false;
    return true;
  }

  // How many components of the grown set the parts of the link touch.
  std::size_t grown_components(const std::vector<std::int32_t>& link, UnionFind& link_parts) {
    std::vector<std::uint32_t> components;
    for (std::uint32_t i = 0; i < link.size(); ++i)
      if (link_parts.find(i) == i) components.push_back(parts_.find(static_cast<std::uint32_t>(link[i])));
    std::sort(components.begin(), components.end());
    return static_cast<std::size_t>(std::unique(components.begin(), components.end()) -
                                    components.begin());
  }

  void join(std::int32_t v) {
    stars_.for_cells(v, [&](std::int32_t c) {
      for (std::int32_t u0 : pd_.cell_poles[c]) {
        const std::int32_t u = vertex_id(u0, infinite_);
        if (u != v && member_[u])
          parts_.unite(static_cast<std::uint32_t>(v), static_cast<std::uint32_t>(u));
      }
    });
    member_[v] = 1;
  }

  // Cells kept out for loops that a later cell filled close nothing now.
  // One at a time is not enough: in a sheet of cells near the size limit,
  // a small cell closes a ring around a smaller one, which then closes a
  // ring around the first; each alone closes a loop, together they fill a
  // disc. So clusters of kept-out cells are then tried whole.
  void let_back_in(std::vector<std::int32_t>& kept_out) {
    do {
      while (let_back_singles(kept_out)) {
      }
    } while (let_back_clusters(kept_out));
  }

  bool let_back_singles(std::vector<std::int32_t>& kept_out) {
    std::vector<std::int32_t> still_out;
    for (std::int32_t v : kept_out) {
      if (closes_loop(v)) still_out.push_back(v);
      else join(v);
    }
    const bool changed = still_out.size() < kept_out.size();
    kept_out.swap(still_out);
    return changed;
  }

  bool let_back_clusters(std::vector<std::int32_t>& kept_out) {
    std::vector<std::int32_t> still_out;
    for (const std::vector<std::int32_t>& cluster : clusters_of(kept_out)) {
      if (cluster.size() > 1 && most_loops_made(cluster) <= 0) {
        for (std::int32_t v : cluster) join(v);
      } else {
        still_out.insert(still_out.end(), cluster.begin(), cluster.end());
      }
    }
    const bool changed = still_out.size() < kept_out.size();
    kept_out.swap(still_out);
    return changed;
  }

  // The kept-out cells in groups joined by edges of the triangulation, each
  // sorted.
  std::vector<std::vector<std::int32_t>> clusters_of(std::vector<std::int32_t> cells) const {
    std::sort(cells.begin(), cells.end());
    auto local = [&](std::int32_t u) {
      const auto it = std::lower_bound(cells.begin(), cells.end(), u);
      return it != cells.end() && *it == u ? static_cast<std::uint32_t>(it - cells.begin())
                                           : UINT32_MAX;
    };
    UnionFind groups(cells.size());
    for (std::uint32_t i = 0; i < cells.size(); ++i)
      stars_.for_cells(cells[i], [&](std::int32_t c) {
        for (std::int32_t u0 : pd_.cell_poles[c]) {
          const std::uint32_t k = local(vertex_id(u0, infinite_));
          if (k != UINT32_MAX) groups.unite(i, k);
        }
      });
    std::vector<std::vector<std::int32_t>> clusters;
    std::vector<std::uint32_t> slot(cells.size(), UINT32_MAX);
    for (std::uint32_t i = 0; i < cells.size(); ++i) {
      const std::uint32_t root = groups.find(i);
      if (slot[root] == UINT32_MAX) {
        slot[root] = static_cast<std::uint32_t>(clusters.size());
        clusters.emplace_back();
      }
      clusters[slot[root]].push_back(cells[i]);
    }
    return clusters;
  }

  // At most how many loops joining the cluster makes. By Euler, the first
  // Betti number changes by (components) + (cavities) - (Euler
  // characteristic); the cavities grow at most by the outside parts of the
  // cluster's link less one, and drop by one when it has none.
  long most_loops_made(const std::vector<std::int32_t>& cluster) {
    const ClusterJoin j = cluster_join(pd_, stars_, infinite_, cluster, member_);
    std::vector<std::uint32_t> components;
    for (std::int32_t u : j.grown_neighbours)
      components.push_back(parts_.find(static_cast<std::uint32_t>(u)));
    std::sort(components.begin(), components.end());
    const long touched =
        std::unique(components.begin(), components.end()) - components.begin();
    const long cavities = j.outside_parts == 0 ? -1 : static_cast<long>(j.outside_parts) - 1;
    return (1 - touched) + cavities - j.euler_change;
  }

  const PoleSet& poles_;
  const PowerDiagram& pd_;
  const Stars& stars_;
  const std::vector<double>& spacing_;
  std::vector<PoleLabel>& labels_;
  const std::int32_t infinite_;
  std::vector<std::uint8_t> member_;
  UnionFind parts_;
};

std::size_t relabel(const std::vector<std::int32_t>& poles, PoleLabel to,
                    std::vector<PoleLabel>& labels) {
  for (std::int32_t p : poles) labels[p] = to;
  return poles.size();
}

}  // namespace

ThinHandleCounts remove_thin_handles(const PoleSet& poles, const PowerDiagram& pd,
                                     double size_factor, std::vector<PoleLabel>& labels,
                                     const ProgressCallback& progress) {
  ThinHandleCounts counts;
  if (!(size_factor > 0) || poles.size() == 0) return counts;
  const Stars stars = build_stars(pd, static_cast<std::int32_t>(poles.size()));
  const std::vector<double> spacing = pole_spacing(poles);
  ProgressTicker ticker(progress, Phase::Labeling, 0.6, 0.8, poles.size() + 1, kLoopStride);
  const auto bridges =
      LoopFreeGrowth(poles, pd, stars, spacing, labels).run(PoleLabel::Inner, size_factor, ticker);
  counts.bridges_cut = relabel(bridges, PoleLabel::Outer, labels);
  const auto tunnels =
      LoopFreeGrowth(poles, pd, stars, spacing, labels)
          .run(PoleLabel::Outer, size_factor, ticker, bridges);
  counts.tunnels_filled = relabel(tunnels, PoleLabel::Inner, labels);
  return counts;
}

}  // namespace powercrust::internal
