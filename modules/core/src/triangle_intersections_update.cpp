// SPDX-License-Identifier: GPL-3.0-or-later
// The triangle pairs of a surface after a local change, from those before.
#include <algorithm>
#include <cstring>
#include <limits>

#include "internal/triangle_intersections.h"

namespace powercrust::internal {
namespace {

constexpr Index kNone = std::numeric_limits<Index>::max();

std::uint64_t mixed(std::uint64_t h) {
  h ^= h >> 33, h *= 0xFF51AFD7ED558CCDull, h ^= h >> 33;
  return h;
}

std::uint64_t hash_of(const Point& p) {
  std::uint64_t h = 0;
  for (int k = 0; k < 3; ++k) {
    const double x = p[k] + 0.0;  // -0 and 0 are one coordinate
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    h = mixed(h ^ bits);
  }
  return h;
}

std::uint64_t hash_of(const std::array<Index, 3>& c) {
  return mixed(mixed(mixed(c[0]) ^ c[1]) ^ c[2]);
}

// Items (points or corner triples) by value, each to the first index it
// has in `items`, with a mark where it has more than one: open addressing
// in flat arrays (a node per item took most of the time at a million).
template <class Item>
class UniqueIndex {
 public:
  explicit UniqueIndex(const std::vector<Item>& items) : items_(items) {
    std::size_t size = 16;
    while (size < 2 * items.size()) size *= 2;
    slot_.assign(size, kNone), mask_ = size - 1;
    repeated_.assign(items.size(), 0);
    for (std::size_t i = 0; i < items.size(); ++i) {
      std::size_t s = hash_of(items[i]) & mask_;
      while (slot_[s] != kNone && !(items[slot_[s]] == items[i])) s = (s + 1) & mask_;
      if (slot_[s] == kNone) slot_[s] = Index(i);
      else repeated_[slot_[s]] = 1;
    }
  }
  // The index of the item equal to x, kNone if none or more than one.
  Index find(const Item& x) const {
    for (std::size_t s = hash_of(x) & mask_; slot_[s] != kNone; s = (s + 1) & mask_)
      if (items_[slot_[s]] == x) return repeated_[slot_[s]] ? kNone : slot_[s];
    return kNone;
  }

 private:
  const std::vector<Item>& items_;
  std::vector<Index> slot_;
  std::vector<std::uint8_t> repeated_;
  std::size_t mask_ = 0;
};

// Each corner of `after` to the corner of `before` at its coordinates
// where both are the only ones there; else kNone.
std::vector<Index> same_corners(const std::vector<Point>& before, const std::vector<Point>& after) {
  const UniqueIndex<Point> in_before(before), in_after(after);
  std::vector<Index> same(after.size(), kNone);
  for (std::size_t v = 0; v < after.size(); ++v)
    if (in_after.find(after[v]) == Index(v)) same[v] = in_before.find(after[v]);
  return same;
}

// Each triangle of `after` to the triangle of `before` it is (the same
// corners in the same order; a triangle that occurs twice in either set
// is none).
std::vector<Index> same_triangles(const TriangleSoup& before, const TriangleSoup& after) {
  const std::vector<Index> corner = same_corners(before.vertices, after.vertices);
  std::vector<std::array<Index, 3>> mapped(after.triangles.size());
  for (std::size_t t = 0; t < mapped.size(); ++t)
    for (int k = 0; k < 3; ++k) mapped[t][k] = corner[after.triangles[t][k]];
  const UniqueIndex<std::array<Index, 3>> earlier(before.triangles), now(mapped);
  std::vector<Index> same(after.triangles.size(), kNone);
  for (std::size_t t = 0; t < mapped.size(); ++t) {
    const auto& c = mapped[t];
    if (c[0] == kNone || c[1] == kNone || c[2] == kNone || now.find(c) != Index(t)) continue;
    same[t] = earlier.find(c);
  }
  return same;
}

// The earlier pairs whose two triangles are kept, renumbered.
std::vector<TriangleIndexPair> kept_pairs(const std::vector<TriangleIndexPair>& pairs,
                                          const std::vector<Index>& image) {
  std::vector<TriangleIndexPair> kept;
  for (const auto& [a, b] : pairs)
    if (image[a] != kNone && image[b] != kNone)
      kept.emplace_back(std::min(image[a], image[b]), std::max(image[a], image[b]));
  return kept;
}

std::vector<TriangleIndexPair> merged(std::vector<TriangleIndexPair> a, const std::vector<TriangleIndexPair>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  return a;
}

}  // namespace

TriangleContacts updated_triangle_intersections(const TriangleSoup& before, const TriangleContacts& found_before,
                                                const TriangleSoup& after, double clearance) {
  const std::vector<Index> same = same_triangles(before, after);
  std::vector<Index> image(before.triangles.size(), kNone);
  std::vector<std::uint8_t> changed(after.triangles.size(), 0);
  for (std::size_t t = 0; t < same.size(); ++t) {
    if (same[t] == kNone) changed[t] = 1;
    else image[same[t]] = Index(t);
  }
  TriangleContacts now;
  now.meeting = find_triangle_intersections(after.vertices, after.triangles, &changed, clearance, &now.near);
  now.meeting = merged(kept_pairs(found_before.meeting, image), now.meeting);
  now.near = merged(kept_pairs(found_before.near, image), now.near);
  return now;
}

}  // namespace powercrust::internal
