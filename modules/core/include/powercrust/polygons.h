// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <vector>

namespace powercrust {

// A list of polygons with any number of corners, stored flat: polygon f has
// the vertex indices indices[offsets[f] .. offsets[f + 1]).
struct Polygons {
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> indices;

  std::size_t size() const { return offsets.size() - 1; }
  bool empty() const { return size() == 0; }
  std::uint32_t degree(std::size_t f) const { return offsets[f + 1] - offsets[f]; }
  const std::uint32_t* begin(std::size_t f) const { return indices.data() + offsets[f]; }
  const std::uint32_t* end(std::size_t f) const { return indices.data() + offsets[f + 1]; }

  void add(const std::uint32_t* first, const std::uint32_t* last) {
    indices.insert(indices.end(), first, last);
    offsets.push_back(static_cast<std::uint32_t>(indices.size()));
  }
  void clear() {
    offsets.assign(1, 0);
    indices.clear();
  }
};

}  // namespace powercrust
