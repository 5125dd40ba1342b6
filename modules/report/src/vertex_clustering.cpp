// SPDX-License-Identifier: GPL-3.0-or-later
#include "vertex_clustering.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace powercrust::report::internal {
namespace {

struct Grid {
  float min[3];
  double cell;
  std::uint64_t key(const float* p) const {
    std::uint64_t k = 0;
    for (int a = 0; a < 3; ++a) {
      const double i = std::floor((double(p[a]) - min[a]) / cell);
      k = (k << 21) | (std::uint64_t(std::clamp(i, 0.0, 2097151.0)) & 0x1fffff);
    }
    return k;
  }
};

Grid grid_of(const PageMesh& m) {
  Grid g{{INFINITY, INFINITY, INFINITY}, 1};
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    g.min[i % 3] = std::min(g.min[i % 3], m.positions[i]);
  return g;
}

// Mean edge length over (up to) the first 20000 triangles.
double mean_edge(const PageMesh& m) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t t = 0; t < m.triangle_count() && t < 20000; ++t)
    for (int e = 0; e < 3; ++e) {
      const float* a = &m.positions[3 * m.triangles[3 * t + e]];
      const float* b = &m.positions[3 * m.triangles[3 * t + (e + 1) % 3]];
      sum += std::sqrt(double(a[0] - b[0]) * (a[0] - b[0]) + double(a[1] - b[1]) * (a[1] - b[1]) +
                       double(a[2] - b[2]) * (a[2] - b[2]));
      ++n;
    }
  return n == 0 ? 1 : sum / double(n);
}

// Vertex -> cluster index, and the clusters' mean positions and values.
std::vector<std::uint32_t> merge_vertices(const PageMesh& m, const Grid& g, PageMesh& out) {
  std::unordered_map<std::uint64_t, std::uint32_t> cluster_of_cell;
  std::vector<std::uint32_t> cluster(m.vertex_count());
  std::vector<double> sums;  // x y z, then one per value list
  std::vector<std::uint32_t> counts;
  const std::size_t width = 3 + m.values.size();
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const auto [it, added] = cluster_of_cell.emplace(g.key(&m.positions[3 * v]), counts.size());
    if (added) sums.resize(sums.size() + width, 0.0), counts.push_back(0);
    cluster[v] = it->second;
    double* s = &sums[width * it->second];
    for (int a = 0; a < 3; ++a) s[a] += m.positions[3 * v + a];
    for (std::size_t k = 0; k < m.values.size(); ++k)
      s[3 + k] += m.values[k].empty() ? 0.0 : m.values[k][v];
    ++counts[it->second];
  }
  out.values.assign(m.values.size(), {});
  for (std::size_t c = 0; c < counts.size(); ++c) {
    for (int a = 0; a < 3; ++a) out.positions.push_back(float(sums[width * c + a] / counts[c]));
    for (std::size_t k = 0; k < m.values.size(); ++k)
      if (!m.values[k].empty()) out.values[k].push_back(float(sums[width * c + 3 + k] / counts[c]));
  }
  return cluster;
}

PageMesh clustered(const PageMesh& m, const Grid& g) {
  PageMesh out;
  const std::vector<std::uint32_t> cluster = merge_vertices(m, g, out);
  for (std::size_t t = 0; t < m.triangles.size(); t += 3) {
    const std::uint32_t a = cluster[m.triangles[t]], b = cluster[m.triangles[t + 1]],
                        c = cluster[m.triangles[t + 2]];
    if (a != b && b != c && a != c) out.triangles.insert(out.triangles.end(), {a, b, c});
  }
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t e = 0; e < m.edges.size(); e += 2) {
    const std::uint32_t a = cluster[m.edges[e]], b = cluster[m.edges[e + 1]];
    if (a != b && seen.insert((std::uint64_t(std::min(a, b)) << 32) | std::max(a, b)).second)
      out.edges.insert(out.edges.end(), {a, b});
  }
  return out;
}

}  // namespace

bool cluster_vertices(PageMesh& mesh, std::size_t max_triangles) {
  if (mesh.triangle_count() <= max_triangles || max_triangles == 0) return false;
  Grid grid = grid_of(mesh);
  // n triangles of mean edge e cover about 0.43 n e^2, and cells of size h
  // leave about 2 x area / h^2 triangles: h = e sqrt(n / max) to start.
  grid.cell = mean_edge(mesh) * std::sqrt(double(mesh.triangle_count()) / double(max_triangles));
  for (int attempt = 0;; ++attempt) {
    PageMesh thinner = clustered(mesh, grid);
    if (thinner.triangle_count() <= max_triangles || attempt == 8) {
      mesh = std::move(thinner);
      return true;
    }
    grid.cell *= 1.05 * std::sqrt(double(thinner.triangle_count()) / double(max_triangles));
  }
}

}  // namespace powercrust::report::internal
