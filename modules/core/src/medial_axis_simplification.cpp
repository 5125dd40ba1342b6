// SPDX-License-Identifier: GPL-3.0-or-later
// §7.3 medial axis simplification: drop the balls a perturbation of the
// samples by epsilon could make disappear, then the balls that a larger
// neighbour grown by delta already covers.
#include <algorithm>
#include <limits>
#include <numeric>

#include "internal/ball_refinement.h"

namespace powercrust::internal {
namespace {

// The largest distance between two samples on the ball; a ball touching a
// box corner reaches far outside the samples and counts as stable.
double contact_spread(const std::array<std::int32_t, 4>& on_ball, const std::vector<Point>& s) {
  for (std::int32_t v : on_ball)
    if (v == kNoPole) return std::numeric_limits<double>::infinity();
  double spread = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j)
      spread = std::max(spread, (s[on_ball[i]] - s[on_ball[j]]).norm());
  }
  return spread;
}

// Same-label neighbours in the regular triangulation, as CSR.
struct Adjacency {
  std::vector<std::size_t> offsets;
  std::vector<std::int32_t> list;
};

Adjacency same_label_neighbors(const PowerDiagram& pd, const std::vector<PoleLabel>& labels,
                               const std::vector<std::uint8_t>& keep) {
  Adjacency adj;
  adj.offsets.assign(labels.size() + 1, 0);
  auto usable = [&](const PowerDiagram::Edge& e) {
    return keep[e.a] && keep[e.b] && labels[e.a] == labels[e.b];
  };
  for (const auto& e : pd.edges)
    if (usable(e)) ++adj.offsets[e.a + 1], ++adj.offsets[e.b + 1];
  std::partial_sum(adj.offsets.begin(), adj.offsets.end(), adj.offsets.begin());
  adj.list.resize(adj.offsets.back());
  std::vector<std::size_t> fill(adj.offsets.begin(), adj.offsets.end() - 1);
  for (const auto& e : pd.edges)
    if (usable(e)) adj.list[fill[e.a]++] = e.b, adj.list[fill[e.b]++] = e.a;
  return adj;
}

}  // namespace

void remove_unstable_balls(const PoleSet& poles, const std::vector<Point>& samples,
                           double epsilon, std::vector<std::uint8_t>& keep,
                           RefinementCounts& counts) {
  for (std::size_t p = 0; p < poles.size(); ++p)
    if (keep[p] && contact_spread(poles.ball_samples[p], samples) <= epsilon) {
      keep[p] = 0;
      ++counts.unstable;
    }
}

void remove_redundant_balls(const std::vector<Point>& centers, const std::vector<double>& radii,
                            const std::vector<PoleLabel>& labels, const PowerDiagram& pd,
                            double delta, std::vector<std::uint8_t>& keep,
                            RefinementCounts& counts) {
  const Adjacency adj = same_label_neighbors(pd, labels, keep);
  std::vector<std::int32_t> order(radii.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return radii[a] > radii[b]; });
  std::vector<std::int32_t> seen(radii.size(), -1), stack;
  for (const std::int32_t big : order) {
    if (!keep[big]) continue;
    seen[big] = big;
    stack.assign(1, big);
    while (!stack.empty()) {
      const std::int32_t from = stack.back();
      stack.pop_back();
      for (std::size_t k = adj.offsets[from]; k < adj.offsets[from + 1]; ++k) {
        const std::int32_t q = adj.list[k];
        if (!keep[q] || seen[q] == big || radii[q] >= radii[big]) continue;
        seen[q] = big;
        if ((centers[q] - centers[big]).norm() + radii[q] > radii[big] + delta) continue;
        keep[q] = 0;
        ++counts.redundant;
        stack.push_back(q);
      }
    }
  }
}

}  // namespace powercrust::internal
