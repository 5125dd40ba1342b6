// SPDX-License-Identifier: GPL-3.0-or-later
// Redundant poles, removed before the power diagram is built.
//
// On a tube the inner poles are thousands of nearly equal balls along the
// core curve (and the outer poles in a torus's hole thousands of nearly
// equal balls on its axis). Their power cells become thin wedges and bands
// that cross each other, and the regular triangulation and the crust grow
// with the product of the two counts. A ball B goes when a larger kept ball
// A does its job:
//  - B lies inside A grown by kContainmentSlack * r_B. Then the two balls
//    intersect more deeply than any deep-intersection threshold, so the
//    labeling of Fig. 8 would give them the same label, and the union of
//    balls barely changes. (Opposite poles of one surface patch cannot pass:
//    B would have to reach across the surface into A.)
//  - every sample on B's surface is within factor * its nearest-neighbour
//    spacing of A's surface, so the crust still passes that close to every
//    sample B was there for.
// Largest balls first, as in §7.3's redundancy pass; the samples of B are
// handed to A for the labeling's opposite-pole evidence.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "internal/parallel_blocks.h"
#include "internal/pole_thinning.h"
#include "internal/progress_ticker.h"

namespace powercrust::internal {
namespace {

constexpr double kContainmentSlack = 0.2;

// Kept balls bucketed by radius octave (level = binary exponent of the
// radius) and, within a level, by centre in cubes of side
// 4 * kContainmentSlack * 2^level. A ball looks for containers in its own
// octave and the next one, within kContainmentSlack * 2^(level+1) of its
// centre (8 cubes per level). A container farther away or much larger is
// missed, which keeps a ball that could have gone, never the reverse. So
// is any but the kTriesPerCube most recently kept (the smallest) balls of a
// cube: far outside a convex surface, thousands of huge outer balls share
// one cube without any containing another.
class KeptBallGrid {
 public:
  static constexpr int kTriesPerCube = 16;

  explicit KeptBallGrid(std::size_t capacity) : next_(capacity, -1) {}

  void insert(std::int32_t ball, const Point& c, double radius) {
    const int level = std::ilogb(radius);
    std::int32_t& head = heads_.slot(cell_key(level, c, Eigen::Vector3d::Zero()));
    next_[ball] = head;
    head = ball;
  }

  template <class Accept>  // Accept(ball) -> true: stop, that ball
  std::int32_t find(const Point& c, double radius, Accept&& accept) const {
    const int level = std::ilogb(radius);
    const double reach = kContainmentSlack * std::ldexp(2.0, level);
    for (int l = level; l <= level + 1; ++l)
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d offset((corner & 1) ? reach : -reach, (corner & 2) ? reach : -reach,
                                     (corner & 4) ? reach : -reach);
        int tried = 0;
        for (std::int32_t b = heads_.find(cell_key(l, c, offset)); b >= 0 && tried < kTriesPerCube; b = next_[b], ++tried)
          if (accept(b)) return b;
      }
    return -1;
  }

 private:
  struct Key {
    std::int64_t i, j, k;
    int level;
    bool operator==(const Key& o) const {
      return i == o.i && j == o.j && k == o.k && level == o.level;
    }
  };
  static std::size_t hash(const Key& key) {
    std::uint64_t h = static_cast<std::uint64_t>(key.level) * 0x9E3779B97F4A7C15ull;
    for (std::int64_t v : {key.i, key.j, key.k})
      h = (h ^ static_cast<std::uint64_t>(v)) * 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
  // Cube -> the most recently kept ball in it (-1: none), open addressing
  // with linear probing: a lookup is one or two cache lines, where a node
  // map's was a pointer chase (most lookups find nothing).
  class CubeHeads {
   public:
    CubeHeads() : slots_(1024) {}
    std::int32_t find(const Key& key) const {
      for (std::size_t i = hash(key) & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
        if (slots_[i].head < 0) return -1;
        if (slots_[i].key == key) return slots_[i].head;
      }
    }
    std::int32_t& slot(const Key& key) {
      if (2 * (used_ + 1) > slots_.size()) grow();
      Slot& s = probe(slots_, key);
      if (s.head < 0) s.key = key, ++used_;
      return s.head;  // -1 for a fresh cube: the ball's next
    }

   private:
    struct Slot {
      Key key{};
      std::int32_t head = -1;
    };
    static Slot& probe(std::vector<Slot>& slots, const Key& key) {
      for (std::size_t i = hash(key) & (slots.size() - 1);; i = (i + 1) & (slots.size() - 1))
        if (slots[i].head < 0 || slots[i].key == key) return slots[i];
    }
    void grow() {
      std::vector<Slot> bigger(2 * slots_.size());
      for (const Slot& s : slots_)
        if (s.head >= 0) probe(bigger, s.key) = s;
      slots_.swap(bigger);
    }
    std::vector<Slot> slots_;
    std::size_t used_ = 0;
  };
  // The cube of `level` holding c + offset; `offset` picks one of the 8
  // cubes (side 2 * reach) that together cover the query's reach.
  static Key cell_key(int level, const Point& c, const Eigen::Vector3d& offset) {
    const double side = 4 * kContainmentSlack * std::ldexp(1.0, level);
    auto index = [side](double x) {
      return static_cast<std::int64_t>(std::clamp(std::floor(x / side), -4e18, 4e18));
    };
    return {index(c.x() + offset.x()), index(c.y() + offset.y()), index(c.z() + offset.z()),
            level};
  }
  CubeHeads heads_;
  std::vector<std::int32_t> next_;
};

struct ThinningTest {
  const PoleSet& poles;
  const std::vector<Point>& samples;
  double factor;

  // How far ball b may reach outside a ball that stands in for it. (Huge
  // balls touching a box corner get the same slack: where one pokes out
  // past a concave edge, the crust may get a bridge one ball thick, which
  // small_handle_removal takes away; measured on a 100k cylinder on a cube.)
  double slack(std::int32_t b) const { return kContainmentSlack * poles.radii[b]; }

  // Can kept ball a stand in for ball b, given b's slack?
  bool covers(std::int32_t a, std::int32_t b, double slack_b) const {
    // A ball touching a box corner is the labeling's evidence for "outer"
    // (Fig. 8): only another such ball may stand in for it.
    if (poles.touches_box[b] && !poles.touches_box[a]) return false;
    const Point& ca = poles.centers[a];
    const double ra = poles.radii[a];
    if ((ca - poles.centers[b]).norm() + poles.radii[b] > ra + slack_b) return false;
    for (std::int32_t s : poles.ball_samples[b]) {
      if (s == kNoPole) continue;
      const double gap = (samples[s] - ca).norm() - ra;
      if (gap > factor * poles.sample_spacing[s]) return false;
    }
    return true;
  }
};

// The poles by decreasing radius, equal radii by index: the order of a
// stable sort by radius, from a sort of (radius, index) keys, which reads
// its keys in place where the stable sort's comparisons looked up radii
// all over memory (2M poles: 0.37 s before). The keys are distinct, so the
// parallel sort gives the same order on any number of threads; it reports
// before and after (2M poles sort in about 0.2 s on one thread).
std::vector<std::int32_t> largest_first(const std::vector<double>& radii,
                                        const ProgressCallback& progress) {
  struct Key {
    double radius;
    std::int32_t pole;
  };
  std::vector<Key> keys(radii.size());
  for (std::size_t p = 0; p < radii.size(); ++p)  // NaN last: a strict weak order
    keys[p] = {std::isnan(radii[p]) ? -HUGE_VAL : radii[p], static_cast<std::int32_t>(p)};
  if (progress) progress(Phase::Poles, 0.91);
  const auto larger = [](const Key& a, const Key& b) {
    return a.radius > b.radius || (a.radius == b.radius && a.pole < b.pole);
  };
  parallel_sort(keys.begin(), keys.end(), larger);
  if (progress) progress(Phase::Poles, 0.91);
  std::vector<std::int32_t> order(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) order[k] = keys[k].pole;
  return order;
}

// Per pole: itself if kept, else the kept pole that stands in for it.
std::vector<std::int32_t> find_containers(const PoleSet& poles, const std::vector<Point>& samples,
                                          double factor, const ProgressCallback& progress) {
  const std::size_t n = poles.size();
  const std::vector<std::int32_t> order = largest_first(poles.radii, progress);
  if (progress) progress(Phase::Poles, 0.92);
  ProgressTicker ticker(progress, Phase::Poles, 0.92, 0.98, n, kLoopStride);
  const ThinningTest test{poles, samples, factor};
  KeptBallGrid grid(n);
  std::vector<std::int32_t> container(n, -1);  // -1: not processed yet
  // The poles of the samples on p's surface, or the balls standing in for
  // them: where a huge outer ball of a convex region finds its container,
  // which the grid's capped cubes miss.
  auto from_neighbours = [&](std::int32_t p, double slack) {
    for (std::int32_t s : poles.ball_samples[p]) {
      if (s == kNoPole) continue;
      for (std::int32_t q : poles.sample_poles[s]) {
        if (q == kNoPole || q == p || container[q] < 0) continue;
        const std::int32_t a = container[q];
        if (poles.radii[a] >= poles.radii[p] && test.covers(a, p, slack)) return a;
      }
    }
    return std::int32_t{-1};
  };
  for (std::int32_t p : order) {
    ticker.step();
    const double r = poles.radii[p];
    if (!(r > 0) || !std::isfinite(r)) {
      container[p] = p;  // kept, and never a container
      continue;
    }
    const double slack = test.slack(p);
    std::int32_t q = from_neighbours(p, slack);
    if (q < 0)
      q = grid.find(poles.centers[p], r, [&](std::int32_t a) { return test.covers(a, p, slack); });
    container[p] = q >= 0 ? q : p;
    if (q < 0) grid.insert(p, poles.centers[p], r);
  }
  return container;
}

}  // namespace

std::size_t thin_contained_poles(PoleSet& poles, const std::vector<Point>& samples,
                                 double factor, const ProgressCallback& progress) {
  if (factor <= 0 || poles.size() == 0) return 0;
  const std::vector<std::int32_t> container = find_containers(poles, samples, factor, progress);
  std::vector<std::int32_t> new_index(poles.size(), kNoPole);
  std::size_t kept = 0;
  for (std::size_t p = 0; p < poles.size(); ++p)
    if (container[p] == static_cast<std::int32_t>(p)) {
      new_index[p] = static_cast<std::int32_t>(kept);
      poles.centers[kept] = poles.centers[p];
      poles.radii[kept] = poles.radii[p];
      poles.touches_box[kept] = poles.touches_box[p];
      poles.ball_samples[kept] = poles.ball_samples[p];
      ++kept;
    }
  const std::size_t dropped = poles.size() - kept;
  poles.centers.resize(kept);
  poles.radii.resize(kept);
  poles.touches_box.resize(kept);
  poles.ball_samples.resize(kept);
  for (auto& sp : poles.sample_poles) {
    for (std::int32_t& p : sp)
      if (p != kNoPole) p = new_index[container[p]];
    if (sp[0] == sp[1]) sp[1] = kNoPole;  // both poles in one ball: keep one
  }
  if (progress) progress(Phase::Poles, 0.99);
  index_pole_samples(poles);
  return dropped;
}

}  // namespace powercrust::internal
