// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Walking around an edge of the regular triangulation without CGAL. For a
// positively oriented cell (a, b, c, d), seen from b the wedge of the cell
// runs counter-clockwise from c to d, so the next cell counter-clockwise is
// the one across the face opposite c. Which of the two other vertices plays
// c follows from the parity of the permutation taking the cell's own vertex
// order to (a, b, c, d).

namespace powercrust::internal {

namespace detail {
inline int local_index(const std::array<std::int32_t, 4>& v, std::int32_t pole) {
  for (int i = 0; i < 4; ++i)
    if (v[i] == pole) return i;
  return -1;
}

inline bool is_even_permutation(int i, int j, int k, int l) {
  const int p[4] = {i, j, k, l};
  int inversions = 0;
  for (int x = 0; x < 4; ++x)
    for (int y = x + 1; y < 4; ++y) inversions += p[x] > p[y];
  return inversions % 2 == 0;
}

// The local index of the vertex whose opposite face leads counter-clockwise.
inline int ccw_exit(int ia, int ib) {
  int k = -1, l = -1;
  for (int i = 0; i < 4; ++i) {
    if (i == ia || i == ib) continue;
    (k < 0 ? k : l) = i;
  }
  return is_even_permutation(ia, ib, k, l) ? k : l;
}
}  // namespace detail

template <class Visit>
void circulate_edge(const PowerDiagram& pd, std::int32_t a, std::int32_t b, std::int32_t start,
                    Visit&& visit) {
  std::int32_t cell = start;
  do {
    visit(cell);
    const auto& v = pd.cell_poles[cell];
    const int exit = detail::ccw_exit(detail::local_index(v, a), detail::local_index(v, b));
    cell = pd.cell_neighbors[cell][exit];
  } while (cell != start);
}

}  // namespace powercrust::internal
