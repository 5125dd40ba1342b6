// SPDX-License-Identifier: GPL-3.0-or-later
// Steps 1 and 2 of §5: the Delaunay triangulation of the samples plus eight
// box corners (§3.2), and the two poles of every sample (§5.1).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "internal/pole_set.h"
#include "internal/pole_thinning.h"
#include "internal/progress_ticker.h"
#include "internal/skinnyness_test.h"

namespace powercrust::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::int32_t, K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<std::int32_t, K,
                                                     CGAL::Delaunay_triangulation_cell_base_3<K>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;

constexpr std::int32_t kCorner = -1;

void report(const ProgressCallback& progress, Phase phase, double fraction) {
  if (progress) progress(phase, fraction);
}

// The samples (info = sample index) and then the box corners (info = kCorner).
struct Sites {
  std::vector<K::Point_3> points;
  std::vector<std::int32_t> infos;
};

Sites make_sites(const std::vector<Point>& samples, const Eigen::AlignedBox3d& bounds,
                 double box_scale) {
  // A flat input still needs a box with volume: degenerate extents borrow
  // the largest one.
  Eigen::Vector3d half = 0.5 * bounds.sizes();
  const double largest = half.maxCoeff();
  for (int k = 0; k < 3; ++k) half[k] = std::max(half[k], 1e-3 * largest);
  half *= box_scale;
  const Eigen::Vector3d c = bounds.center();

  Sites sites;
  sites.points.reserve(samples.size() + 8);
  sites.infos.reserve(samples.size() + 8);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    sites.points.emplace_back(samples[i].x(), samples[i].y(), samples[i].z());
    sites.infos.push_back(static_cast<std::int32_t>(i));
  }
  for (int corner = 0; corner < 8; ++corner) {
    const double x = c.x() + ((corner & 1) ? half.x() : -half.x());
    const double y = c.y() + ((corner & 2) ? half.y() : -half.y());
    const double z = c.z() + ((corner & 4) ? half.z() : -half.z());
    sites.points.emplace_back(x, y, z);
    sites.infos.push_back(kCorner);
  }
  return sites;
}

// What CGAL's range insertion with info does (Delaunay_triangulation_3::
// insert_with_info, sequential): the same spatial sort of the indices, then
// one insertion per point with the last vertex as hint. Written out so that
// progress is reported (and a cancel can stop it) between insertions; the
// insertion order, and so the triangulation, stays exactly CGAL's.
Delaunay triangulate(const std::vector<Point>& samples, const Eigen::AlignedBox3d& bounds,
                     double box_scale, const ProgressCallback& progress) {
  const Sites sites = make_sites(samples, bounds, box_scale);
  report(progress, Phase::Delaunay, 0.01);
  std::vector<std::size_t> order(sites.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  using SortTraits =
      CGAL::Spatial_sort_traits_adapter_3<K, CGAL::Pointer_property_map<K::Point_3>::const_type>;
  CGAL::spatial_sort<CGAL::Sequential_tag>(
      order.begin(), order.end(), SortTraits(CGAL::make_property_map(sites.points), K()));
  report(progress, Phase::Delaunay, 0.05);

  Delaunay dt;
  ProgressTicker ticker(progress, Phase::Delaunay, 0.05, 0.99, order.size(), kInsertStride);
  Delaunay::Vertex_handle hint;
  for (const std::size_t i : order) {
    hint = dt.insert(sites.points[i], hint);
    if (hint != Delaunay::Vertex_handle()) hint->info() = sites.infos[i];
    ticker.step();
  }
  return dt;
}

struct VoronoiVertices {
  std::vector<Point> centers;
  std::vector<std::uint8_t> touches_box;
  std::vector<std::array<std::int32_t, 4>> samples;  // the cell's vertices (kCorner = box)
};

// Numbers the finite cells and computes their circumcentres robustly: a
// nearly flat tetrahedron's circumcentre is recomputed exactly when the
// floating-point one cannot be trusted.
VoronoiVertices voronoi_vertices(Delaunay& dt, const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::Poles, 0.0, 0.4, dt.number_of_finite_cells(),
                        kLoopStride);
  VoronoiVertices vv;
  vv.centers.reserve(dt.number_of_finite_cells());
  vv.touches_box.reserve(dt.number_of_finite_cells());
  CGAL::Robust_circumcenter_filtered_traits_3<K> traits;
  const auto circumcenter = traits.construct_circumcenter_3_object();
  std::int32_t index = 0;
  for (auto c : dt.finite_cell_handles()) {
    c->info() = index++;
    const K::Point_3 p = circumcenter(c->vertex(0)->point(), c->vertex(1)->point(),
                                      c->vertex(2)->point(), c->vertex(3)->point());
    vv.centers.emplace_back(p.x(), p.y(), p.z());
    bool corner = false;
    std::array<std::int32_t, 4> on_ball;
    for (int i = 0; i < 4; ++i) {
      on_ball[i] = c->vertex(i)->info();
      corner |= on_ball[i] == kCorner;
    }
    vv.touches_box.push_back(corner);
    vv.samples.push_back(on_ball);
    ticker.step();
  }
  return vv;
}

// For each sample, the farthest Voronoi vertex (first pole), then the
// farthest with a negative dot product against the first (second pole).
// Two passes over the cells instead of a walk around every vertex.
std::vector<std::array<std::int32_t, 2>> choose_pole_cells(const Delaunay& dt,
                                                           const std::vector<Point>& samples,
                                                           const VoronoiVertices& vv,
                                                           const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::Poles, 0.4, 0.6, 2 * vv.centers.size(), kLoopStride);
  std::vector<std::array<std::int32_t, 2>> best(samples.size(), {kNoPole, kNoPole});
  std::vector<double> best_d2(samples.size(), -1.0);
  for (auto c : dt.finite_cell_handles()) {
    ticker.step();
    for (int i = 0; i < 4; ++i) {
      const std::int32_t s = c->vertex(i)->info();
      if (s == kCorner) continue;
      const double d2 = (vv.centers[c->info()] - samples[s]).squaredNorm();
      if (d2 > best_d2[s]) best_d2[s] = d2, best[s][0] = c->info();
    }
  }
  std::fill(best_d2.begin(), best_d2.end(), -1.0);
  for (auto c : dt.finite_cell_handles()) {
    ticker.step();
    for (int i = 0; i < 4; ++i) {
      const std::int32_t s = c->vertex(i)->info();
      if (s == kCorner || best[s][0] == kNoPole) continue;
      const Point& v = vv.centers[c->info()];
      const Point& p1 = vv.centers[best[s][0]];
      if ((v - samples[s]).dot(p1 - samples[s]) >= 0) continue;
      const double d2 = (v - samples[s]).squaredNorm();
      if (d2 > best_d2[s]) best_d2[s] = d2, best[s][1] = c->info();
    }
  }
  return best;
}

// The direction of the line through s's poles: s -> p1, or where p1's cell
// reaches a box corner (the unbounded side of a sample on the convex hull,
// whose farthest vertex points at the corner, not along the normal), p2 -> s.
Point estimated_normal(const Point& s, const VoronoiVertices& vv,
                       const std::array<std::int32_t, 2>& poles) {
  if (vv.touches_box[poles[0]] && poles[1] != kNoPole)
    return (s - vv.centers[poles[1]]).normalized();
  return (vv.centers[poles[0]] - s).normalized();
}

// §6.1: per sample, the smallest LFS lower bound over its Voronoi vertices.
std::vector<double> skinny_lfs_bounds(const Delaunay& dt, const std::vector<Point>& samples,
                                      const VoronoiVertices& vv,
                                      const std::vector<std::array<std::int32_t, 2>>& pole_cells,
                                      double lambda, const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::Poles, 0.6, 0.8, vv.centers.size(), kLoopStride);
  std::vector<double> bound(samples.size(), std::numeric_limits<double>::infinity());
  for (auto c : dt.finite_cell_handles()) {
    ticker.step();
    for (int i = 0; i < 4; ++i) {
      const std::int32_t s = c->vertex(i)->info();
      if (s == kCorner || pole_cells[s][0] == kNoPole) continue;
      const Point normal = estimated_normal(samples[s], vv, pole_cells[s]);
      bound[s] = std::min(bound[s], lfs_lower_bound(samples[s], normal, vv.centers[c->info()],
                                                     lambda));
    }
  }
  return bound;
}

// Discards the poles closer to their sample than the LFS bound (Lemma 2
// says a pole is at least LFS(s) away); with sharp corners, both of them.
void apply_noise_test(const std::vector<Point>& samples, const VoronoiVertices& vv,
                      const std::vector<double>& bound, bool sharp,
                      std::vector<std::array<std::int32_t, 2>>& pole_cells) {
  for (std::size_t s = 0; s < samples.size(); ++s) {
    bool failed = false;
    for (std::int32_t& cell : pole_cells[s]) {
      // An infinite bound: every Voronoi vertex lies within lambda of the
      // normal, the cell is skinny and nothing bounds LFS from below.
      if (cell == kNoPole || !std::isfinite(bound[s]) ||
          (vv.centers[cell] - samples[s]).norm() >= bound[s])
        continue;
      cell = kNoPole;
      failed = true;
    }
    if (failed && sharp) pole_cells[s] = {kNoPole, kNoPole};
  }
}

// Over the cells' six edges rather than dt.finite_edges(): CGAL's edge
// iterator circulates each edge to find its canonical cell, quadratic in
// the degree of edges that hundreds of tetrahedra share (a torus's hole).
std::vector<double> nearest_sample_distances(const Delaunay& dt, std::size_t n,
                                             const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::Poles, 0.85, 0.9, dt.number_of_finite_cells(),
                        kLoopStride);
  std::vector<double> nearest2(n, std::numeric_limits<double>::infinity());
  for (auto c : dt.finite_cell_handles()) {
    ticker.step();
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const std::int32_t a = c->vertex(i)->info(), b = c->vertex(j)->info();
        if (a == kCorner || b == kCorner) continue;
        const double d2 = CGAL::squared_distance(c->vertex(i)->point(), c->vertex(j)->point());
        nearest2[a] = std::min(nearest2[a], d2);
        nearest2[b] = std::min(nearest2[b], d2);
      }
  }
  for (double& d : nearest2) d = std::sqrt(d);
  return nearest2;
}

// A Voronoi vertex chosen by several samples becomes one pole.
PoleSet gather_poles(const std::vector<Point>& samples, const VoronoiVertices& vv,
                     const std::vector<std::array<std::int32_t, 2>>& pole_cells,
                     const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::Poles, 0.8, 0.85, samples.size(), kLoopStride);
  PoleSet poles;
  std::vector<std::int32_t> pole_of_cell(vv.centers.size(), kNoPole);
  poles.sample_poles.assign(samples.size(), {kNoPole, kNoPole});
  for (std::size_t s = 0; s < samples.size(); ++s) {
    ticker.step();
    for (int k = 0; k < 2; ++k) {
      const std::int32_t cell = pole_cells[s][k];
      if (cell == kNoPole) continue;
      if (pole_of_cell[cell] == kNoPole) {
        pole_of_cell[cell] = static_cast<std::int32_t>(poles.centers.size());
        poles.centers.push_back(vv.centers[cell]);
        poles.radii.push_back((vv.centers[cell] - samples[s]).norm());
        poles.touches_box.push_back(vv.touches_box[cell]);
        poles.ball_samples.push_back(vv.samples[cell]);
      }
      poles.sample_poles[s][k] = pole_of_cell[cell];
    }
    poles.samples_without_poles += pole_cells[s][0] == kNoPole && pole_cells[s][1] == kNoPole;
  }
  return poles;
}

std::size_t count_cells(const std::vector<std::array<std::int32_t, 2>>& pole_cells,
                        std::size_t cell_count) {
  std::vector<std::uint8_t> used(cell_count, 0);
  for (const auto& pc : pole_cells)
    for (std::int32_t c : pc)
      if (c != kNoPole) used[c] = 1;
  return static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
}

}  // namespace

void index_pole_samples(PoleSet& poles) {
  poles.sample_offsets.assign(poles.size() + 1, 0);
  for (const auto& sp : poles.sample_poles)
    for (std::int32_t p : sp)
      if (p != kNoPole) ++poles.sample_offsets[p + 1];
  for (std::size_t p = 0; p < poles.size(); ++p)
    poles.sample_offsets[p + 1] += poles.sample_offsets[p];
  poles.samples.resize(poles.sample_offsets.back());
  std::vector<Index> fill(poles.sample_offsets.begin(), poles.sample_offsets.end() - 1);
  for (std::size_t s = 0; s < poles.sample_poles.size(); ++s)
    for (std::int32_t p : poles.sample_poles[s])
      if (p != kNoPole) poles.samples[fill[p]++] = static_cast<Index>(s);
}

PoleSet compute_poles(const std::vector<Point>& samples, const Eigen::AlignedBox3d& bounds,
                      const Options& options, const ProgressCallback& progress) {
  report(progress, Phase::Delaunay, 0.0);
  Delaunay dt = triangulate(samples, bounds, options.box_scale, progress);
  report(progress, Phase::Delaunay, 1.0);

  report(progress, Phase::Poles, 0.0);
  const VoronoiVertices vv = voronoi_vertices(dt, progress);
  report(progress, Phase::Poles, 0.4);
  auto pole_cells = choose_pole_cells(dt, samples, vv, progress);
  report(progress, Phase::Poles, 0.6);
  const std::size_t chosen = count_cells(pole_cells, vv.centers.size());
  if (options.noise_lambda > 0) {
    const auto bound =
        skinny_lfs_bounds(dt, samples, vv, pole_cells, options.noise_lambda, progress);
    apply_noise_test(samples, vv, bound, options.sharp_corners, pole_cells);
  }
  report(progress, Phase::Poles, 0.8);
  PoleSet poles = gather_poles(samples, vv, pole_cells, progress);
  poles.delaunay_cells = vv.centers.size();
  poles.discarded_by_noise_test = chosen - poles.size();
  poles.sample_spacing = nearest_sample_distances(dt, samples.size(), progress);
  index_pole_samples(poles);
  report(progress, Phase::Poles, 0.9);
  poles.thinned = thin_contained_poles(poles, samples, options.pole_thinning, progress);
  report(progress, Phase::Poles, 1.0);
  return poles;
}

}  // namespace powercrust::internal
