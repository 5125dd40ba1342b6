// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/label_evidence.h"

#include <algorithm>

namespace powercrust::internal {

DeepNeighbors deep_neighbors(const PoleSet& poles, const PowerDiagram& pd, double threshold) {
  std::vector<std::pair<std::int32_t, Evidence>> pairs;
  for (const auto& e : pd.edges) {
    const double r1 = poles.radii[e.a], r2 = poles.radii[e.b];
    const double d2 = (poles.centers[e.a] - poles.centers[e.b]).squaredNorm();
    const double w = std::min(1.0, (r1 * r1 + r2 * r2 - d2) / (2 * r1 * r2));
    if (!(w > threshold)) continue;
    pairs.push_back({e.a, {e.b, w}});
    pairs.push_back({e.b, {e.a, w}});
  }
  DeepNeighbors dn;
  dn.offsets.assign(poles.size() + 1, 0);
  for (const auto& p : pairs) ++dn.offsets[p.first + 1];
  for (std::size_t i = 0; i < poles.size(); ++i) dn.offsets[i + 1] += dn.offsets[i];
  dn.list.resize(pairs.size());
  std::vector<std::size_t> fill(dn.offsets.begin(), dn.offsets.end() - 1);
  for (const auto& p : pairs) dn.list[fill[p.first]++] = p.second;
  return dn;
}

Evidence opposite_pole(const std::vector<Point>& samples, const PoleSet& poles, std::int32_t p,
                       Index sample) {
  const auto& sp = poles.sample_poles[sample];
  const std::int32_t q = sp[0] == p ? sp[1] : sp[0];
  if (q == kNoPole) return {kNoPole, 0.0};
  const Point a = poles.centers[p] - samples[sample], b = poles.centers[q] - samples[sample];
  return {q, std::clamp(-a.dot(b) / (a.norm() * b.norm()), 0.0, 1.0)};
}

}  // namespace powercrust::internal
