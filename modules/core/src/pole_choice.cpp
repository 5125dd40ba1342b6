// SPDX-License-Identifier: GPL-3.0-or-later
// §5.1 (the poles) and §6.1 (the skinnyness test) for every sample, one
// sample at a time: each reads only its own Delaunay cells and writes only
// its own slots, so the samples run in parallel with a result that does not
// depend on the thread count.
#include <cmath>
#include <limits>

#include "internal/parallel_blocks.h"
#include "internal/pole_set.h"
#include "internal/skinnyness_test.h"
#include "internal/voronoi_vertices.h"

namespace powercrust::internal {
namespace {

// Per rank, its cells in ascending order (CSR): a rank's passes visit its
// cells in the order a pass over all cells would.
struct RankCells {
  std::vector<std::size_t> offsets;
  std::vector<std::int32_t> cells;
  std::size_t begin(std::size_t r) const { return offsets[r]; }
  std::size_t end(std::size_t r) const { return offsets[r + 1]; }
};

RankCells rank_cells(const VoronoiVertices& vv, std::size_t n) {
  RankCells rc;
  rc.offsets.assign(n + 1, 0);
  for (const auto& cell : vv.ranks)
    for (std::int32_t r : cell)
      if (r != kCorner) ++rc.offsets[r + 1];
  for (std::size_t r = 0; r < n; ++r) rc.offsets[r + 1] += rc.offsets[r];
  rc.cells.resize(rc.offsets[n]);
  std::vector<std::size_t> fill(rc.offsets.begin(), rc.offsets.end() - 1);
  for (std::size_t c = 0; c < vv.size(); ++c)
    for (std::int32_t r : vv.ranks[c])
      if (r != kCorner) rc.cells[fill[r]++] = static_cast<std::int32_t>(c);
  return rc;
}

// An added point's inner pole lies within 60 degrees of its neighbours'
// side: at a cube's corner that side is the diagonal inwards, at an edge
// the bisector, and the wedge of the cell outside is 90 degrees or more
// away from either. Measured on 20k noisy cubes with outliers: 84-87% of
// the added points then have an inner pole inside, against 18-20%.
constexpr double kInwardCos = 0.5;

// The work of one sample, by rank.
class SampleWork {
 public:
  SampleWork(const SpatialSamples& samples, const VoronoiVertices& vv, const RankCells& rc,
             const Options& options, const std::vector<std::uint8_t>& constructed)
      : pos_(samples.positions), vv_(vv), rc_(rc), options_(options) {
    // Only under the skinnyness test (noisy samples). Among clean samples
    // with outliers the added points fill gaps between exact edge samples,
    // and inner poles there let Fig. 8's inner label spread onto the small
    // outside balls of those samples (20k cylinder on a cube, ctest
    // CleanEdgePoints seed 34: a crust vertex 1.9% of the diagonal out, at
    // an outlier the removal left, against under 1%).
    if (constructed.empty() || options.noise_lambda <= 0) return;
    constructed_.resize(pos_.size());
    for (std::size_t r = 0; r < pos_.size(); ++r)
      constructed_[r] = constructed[samples.sample_of_rank[r]];
  }

  void operator()(std::size_t r, std::array<std::int32_t, 2>& chosen,
                  std::array<std::int32_t, 2>& kept, double& spacing) const {
    bool inward = false;
    const FirstPass first = first_pass(r);
    kept = chosen = choose_poles(r, first.farthest, inward);
    spacing = first.nearest;
    if (options_.noise_lambda > 0 && chosen[0] != kNoPole && !inward)
      apply_noise_test(r, skinny_lfs_bound(r, chosen), kept);
  }

 private:
  bool is_constructed(std::size_t r) const { return !constructed_.empty() && constructed_[r]; }

  // The poles: `farthest` (first_pass) first, then the farthest Voronoi
  // vertex with a negative dot product against it; of equally far ones, the
  // first in CGAL's order. An added edge or corner point's cell is a wide
  // wedge or cone on the side away from its neighbours, about perpendicular
  // there to the first pole, so under noise the paper's second pole is as
  // often another vertex of that wedge, both poles lie outside, and the
  // crust cuts the edge off. Its second pole is looked for within
  // kInwardCos of its neighbours' side first (`inward`: then the skinnyness
  // test, whose LFS bound assumes a smooth surface, does not apply), then
  // anywhere on that side.
  std::array<std::int32_t, 2> choose_poles(std::size_t r, std::int32_t farthest,
                                           bool& inward) const {
    const Point& s = pos_[r];
    std::array<std::int32_t, 2> best{farthest, kNoPole};
    if (best[0] == kNoPole) return best;
    const Point away = vv_.centers[best[0]] - s;
    const Point side = is_constructed(r) ? neighbours_side(r) : Point::Zero();
    if (side.squaredNorm() > 0) {
      best[1] = second_pole(r, away, side.normalized(), kInwardCos);
      if ((inward = best[1] != kNoPole)) return best;
      best[1] = second_pole(r, away, side.normalized(), 0.0);
      if (best[1] != kNoPole) return best;
    }
    best[1] = second_pole(r, away, Point::Zero(), 0.0);
    return best;
  }

  // The farthest Voronoi vertex v with (v - s).away < 0 and, unless `side`
  // is zero, an angle to the unit vector `side` with a cosine above min_cos.
  std::int32_t second_pole(std::size_t r, const Point& away, const Point& side,
                           double min_cos) const {
    const Point& s = pos_[r];
    std::int32_t best = kNoPole;
    double best_d2 = -1.0;
    for (std::size_t k = rc_.begin(r); k < rc_.end(r); ++k) {
      const std::int32_t c = rc_.cells[k];
      const Point v = vv_.centers[c] - s;
      const double d2 = v.squaredNorm();
      if (v.dot(away) >= 0) continue;
      if (!side.isZero() && v.dot(side) <= min_cos * std::sqrt(d2)) continue;
      if (d2 > best_d2) best_d2 = d2, best = c;
    }
    return best;
  }

  // The sum of the unit vectors to the sample's Delaunay neighbours, each
  // counted once per cell they share.
  Point neighbours_side(std::size_t r) const {
    Point sum = Point::Zero();
    const Point& p = pos_[r];
    for (std::size_t k = rc_.begin(r); k < rc_.end(r); ++k)
      for (std::int32_t t : vv_.ranks[rc_.cells[k]]) {
        if (t == kCorner || t == static_cast<std::int32_t>(r)) continue;
        const Point d = pos_[t] - p;
        sum += d / d.norm();
      }
    return sum;
  }

  // The farthest Voronoi vertex of the sample (the first pole; of equally
  // far ones the first in CGAL's order) and its nearest sample's distance,
  // in one pass over its cells, each read once. The nearest sample is found
  // over the edges of those cells (CGAL's edge iterator would circulate
  // each edge to find its canonical cell, quadratic in the degree of edges
  // that hundreds of tetrahedra share, as in a torus's hole).
  struct FirstPass {
    std::int32_t farthest = kNoPole;
    double nearest = 0;
  };
  FirstPass first_pass(std::size_t r) const {
    FirstPass out;
    const Point& p = pos_[r];
    double far2 = -1.0, near2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = rc_.begin(r); k < rc_.end(r); ++k) {
      const std::int32_t c = rc_.cells[k];
      const double d2 = (vv_.centers[c] - p).squaredNorm();
      if (d2 > far2) far2 = d2, out.farthest = c;
      for (std::int32_t t : vv_.ranks[c]) {
        if (t == kCorner || t == static_cast<std::int32_t>(r)) continue;
        const Point& q = pos_[t];
        const double dx = p.x() - q.x(), dy = p.y() - q.y(), dz = p.z() - q.z();
        near2 = std::min(near2, dx * dx + dy * dy + dz * dz);
      }
    }
    out.nearest = std::sqrt(near2);
    return out;
  }

  // The direction of the line through the sample's poles: s -> p1, or where
  // p1's cell reaches a box corner (the unbounded side of a sample on the
  // convex hull, whose farthest vertex points at the corner, not along the
  // normal), p2 -> s.
  Point estimated_normal(const Point& s, const std::array<std::int32_t, 2>& poles) const {
    if (vv_.touches_box(poles[0]) && poles[1] != kNoPole)
      return (s - vv_.centers[poles[1]]).normalized();
    return (vv_.centers[poles[0]] - s).normalized();
  }

  // §6.1: the smallest LFS lower bound over the sample's Voronoi vertices.
  double skinny_lfs_bound(std::size_t r, const std::array<std::int32_t, 2>& poles) const {
    const Point& s = pos_[r];
    const Point normal = estimated_normal(s, poles);
    double bound = std::numeric_limits<double>::infinity();
    for (std::size_t k = rc_.begin(r); k < rc_.end(r); ++k)
      bound = std::min(bound, lfs_lower_bound(s, normal, vv_.centers[rc_.cells[k]],
                                              options_.noise_lambda));
    return bound;
  }

  // Discards the poles closer to the sample than the LFS bound (Lemma 2
  // says a pole is at least LFS(s) away); with sharp corners, both of them.
  void apply_noise_test(std::size_t r, double bound, std::array<std::int32_t, 2>& poles) const {
    // An infinite bound: every Voronoi vertex lies within lambda of the
    // normal, the cell is skinny and nothing bounds LFS from below.
    if (!std::isfinite(bound)) return;
    bool failed = false;
    for (std::int32_t& cell : poles) {
      if (cell == kNoPole || (vv_.centers[cell] - pos_[r]).norm() >= bound) continue;
      cell = kNoPole;
      failed = true;
    }
    if (failed && options_.sharp_corners) poles = {kNoPole, kNoPole};
  }

  const std::vector<Point>& pos_;
  const VoronoiVertices& vv_;
  const RankCells& rc_;
  const Options& options_;
  std::vector<std::uint8_t> constructed_;  // by rank; empty: none
};

}  // namespace

SamplePoles choose_sample_poles(const SpatialSamples& samples, const VoronoiVertices& vv,
                                const Options& options,
                                const std::vector<std::uint8_t>& constructed,
                                const ProgressCallback& progress) {
  const std::size_t n = samples.sample_of_rank.size();
  const RankCells rc = rank_cells(vv, n);
  SamplePoles out;
  out.chosen.resize(n);
  out.cells.resize(n);
  out.spacing.resize(n);
  const SampleWork work(samples, vv, rc, options, constructed);
  ProgressTicker ticker(progress, Phase::Poles, 0.45, 0.8, n, kLoopStride);
  parallel_blocks(n, ticker, [&](std::size_t r) {
    const std::int32_t s = samples.sample_of_rank[r];
    work(r, out.chosen[s], out.cells[s], out.spacing[s]);
  });
  return out;
}

}  // namespace powercrust::internal
