// SPDX-License-Identifier: GPL-3.0-or-later
// Small handles. Scans that disagree by a fraction of the sample spacing
// leave, here and there, one outer polar ball between inner ones (a tunnel
// through the solid) or one inner ball joining two parts of the solid (a
// bridge); each adds one to the crust's genus. The union of inner power
// cells has the topology of the regular triangulation's subcomplex spanned
// by inner poles (nerve theorem), so a relabeling is judged on the link of
// the pole, the triangulated sphere of the cells around it: with the inner
// part of the link an annulus, the outer part two discs (or the other way
// round), the flip changes the Euler characteristic by one. A bounded
// search then tells a handle (the two discs meet elsewhere, so the genus
// drops) from a thin wall (they do not: the flip would make a cavity or
// split the solid) and those are left alone.
#include <algorithm>

#include "internal/intentional_holes.h"
#include "internal/power_diagram_stars.h"
#include "internal/small_handle_removal.h"
#include "internal/union_find.h"

namespace powercrust::internal {
namespace {

// The link of one pole split into connected parts of one label each.
struct Link {
  std::vector<std::int32_t> vertices;  // sorted
  std::vector<std::uint32_t> part;     // per vertex: a representative
  int inner_parts = 0, outer_parts = 0;
};

class HandleRemover {
 public:
  HandleRemover(const PoleSet& poles, const PowerDiagram& pd, double factor,
                std::vector<PoleLabel>& labels)
      : poles_(poles), pd_(pd), labels_(labels), infinite_(static_cast<std::int32_t>(poles.size())),
        stars_(build_stars(pd, infinite_)), spacing_(pole_spacing(poles)), factor_(factor),
        stamp_(poles.size() + 1, 0) {}

  HandleRemovalCounts run() {
    std::vector<std::int32_t> work;
    for (std::int32_t p = 0; p < infinite_; ++p)
      if (small_enough(p)) work.push_back(p);
    order_by_size(work);
    for (int round = 0; round < kRounds && !work.empty(); ++round) {
      std::vector<std::int32_t> next;
      for (std::int32_t p : work)
        if (try_flip(p)) add_neighbours(p, next);
      order_by_size(next);
      work.swap(next);
    }
    return counts_;
  }

 private:
  static constexpr int kRounds = 8;
  static constexpr std::size_t kSearchCells = 20000;

  bool inner(std::int32_t v) const { return v != infinite_ && labels_[v] == PoleLabel::Inner; }

  bool small_enough(std::int32_t p) const {
    if (pd_.hidden[p] || pd_.on_hull[p] || poles_.touches_box[p]) return false;
    return poles_.radii[p] <= factor_ * spacing_[p];
  }

  void order_by_size(std::vector<std::int32_t>& v) const {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    std::stable_sort(v.begin(), v.end(), [&](std::int32_t a, std::int32_t b) {
      return poles_.radii[a] * spacing_[b] < poles_.radii[b] * spacing_[a];
    });
  }

  template <class Visit>
  void for_cells(std::int32_t v, Visit&& visit) const {
    stars_.for_cells(v, visit);
  }

  Link link_of(std::int32_t p) const {
    Link link;
    for_cells(p, [&](std::int32_t c) {
      for (std::int32_t v : pd_.cell_poles[c])
        if (vertex_id(v, infinite_) != p) link.vertices.push_back(vertex_id(v, infinite_));
    });
    std::sort(link.vertices.begin(), link.vertices.end());
    link.vertices.erase(std::unique(link.vertices.begin(), link.vertices.end()), link.vertices.end());
    auto local = [&](std::int32_t v) {
      return static_cast<std::uint32_t>(
          std::lower_bound(link.vertices.begin(), link.vertices.end(), v) - link.vertices.begin());
    };
    UnionFind parts(link.vertices.size());
    for_cells(p, [&](std::int32_t c) {
      std::int32_t t[3], n = 0;
      for (std::int32_t v : pd_.cell_poles[c])
        if (vertex_id(v, infinite_) != p) t[n++] = vertex_id(v, infinite_);
      for (int i = 0; i < 3; ++i) {
        const std::int32_t a = t[i], b = t[(i + 1) % 3];
        if (inner(a) == inner(b)) parts.unite(local(a), local(b));
      }
    });
    link.part.resize(link.vertices.size());
    for (std::uint32_t i = 0; i < link.vertices.size(); ++i) {
      link.part[i] = parts.find(i);
      if (link.part[i] == i) ++(inner(link.vertices[i]) ? link.inner_parts : link.outer_parts);
    }
    return link;
  }

  // Do the two parts of the link with p's own label meet without p? A
  // breadth-first search through poles of that label, from one part, that
  // gives up (answers no) after kSearchCells cells.
  bool parts_meet_elsewhere(std::int32_t p, const Link& link) {
    const bool want_inner = labels_[p] == PoleLabel::Inner;
    std::uint32_t first = UINT32_MAX;
    std::vector<std::int32_t> queue;
    ++generation_;
    stamp_[p] = generation_;
    for (std::uint32_t i = 0; i < link.vertices.size(); ++i) {
      if (inner(link.vertices[i]) != want_inner) continue;
      if (first == UINT32_MAX) first = link.part[i];
      if (link.part[i] == first) {
        queue.push_back(link.vertices[i]);
        stamp_[link.vertices[i]] = generation_;
      }
    }
    std::size_t scanned = 0;
    for (std::size_t head = 0; head < queue.size() && scanned < kSearchCells; ++head) {
      bool found = false;
      for_cells(queue[head], [&](std::int32_t c) {
        ++scanned;
        for (std::int32_t v0 : pd_.cell_poles[c]) {
          const std::int32_t v = vertex_id(v0, infinite_);
          if (stamp_[v] == generation_ || inner(v) != want_inner) continue;
          const auto it = std::lower_bound(link.vertices.begin(), link.vertices.end(), v);
          if (it != link.vertices.end() && *it == v) found = true;
          stamp_[v] = generation_;
          queue.push_back(v);
        }
      });
      if (found) return true;
    }
    return false;
  }

  // p is small_enough: run() and add_neighbours() only queue such poles.
  bool try_flip(std::int32_t p) {
    const Link link = link_of(p);
    const bool is_inner = labels_[p] == PoleLabel::Inner;
    const int own = is_inner ? link.inner_parts : link.outer_parts;
    const int other = is_inner ? link.outer_parts : link.inner_parts;
    if (own != 2 || other != 1 || !parts_meet_elsewhere(p, link)) return false;
    labels_[p] = is_inner ? PoleLabel::Outer : PoleLabel::Inner;
    ++(is_inner ? counts_.bridges_cut : counts_.tunnels_filled);
    return true;
  }

  void add_neighbours(std::int32_t p, std::vector<std::int32_t>& out) const {
    for_cells(p, [&](std::int32_t c) {
      for (std::int32_t v : pd_.cell_poles[c])
        if (v != kInfinite && v != p && small_enough(v)) out.push_back(v);
    });
  }

  const PoleSet& poles_;
  const PowerDiagram& pd_;
  std::vector<PoleLabel>& labels_;
  const std::int32_t infinite_;
  const Stars stars_;
  const std::vector<double> spacing_;
  const double factor_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  HandleRemovalCounts counts_;
};

}  // namespace

HandleRemovalCounts remove_small_handles(const PoleSet& poles, const PowerDiagram& diagram,
                                         double size_factor, std::vector<PoleLabel>& labels) {
  if (!(size_factor > 0)) return {};
  return HandleRemover(poles, diagram, size_factor, labels).run();
}

HandleRemovalCounts remove_small_handles(const PoleSet& poles,
                                         const std::vector<std::int32_t>& ball_pole,
                                         const std::vector<double>& ball_radii,
                                         const PowerDiagram& diagram, double size_factor,
                                         std::vector<PoleLabel>& ball_labels) {
  if (!(size_factor > 0)) return {};
  // What the remover reads of a pole: its ball, its samples' spacing.
  PoleSet balls;
  balls.sample_spacing = poles.sample_spacing;
  balls.radii = ball_radii;
  for (const std::int32_t p : ball_pole) {
    balls.centers.push_back(poles.centers[p]);
    balls.touches_box.push_back(poles.touches_box[p]);
    balls.ball_samples.push_back(poles.ball_samples[p]);
  }
  return HandleRemover(balls, diagram, size_factor, ball_labels).run();
}

}  // namespace powercrust::internal
