// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The cells around each pole of a regular triangulation (its star), for
// judging a relabeling on the pole's link.
#include <cstdint>
#include <vector>

#include "internal/power_diagram.h"

namespace powercrust::internal {

// Cells per pole (CSR). The infinite vertex is vertex `infinite` (the pole
// count), so a search can go round the outside of the solid like any outer
// pole.
struct Stars {
  std::vector<std::size_t> offsets;
  std::vector<std::int32_t> cells;

  template <class Visit>
  void for_cells(std::int32_t v, Visit&& visit) const {
    for (std::size_t k = offsets[v]; k < offsets[v + 1]; ++k) visit(cells[k]);
  }
};

inline std::int32_t vertex_id(std::int32_t v, std::int32_t infinite) {
  return v == kInfinite ? infinite : v;
}

inline Stars build_stars(const PowerDiagram& pd, std::int32_t infinite) {
  Stars s;
  s.offsets.assign(static_cast<std::size_t>(infinite) + 2, 0);
  for (const auto& c : pd.cell_poles)
    for (std::int32_t v : c) ++s.offsets[vertex_id(v, infinite) + 1];
  for (std::size_t i = 1; i < s.offsets.size(); ++i) s.offsets[i] += s.offsets[i - 1];
  s.cells.resize(s.offsets.back());
  std::vector<std::size_t> fill(s.offsets.begin(), s.offsets.end() - 1);
  for (std::size_t c = 0; c < pd.cell_poles.size(); ++c)
    for (std::int32_t v : pd.cell_poles[c])
      s.cells[fill[vertex_id(v, infinite)]++] = static_cast<std::int32_t>(c);
  return s;
}

}  // namespace powercrust::internal
