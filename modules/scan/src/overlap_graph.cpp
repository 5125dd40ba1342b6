// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/overlap_graph.h"

#include <algorithm>
#include <queue>

#include "scan_threads.h"

namespace powercrust::scan {

OverlapGraph find_overlaps(const ScanGeometry& scans,
                           const std::vector<std::vector<std::size_t>>& samples,
                           const MatchRule& rule, double min_fraction, unsigned threads) {
  const std::size_t n = scans.surfaces.size();
  std::vector<std::vector<std::size_t>> reaches(n);  // reaches[i]: the j that i overlaps
  for_each_index(n, threads, [&](std::size_t i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || samples[i].empty()) continue;
      const double hits = double(find_matches(scans, i, samples[i], {j}, rule).size());
      if (hits >= min_fraction * double(samples[i].size())) reaches[i].push_back(j);
    }
  });
  OverlapGraph graph(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : reaches[i]) {
      graph[i].push_back(j);
      graph[j].push_back(i);
    }
  for (auto& list : graph) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return graph;
}

std::vector<std::size_t> breadth_first_order(const OverlapGraph& graph, std::size_t anchor) {
  std::vector<std::size_t> order;
  std::vector<bool> seen(graph.size(), false);
  auto visit_from = [&](std::size_t start) {
    std::queue<std::size_t> queue;
    queue.push(start);
    seen[start] = true;
    while (!queue.empty()) {
      const std::size_t s = queue.front();
      queue.pop();
      order.push_back(s);
      for (std::size_t t : graph[s])
        if (!seen[t]) seen[t] = true, queue.push(t);
    }
  };
  if (anchor < graph.size()) visit_from(anchor);
  for (std::size_t s = 0; s < graph.size(); ++s)
    if (!seen[s]) visit_from(s);
  return order;
}

std::vector<bool> reachable(const OverlapGraph& graph, std::size_t anchor) {
  std::vector<bool> seen(graph.size(), false);
  if (anchor >= graph.size()) return seen;
  std::vector<std::size_t> reach{anchor};
  seen[anchor] = true;
  for (std::size_t k = 0; k < reach.size(); ++k)
    for (std::size_t t : graph[reach[k]])
      if (!seen[t]) seen[t] = true, reach.push_back(t);
  return seen;
}

bool connected(const OverlapGraph& graph, std::size_t anchor) {
  const std::vector<bool> seen = reachable(graph, anchor);
  return std::all_of(seen.begin(), seen.end(), [](bool b) { return b; });
}

}  // namespace powercrust::scan
