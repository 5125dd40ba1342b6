// SPDX-License-Identifier: GPL-3.0-or-later
// Which triangles of a surface cross or touch, exactly. The broad phase is
// a grid of cubes on several levels, level k of side h * 2^k: a triangle
// belongs to the finest level whose side exceeds its box's extent, in the
// cell of its box's low corner. Two boxes of that level or finer that
// overlap then have their low corners in the same or neighbouring cells,
// so each pair is looked at once, from one of the two cells.
#include <algorithm>
#include <cmath>
#include <mutex>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include "internal/parallel_blocks.h"
#include "internal/triangle_intersections.h"

namespace powercrust::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;

struct Box {
  std::array<double, 3> lo, hi;
  double extent() const { return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}); }
};

// A triangle's box rounded outwards to float: the broad phase's many
// overlap tests read half the memory, and the check holds no double box per
// triangle (48 bytes; 20k ellipsoid: 3.5 MB of its peak). Every decision of
// the broad phase, a triangle's level and cell as well as the overlap
// tests, is taken on these boxes, so it stays conservative.
struct FloatBox {
  std::array<float, 3> lo, hi;
  bool focus = false;  // pairs without a focus triangle are skipped
  FloatBox() = default;
  explicit FloatBox(const Box& b) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = static_cast<float>(b.lo[k]), hi[k] = static_cast<float>(b.hi[k]);
      if (lo[k] > b.lo[k]) lo[k] = std::nextafter(lo[k], -INFINITY);
      if (hi[k] < b.hi[k]) hi[k] = std::nextafter(hi[k], INFINITY);
    }
  }
  Box wide() const { return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
};

bool overlap(const FloatBox& a, const FloatBox& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] &&
         a.lo[2] <= b.hi[2] && b.lo[2] <= a.hi[2];
}

// A cell key packs the level and three cell coordinates below 2^19: the
// finest side is kept at least 2^-17 of the scene's extent.
constexpr int kCoordinateBits = 19;
constexpr std::int64_t kCoordinateLimit = std::int64_t(1) << kCoordinateBits;
constexpr int kLevels = 24;
using CellCoordinates = std::array<std::int64_t, 3>;

class Grid {
 public:
  Grid(const std::array<double, 3>& origin, double finest_side) : origin_(origin) {
    for (int level = 0; level < kLevels; ++level)
      side_[level] = std::ldexp(finest_side, level), inverse_[level] = 1 / side_[level];
  }
  // A triangle's level has a side longer than its box by a margin, so that
  // two overlapping boxes of that level or finer have their low corners in
  // neighbouring cells despite the rounding of cell().
  int level_of(const Box& box) const {
    const double extent = box.extent();
    int level = 0;
    while (level + 1 < kLevels && side_[level] * (1 - 1e-6) < extent) ++level;
    return level;
  }
  CellCoordinates cell(const std::array<double, 3>& x, int level) const {
    CellCoordinates c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp<std::int64_t>(std::int64_t(std::floor((x[k] - origin_[k]) * inverse_[level])), 0,
                                      kCoordinateLimit - 1);
    return c;
  }
  static std::uint64_t key(int level, const CellCoordinates& c) {
    return std::uint64_t(level) << (3 * kCoordinateBits) | std::uint64_t(c[0]) << (2 * kCoordinateBits) |
           std::uint64_t(c[1]) << kCoordinateBits | std::uint64_t(c[2]);
  }
  static int level_of_key(std::uint64_t key) { return int(key >> (3 * kCoordinateBits)); }

 private:
  std::array<double, 3> origin_;
  std::array<double, kLevels> side_, inverse_;
};

// The 97th percentile of the box extents: nearly all triangles share the
// finest level, and a cell holds a few of them (measured best of 30-99%
// on Berger scans).
Grid make_grid(const std::vector<FloatBox>& boxes, const std::vector<std::uint32_t>& live) {
  Box scene = boxes[live.front()].wide();
  std::vector<double> extents;
  extents.reserve(live.size());
  for (std::uint32_t t : live) {
    const Box b = boxes[t].wide();
    for (int k = 0; k < 3; ++k)
      scene.lo[k] = std::min(scene.lo[k], b.lo[k]), scene.hi[k] = std::max(scene.hi[k], b.hi[k]);
    extents.push_back(b.extent());
  }
  auto nth = extents.begin() + std::ptrdiff_t(extents.size() * 97 / 100);
  std::nth_element(extents.begin(), nth, extents.end());
  double side = std::max(*nth * 1.01, std::ldexp(scene.extent(), 2 - kCoordinateBits));
  return Grid(scene.lo, side > 0 ? side : 1);
}

// How the triangles of a finer level k meet those of a coarser level m:
// as visitors of the coarse cells (one entry per fine triangle), or, when
// the coarse level has few triangles, by each coarse triangle looking up
// the fine cells under its box (about (2^(m-k) + 2)^3 lookups).
struct LevelPlan {
  std::array<std::size_t, kLevels> count{};
  std::array<std::array<bool, kLevels>, kLevels> visit{};  // [k][m]

  explicit LevelPlan(const std::vector<int>& level_of_live) {
    for (int level : level_of_live) ++count[level];
    for (int k = 0; k < kLevels; ++k)
      for (int m = k + 1; m < kLevels; ++m) {
        const double lookups = std::pow(std::ldexp(1.0, m - k) + 2, 3);
        visit[k][m] = count[k] && count[m] && 4.0 * double(count[k]) <= double(count[m]) * lookups;
      }
  }
  bool looks_down(int m, int k) const { return count[k] && count[m] && !visit[k][m]; }
};

// Each triangle is a resident of the cell of its box's low corner on its
// level, and a visitor of that cell on each coarser level in use. Within a
// cell, residents and visitors each by their box's low x (rounded down to
// float, as the broad phase's boxes are), so that a box meets only a window
// of another cell's residents (a third of the box tests on a 300k
// ellipsoid's crust, where every pair of a cell and its neighbours was
// tested).
struct Entry {
  std::uint64_t key;
  std::uint32_t visitor;
  std::uint32_t triangle;
  float low_x;
  bool operator<(const Entry& o) const {
    if (key != o.key) return key < o.key;
    if (visitor != o.visitor) return visitor < o.visitor;
    return low_x != o.low_x ? low_x < o.low_x : triangle < o.triangle;
  }
};

struct Cell {
  std::uint64_t key;
  int level;
  std::array<std::int64_t, 3> coordinates;
  std::uint32_t begin, visitors, end;  // residents [begin, visitors), then visitors
  float widest_x;                      // the largest x extent of its residents' boxes
};

// The occupied cells by key: an open-addressing table, as the neighbour
// lookups are most of the broad phase.
class CellTable {
 public:
  explicit CellTable(const std::vector<Cell>& cells) : cells_(cells) {
    std::size_t size = 16;
    while (size < 2 * cells.size()) size *= 2;
    mask_ = size - 1;
    slot_.assign(size, kEmpty);
    for (std::uint32_t i = 0; i < cells.size(); ++i) {
      std::size_t s = hash(cells[i].key);
      while (slot_[s] != kEmpty) s = (s + 1) & mask_;
      slot_[s] = i;
    }
  }
  const Cell* find(std::uint64_t key) const {
    for (std::size_t s = hash(key);; s = (s + 1) & mask_) {
      if (slot_[s] == kEmpty) return nullptr;
      if (cells_[slot_[s]].key == key) return &cells_[slot_[s]];
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  std::size_t hash(std::uint64_t key) const {
    return std::size_t((key * 0x9E3779B97F4A7C15ull) >> 17) & mask_;
  }
  const std::vector<Cell>& cells_;
  std::vector<std::uint32_t> slot_;
  std::size_t mask_ = 0;
};

std::vector<Entry> grid_entries(const Grid& grid, const std::vector<FloatBox>& boxes,
                                const std::vector<std::uint32_t>& live, const std::vector<int>& level,
                                const LevelPlan& plan) {
  std::vector<Entry> entries;
  entries.reserve(live.size() * 5 / 4);
  for (std::uint32_t t : live) {
    const float low_x = boxes[t].lo[0];
    const std::array<double, 3> low = boxes[t].wide().lo;
    entries.push_back({Grid::key(level[t], grid.cell(low, level[t])), 0, t, low_x});
    for (int coarser = level[t] + 1; coarser < kLevels; ++coarser)
      if (plan.visit[level[t]][coarser])
        entries.push_back({Grid::key(coarser, grid.cell(low, coarser)), 1, t, low_x});
  }
  parallel_sort(entries.begin(), entries.end(), std::less<Entry>());
  return entries;
}

std::vector<Cell> grid_cells(const Grid& grid, const std::vector<Entry>& entries,
                             const std::vector<FloatBox>& float_boxes) {
  std::vector<Cell> cells;
  for (std::uint32_t i = 0; i < entries.size(); ++i) {
    if (i == 0 || entries[i].key != entries[i - 1].key) {
      if (!cells.empty()) cells.back().end = i;
      const int level = Grid::level_of_key(entries[i].key);
      cells.push_back({entries[i].key, level, grid.cell(float_boxes[entries[i].triangle].wide().lo, level), i, i,
                       i, 0.0f});
    }
    if (!entries[i].visitor) {
      const FloatBox& b = float_boxes[entries[i].triangle];
      cells.back().visitors = i + 1;
      // Rounded up: the window may only grow.
      const float extent = std::nextafter(float(double(b.hi[0]) - double(b.lo[0])), INFINITY);
      cells.back().widest_x = std::max(cells.back().widest_x, extent);
    }
  }
  if (!cells.empty()) cells.back().end = std::uint32_t(entries.size());
  return cells;
}

// The sides of a triangle's plane, for several points: CGAL's orientation
// determinant in double (the same expansion, differences from the first
// corner) with the forward error bound of Shewchuk's orient3d (bound A,
// (7 + 56 eps) eps times the permanent, the differences' rounding
// included), and CGAL's exact predicate where that bound leaves the sign
// open. A triangle's pair tests read its plane once instead of building
// the determinant again for every point.
class PlaneSides {
 public:
  PlaneSides(const Point& p, const Point& q, const Point& r) : p_(p), q_(q), r_(r) {
    const Point a = q - p, b = r - p;
    normal_ = a.cross(b);
    permanent_ = Point(std::abs(a.y() * b.z()) + std::abs(a.z() * b.y()),
                       std::abs(a.z() * b.x()) + std::abs(a.x() * b.z()),
                       std::abs(a.x() * b.y()) + std::abs(a.y() * b.x()));
  }
  // What CGAL::orientation(p, q, r, s) returns.
  CGAL::Orientation of(const Point& s) const {
    const Point e = s - p_;
    const double det = normal_.dot(e);
    const double bound = kBound * permanent_.dot(e.cwiseAbs());
    if (bound > kSmallest) {  // far from underflow, where the bound holds
      if (det > bound) return CGAL::POSITIVE;
      if (det < -bound) return CGAL::NEGATIVE;
    }
    return CGAL::orientation(P3(p_.x(), p_.y(), p_.z()), P3(q_.x(), q_.y(), q_.z()),
                             P3(r_.x(), r_.y(), r_.z()), P3(s.x(), s.y(), s.z()));
  }

 private:
  static constexpr double kBound = 1e-15;  // above (7 + 56 * 2^-53) * 2^-53 = 7.8e-16
  static constexpr double kSmallest = 1e-250;
  const Point &p_, &q_, &r_;
  Point normal_, permanent_;
};

class ExactTest {
 public:
  ExactTest(const std::vector<Point>& v, const std::vector<std::array<Index, 3>>& t)
      : vertices_(v), triangles_(t) {}

  P3 point(Index v) const { return {vertices_[v].x(), vertices_[v].y(), vertices_[v].z()}; }

  // Exactly; the double cross product settles all but nearly flat ones
  // (its rounding error is below 1e-15 of the bound used).
  bool degenerate(std::uint32_t t) const {
    const auto& c = triangles_[t];
    const Point &p = vertices_[c[0]], &q = vertices_[c[1]], &r = vertices_[c[2]];
    const Point a = q - p, b = r - p;
    const double size = std::max({p.cwiseAbs().maxCoeff(), q.cwiseAbs().maxCoeff(), r.cwiseAbs().maxCoeff()});
    if (a.cross(b).cwiseAbs().maxCoeff() > 1e-12 * size * (a.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff()))
      return false;
    return CGAL::collinear(point(c[0]), point(c[1]), point(c[2]));
  }

  // As PMP decides it: sharing an edge, the triangles meet elsewhere only
  // if they fold onto each other; sharing a corner, only if the far side
  // of one meets the other.
  bool intersect(std::uint32_t a, std::uint32_t b) const {
    const auto& ta = triangles_[a];
    const auto& tb = triangles_[b];
    int shared = 0, ia = -1, ib = -1;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (ta[i] == tb[j]) ++shared, ia = i, ib = j;
    if (shared == 3) return true;
    if (shared == 2) return folded(ta, tb);
    if (shared == 1) {
      if (off_plane(ta, tb, ib) || off_plane(tb, ta, ia)) return false;
      return CGAL::do_intersect(triangle(ta), segment(tb, ib)) ||
             CGAL::do_intersect(triangle(tb), segment(ta, ia));
    }
    if (off_plane(ta, tb) || off_plane(tb, ta)) return false;
    return CGAL::do_intersect(triangle(ta), triangle(tb));
  }

  enum class Contact { kNone, kMeet, kNear };
  // With a clearance, triangles sharing no corner that do not meet may
  // still be near: closer than the clearance.
  Contact contact(std::uint32_t a, std::uint32_t b, double clearance) const {
    const auto& ta = triangles_[a];
    const auto& tb = triangles_[b];
    const bool share = std::any_of(ta.begin(), ta.end(), [&](Index v) {
      return std::find(tb.begin(), tb.end(), v) != tb.end();
    });
    if (clearance <= 0 || share) return intersect(a, b) ? Contact::kMeet : Contact::kNone;
    if (clear_of_plane(ta, tb, clearance) || clear_of_plane(tb, ta, clearance)) return Contact::kNone;
    if (intersect(a, b)) return Contact::kMeet;
    return widest_gap(corners(ta), corners(tb)).gap < clearance ? Contact::kNear : Contact::kNone;
  }

 private:
  std::array<Point, 3> corners(const std::array<Index, 3>& c) const {
    return {vertices_[c[0]], vertices_[c[1]], vertices_[c[2]]};
  }
  K::Triangle_3 triangle(const std::array<Index, 3>& c) const {
    return {point(c[0]), point(c[1]), point(c[2])};
  }
  K::Segment_3 segment(const std::array<Index, 3>& c, int skipped_corner) const {
    return {point(c[(skipped_corner + 1) % 3]), point(c[(skipped_corner + 2) % 3])};
  }
  // The far corners of u are strictly on one side of t's plane: the two
  // triangles meet in their shared corner only (the common case, and two
  // orientation tests instead of two segment-triangle tests).
  bool off_plane(const std::array<Index, 3>& t, const std::array<Index, 3>& u, int shared_in_u) const {
    const PlaneSides plane = plane_of(t);
    const CGAL::Orientation a = plane.of(vertices_[u[(shared_in_u + 1) % 3]]);
    return a != CGAL::COPLANAR && a == plane.of(vertices_[u[(shared_in_u + 2) % 3]]);
  }
  bool off_plane(const std::array<Index, 3>& t, const std::array<Index, 3>& u) const {
    const PlaneSides plane = plane_of(t);
    const CGAL::Orientation a = plane.of(vertices_[u[0]]);
    return a != CGAL::COPLANAR && a == plane.of(vertices_[u[1]]) && a == plane.of(vertices_[u[2]]);
  }
  PlaneSides plane_of(const std::array<Index, 3>& t) const {
    return PlaneSides(vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
  }
  // All of u farther than the clearance from t's plane, on one side (the
  // rounding of the double test is far below any clearance used).
  bool clear_of_plane(const std::array<Index, 3>& t, const std::array<Index, 3>& u, double clearance) const {
    const Point& p = vertices_[t[0]];
    const Point n = (vertices_[t[1]] - p).cross(vertices_[t[2]] - p);
    const double margin = clearance * n.norm();
    int above = 0, below = 0;
    for (Index v : u) {
      const double s = n.dot(vertices_[v] - p);
      above += s > margin, below += s < -margin;
    }
    return above == 3 || below == 3;
  }
  static Index third(const std::array<Index, 3>& c, const std::array<Index, 3>& other) {
    for (Index v : c)
      if (std::find(other.begin(), other.end(), v) == other.end()) return v;
    return c[0];
  }
  bool folded(const std::array<Index, 3>& ta, const std::array<Index, 3>& tb) const {
    const Index r = third(ta, tb), s = third(tb, ta);
    Index p = 0, q = 0;
    for (int i = 0; i < 3; ++i)
      if (ta[i] == r) p = ta[(i + 1) % 3], q = ta[(i + 2) % 3];
    return PlaneSides(vertices_[p], vertices_[q], vertices_[r]).of(vertices_[s]) == CGAL::COPLANAR &&
           CGAL::coplanar_orientation(point(p), point(q), point(r), point(s)) == CGAL::POSITIVE;
  }

  const std::vector<Point>& vertices_;
  const std::vector<std::array<Index, 3>>& triangles_;
};

// The residents of `cell` whose boxes may meet `box` along x: those with a
// low x from box.lo - the cell's widest extent up to box.hi (that bound
// rounded down, so no box that meets is missed).
template <class Test>
void test_window(const FloatBox& box, std::uint32_t triangle, const Cell& cell,
                 const std::vector<Entry>& entries, Test&& test) {
  const float low = std::nextafter(float(double(box.lo[0]) - double(cell.widest_x)), -INFINITY);
  const auto first = std::partition_point(entries.begin() + cell.begin, entries.begin() + cell.visitors,
                                          [&](const Entry& e) { return e.low_x < low; });
  for (std::uint32_t j = std::uint32_t(first - entries.begin()); j < cell.visitors; ++j) {
    if (entries[j].low_x > box.hi[0]) break;
    test(box, triangle, j);
  }
}

// The cell's pairs: among its residents, its residents with those of the
// 13 neighbours after it, its visitors with the residents of all 27.
template <class Test>
void test_cell(const Cell& cell, const CellTable& table, const std::vector<Entry>& entries,
               const std::vector<FloatBox>& boxes, Test&& test) {
  for (std::uint32_t i = cell.begin; i < cell.visitors; ++i)
    for (std::uint32_t j = i + 1; j < cell.visitors && entries[j].low_x <= boxes[i].hi[0]; ++j)
      test(boxes[i], entries[i].triangle, j);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const CellCoordinates c = {cell.coordinates[0] + dx, cell.coordinates[1] + dy,
                                   cell.coordinates[2] + dz};
        if (std::any_of(c.begin(), c.end(), [](std::int64_t x) { return x < 0 || x >= kCoordinateLimit; }))
          continue;
        const bool forward = dx > 0 || (dx == 0 && (dy > 0 || (dy == 0 && dz > 0)));
        const Cell* other = table.find(Grid::key(cell.level, c));
        if (!other) continue;
        for (std::uint32_t i = forward ? cell.begin : cell.visitors; i < cell.end; ++i)
          test_window(boxes[i], entries[i].triangle, *other, entries, test);
      }
}

// A coarse triangle against the residents of the finer levels it looks
// down on: the cells from one below its box's low corner to its high one.
template <class Test>
void test_from_above(const FloatBox& box, std::uint32_t u, int m, const Grid& grid, const LevelPlan& plan,
                     const CellTable& table, const std::vector<Entry>& entries, Test&& test) {
  const Box box_of_u = box.wide();
  for (int k = 0; k < m; ++k) {
    if (!plan.looks_down(m, k)) continue;
    const CellCoordinates lo = grid.cell(box_of_u.lo, k), hi = grid.cell(box_of_u.hi, k);
    for (std::int64_t x = std::max<std::int64_t>(lo[0] - 1, 0); x <= hi[0]; ++x)
      for (std::int64_t y = std::max<std::int64_t>(lo[1] - 1, 0); y <= hi[1]; ++y)
        for (std::int64_t z = std::max<std::int64_t>(lo[2] - 1, 0); z <= hi[2]; ++z)
          if (const Cell* cell = table.find(Grid::key(k, {x, y, z})))
            test_window(box, u, *cell, entries, test);
  }
}

// The triangles' boxes, grown by half the clearance each (the boxes of
// near triangles overlap), and flagged where the triangle is in focus.
std::vector<FloatBox> triangle_boxes(const std::vector<Point>& vertices,
                                     const std::vector<std::array<Index, 3>>& triangles, double clearance,
                                     const std::vector<std::uint8_t>* focus) {
  std::vector<FloatBox> boxes(triangles.size());
  parallel_range(0, triangles.size(), [&](std::size_t t) {
    Box box;
    for (int k = 0; k < 3; ++k) {
      const auto [lo, hi] = std::minmax({vertices[triangles[t][0]][k], vertices[triangles[t][1]][k],
                                         vertices[triangles[t][2]][k]});
      box.lo[k] = lo - clearance / 2, box.hi[k] = hi + clearance / 2;
    }
    boxes[t] = FloatBox(box);
    boxes[t].focus = !focus || (*focus)[t];
  });
  return boxes;
}

// Of the triangles flagged in `candidate` (all without it), those with an
// area; the others are the pairs (t, t).
std::vector<std::uint32_t> live_triangles(std::size_t count, const ExactTest& exact,
                                          const std::vector<std::uint8_t>* candidate,
                                          std::vector<TriangleIndexPair>& degenerate) {
  std::vector<std::uint8_t> flat(count);
  parallel_range(0, count, [&](std::size_t t) {
    flat[t] = (!candidate || (*candidate)[t]) && exact.degenerate(std::uint32_t(t));
  });
  std::vector<std::uint32_t> live;
  live.reserve(candidate ? 0 : count);
  for (std::uint32_t t = 0; t < count; ++t) {
    if (flat[t]) degenerate.emplace_back(t, t);
    else if (!candidate || (*candidate)[t]) live.push_back(t);
  }
  return live;
}

// With a focus, only the focus triangles and those whose boxes meet a
// focus box take part: the focus is small (what a repair changed), and
// this keeps the check local. Cubes the size of the largest focus box
// (within the box of all focus boxes) hold the focus boxes; another box
// is kept if it meets such a cube, or covers too many to look at.
class FocusCubes {
 public:
  FocusCubes(const std::vector<FloatBox>& boxes, const std::vector<std::uint32_t>& focused)
      : all_(boxes[focused.front()].wide()), grid_(all_.lo, 1) {
    double side = 0;
    for (std::uint32_t t : focused) {
      const Box b = boxes[t].wide();
      for (int k = 0; k < 3; ++k)
        all_.lo[k] = std::min(all_.lo[k], b.lo[k]), all_.hi[k] = std::max(all_.hi[k], b.hi[k]);
      side = std::max(side, b.extent());
    }
    side = std::max(side, all_.extent() * 1e-3);
    grid_ = Grid(all_.lo, side > 0 ? side : 1);
    for (std::uint32_t t : focused) {
      const auto [lo, hi] = range(boxes[t].wide());
      for_each_cube(lo, hi, [&](std::uint64_t key) { cubes_.push_back(key); });
    }
    std::sort(cubes_.begin(), cubes_.end());
  }

  bool near(const Box& b) const {
    for (int k = 0; k < 3; ++k)
      if (b.lo[k] > all_.hi[k] || all_.lo[k] > b.hi[k]) return false;
    const auto [lo, hi] = range(b);
    if ((hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1) > 64) return true;
    bool found = false;
    for_each_cube(lo, hi, [&](std::uint64_t key) {
      found = found || std::binary_search(cubes_.begin(), cubes_.end(), key);
    });
    return found;
  }

 private:
  std::pair<CellCoordinates, CellCoordinates> range(const Box& b) const {
    std::array<double, 3> lo, hi;
    for (int k = 0; k < 3; ++k) lo[k] = std::max(b.lo[k], all_.lo[k]), hi[k] = std::min(b.hi[k], all_.hi[k]);
    return {grid_.cell(lo, 0), grid_.cell(hi, 0)};
  }
  template <class Visit>
  static void for_each_cube(const CellCoordinates& lo, const CellCoordinates& hi, Visit&& visit) {
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) visit(Grid::key(0, {x, y, z}));
  }

  Box all_;
  Grid grid_;
  std::vector<std::uint64_t> cubes_;
};

// The focus triangles with an area, and those of the others whose boxes
// are near theirs (the exact test for an area only on those).
std::vector<std::uint32_t> near_focus(const std::vector<FloatBox>& boxes, const ExactTest& exact,
                                      const std::vector<std::uint8_t>& focus,
                                      std::vector<TriangleIndexPair>& degenerate) {
  const std::vector<std::uint32_t> focused = live_triangles(boxes.size(), exact, &focus, degenerate);
  if (focused.empty()) return focused;
  const FocusCubes cubes(boxes, focused);
  std::vector<std::uint8_t> candidate(boxes.size());
  parallel_range(0, boxes.size(), [&](std::size_t t) { candidate[t] = !focus[t] && cubes.near(boxes[t].wide()); });
  std::vector<TriangleIndexPair> others_flat;  // not in focus: not reported
  std::vector<std::uint32_t> near = live_triangles(boxes.size(), exact, &candidate, others_flat);
  near.insert(near.end(), focused.begin(), focused.end());
  std::sort(near.begin(), near.end());
  return near;
}

// The triangles of a coarse level that look down on a finer one.
std::vector<std::uint32_t> coarse_triangles(const std::vector<std::uint32_t>& live,
                                            const std::vector<int>& level, const LevelPlan& plan) {
  std::vector<std::uint32_t> coarse;
  for (std::uint32_t t : live)
    for (int k = 0; k < level[t]; ++k)
      if (plan.looks_down(level[t], k)) {
        coarse.push_back(t);
        break;
      }
  return coarse;
}

}  // namespace

WidestGap widest_gap(const std::array<Point, 3>& a, const std::array<Point, 3>& b) {
  const std::array<Point, 3> ea{a[1] - a[0], a[2] - a[1], a[0] - a[2]}, eb{b[1] - b[0], b[2] - b[1], b[0] - b[2]};
  const Point na = ea[0].cross(ea[1]), nb = eb[0].cross(eb[1]);
  WidestGap widest;
  const auto consider = [&](const Point& direction) {
    const double length = direction.norm();
    if (!(length > 1e-300)) return;  // parallel edges, or no area: no axis
    const Point u = direction / length;
    const double a0 = u.dot(a[0]), a1 = u.dot(a[1]), a2 = u.dot(a[2]);
    const double b0 = u.dot(b[0]), b1 = u.dot(b[1]), b2 = u.dot(b[2]);
    const double a_low = std::min({a0, a1, a2}), a_high = std::max({a0, a1, a2});
    const double b_low = std::min({b0, b1, b2}), b_high = std::max({b0, b1, b2});
    if (a_low - b_high > widest.gap) widest = {u, a_low - b_high};
    if (b_low - a_high > widest.gap) widest = {-u, b_low - a_high};
  };
  consider(na), consider(nb);
  for (const Point& e : ea)
    for (const Point& f : eb) consider(e.cross(f));
  for (const Point& e : ea) consider(na.cross(e));
  for (const Point& f : eb) consider(nb.cross(f));
  return widest;
}

std::vector<TriangleIndexPair> find_triangle_intersections(
    const std::vector<Point>& vertices, const std::vector<std::array<Index, 3>>& triangles,
    const std::vector<std::uint8_t>* focus, double clearance, std::vector<TriangleIndexPair>* near) {
  if (!near) clearance = 0;
  const ExactTest exact(vertices, triangles);
  std::vector<FloatBox> boxes = triangle_boxes(vertices, triangles, std::max(clearance, 0.0), focus);
  std::vector<TriangleIndexPair> pairs;
  const std::vector<std::uint32_t> live =
      focus ? near_focus(boxes, exact, *focus, pairs) : live_triangles(triangles.size(), exact, nullptr, pairs);
  if (near) near->clear();
  if (live.empty()) return pairs;
  const Grid grid = make_grid(boxes, live);
  std::vector<int> level(triangles.size(), 0), live_levels;
  for (std::uint32_t t : live) live_levels.push_back(level[t] = grid.level_of(boxes[t].wide()));
  const LevelPlan plan(live_levels);
  const std::vector<Entry> entries = grid_entries(grid, boxes, live, level, plan);
  const std::vector<Cell> cells = grid_cells(grid, entries, boxes);
  const CellTable table(cells);
  std::vector<FloatBox> entry_boxes;
  entry_boxes.reserve(entries.size());
  for (const Entry& e : entries) entry_boxes.push_back(boxes[e.triangle]);
  // The coarse triangles keep their boxes; the others' are in entry_boxes.
  const std::vector<std::uint32_t> coarse = coarse_triangles(live, level, plan);
  std::vector<FloatBox> coarse_boxes(coarse.size());
  for (std::size_t i = 0; i < coarse.size(); ++i) coarse_boxes[i] = boxes[coarse[i]];
  boxes = {};
  std::mutex found;
  // Triangle s (with its box) against the triangle of entry j.
  const auto test = [&](const FloatBox& box, std::uint32_t s, std::uint32_t j) {
    const FloatBox& other = entry_boxes[j];
    if (!(box.focus || other.focus) || !overlap(box, other)) return;
    const std::uint32_t t = entries[j].triangle;
    const ExactTest::Contact contact = exact.contact(s, t, clearance);
    if (contact == ExactTest::Contact::kNone) return;
    const std::lock_guard<std::mutex> lock(found);
    (contact == ExactTest::Contact::kMeet ? pairs : *near).emplace_back(std::min(s, t), std::max(s, t));
  };
  parallel_range(0, cells.size(), [&](std::size_t c) { test_cell(cells[c], table, entries, entry_boxes, test); });
  parallel_range(0, coarse.size(), [&](std::size_t i) {
    const std::uint32_t u = coarse[i];
    test_from_above(coarse_boxes[i], u, level[u], grid, plan, table, entries, test);
  });
  std::sort(pairs.begin(), pairs.end());
  if (near) std::sort(near->begin(), near->end());
  return pairs;
}

}  // namespace powercrust::internal
