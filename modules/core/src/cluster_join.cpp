// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <array>
#include <utility>

#include "internal/cluster_join.h"
#include "internal/union_find.h"

namespace powercrust::internal {
namespace {

enum class Role : std::uint8_t { Cluster, Grown, Outside };
using Simplex = std::array<std::int32_t, 4>;  // sorted vertices, then -1

// The faces of one cell that the join adds: those with a cluster vertex and
// no outside vertex.
void add_new_faces(const std::int32_t (&v)[4], const Role (&role)[4], std::vector<Simplex>& out) {
  for (unsigned mask = 1; mask < 16; ++mask) {
    bool has_cluster = false, has_outside = false;
    Simplex s{-1, -1, -1, -1};
    int n = 0;
    for (int i = 0; i < 4; ++i) {
      if (!(mask >> i & 1u)) continue;
      has_cluster |= role[i] == Role::Cluster;
      has_outside |= role[i] == Role::Outside;
      s[n++] = v[i];
    }
    if (!has_cluster || has_outside) continue;
    std::sort(s.begin(), s.begin() + n);
    out.push_back(s);
  }
}

long signed_count(std::vector<Simplex>& simplices) {
  std::sort(simplices.begin(), simplices.end());
  simplices.erase(std::unique(simplices.begin(), simplices.end()), simplices.end());
  long euler = 0;
  for (const Simplex& s : simplices) {
    const auto dimension = std::count_if(s.begin(), s.end(), [](std::int32_t x) { return x >= 0; }) - 1;
    euler += dimension % 2 == 0 ? 1 : -1;
  }
  return euler;
}

std::size_t count_parts(std::vector<std::int32_t> vertices,
                        const std::vector<std::pair<std::int32_t, std::int32_t>>& edges) {
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  auto local = [&](std::int32_t x) {
    return static_cast<std::uint32_t>(std::lower_bound(vertices.begin(), vertices.end(), x) -
                                      vertices.begin());
  };
  UnionFind parts(vertices.size());
  for (const auto& [a, b] : edges) parts.unite(local(a), local(b));
  std::size_t count = 0;
  for (std::uint32_t i = 0; i < vertices.size(); ++i) count += parts.find(i) == i;
  return count;
}

}  // namespace

ClusterJoin cluster_join(const PowerDiagram& diagram, const Stars& stars, std::int32_t infinite,
                         const std::vector<std::int32_t>& cluster,
                         const std::vector<std::uint8_t>& grown) {
  std::vector<std::int32_t> cells;
  for (std::int32_t v : cluster) stars.for_cells(v, [&](std::int32_t c) { cells.push_back(c); });
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());

  ClusterJoin join;
  std::vector<Simplex> added;
  std::vector<std::int32_t> outside;
  std::vector<std::pair<std::int32_t, std::int32_t>> outside_edges;
  for (std::int32_t c : cells) {
    std::int32_t v[4];
    Role role[4];
    for (int i = 0; i < 4; ++i) {
      v[i] = vertex_id(diagram.cell_poles[c][i], infinite);
      role[i] = std::binary_search(cluster.begin(), cluster.end(), v[i]) ? Role::Cluster
                : grown[v[i]]                                            ? Role::Grown
                                                                         : Role::Outside;
      if (role[i] == Role::Grown) join.grown_neighbours.push_back(v[i]);
      if (role[i] != Role::Outside) continue;
      outside.push_back(v[i]);
      for (int k = 0; k < i; ++k)
        if (role[k] == Role::Outside) outside_edges.emplace_back(v[k], v[i]);
    }
    add_new_faces(v, role, added);
  }
  join.euler_change = signed_count(added);
  std::sort(join.grown_neighbours.begin(), join.grown_neighbours.end());
  join.grown_neighbours.erase(std::unique(join.grown_neighbours.begin(), join.grown_neighbours.end()),
                              join.grown_neighbours.end());
  join.outside_parts = count_parts(std::move(outside), outside_edges);
  return join;
}

}  // namespace powercrust::internal
