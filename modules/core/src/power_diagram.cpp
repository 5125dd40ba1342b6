// SPDX-License-Identifier: GPL-3.0-or-later
// Step 3 of §5: the power diagram of the polar balls, as CGAL's regular
// triangulation of the poles weighted by their squared radii, flattened.
#include <algorithm>
#include <cmath>
#include <utility>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "internal/power_diagram.h"
#include "internal/progress_ticker.h"

namespace powercrust::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<
    std::int32_t, K, CGAL::Regular_triangulation_vertex_base_3<K>>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<std::int32_t, K,
                                                     CGAL::Regular_triangulation_cell_base_3<K>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Regular = CGAL::Regular_triangulation_3<K, Tds>;
using Weighted_point = Regular::Weighted_point;

// The largest difference between the powers of x to the cell's balls,
// relative to their size: 0 for the true power vertex.
double power_gap(const K::Point_3& x, const Regular::Cell_handle& c) {
  if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(x.z())) return INFINITY;
  double lo = INFINITY, hi = -INFINITY, scale = 0;
  for (int k = 0; k < 4; ++k) {
    const Weighted_point& w = c->vertex(k)->point();
    const double power = CGAL::to_double(CGAL::squared_distance(x, w.point()) - w.weight());
    lo = std::min(lo, power), hi = std::max(hi, power);
    scale = std::max(scale, CGAL::to_double(w.weight()));
  }
  return (hi - lo) / (scale > 0 ? scale : 1.0);
}

// The power vertex in plain floating point, relative to the first point:
// 2 q_i . y = |q_i|^2 - (w_i - w_0) for q_i = p_i - p_0, by Cramer's rule.
K::Point_3 fast_power_vertex(const Regular::Cell_handle& c) {
  const Weighted_point& w0 = c->vertex(0)->point();
  Eigen::Vector3d q[3];
  double b[3];
  for (int i = 0; i < 3; ++i) {
    const Weighted_point& wi = c->vertex(i + 1)->point();
    q[i] = Eigen::Vector3d(wi.x() - w0.x(), wi.y() - w0.y(), wi.z() - w0.z());
    b[i] = q[i].squaredNorm() - (wi.weight() - w0.weight());
  }
  const Eigen::Vector3d y =
      (b[0] * q[1].cross(q[2]) + b[1] * q[2].cross(q[0]) + b[2] * q[0].cross(q[1])) /
      (2 * q[0].dot(q[1].cross(q[2])));
  return K::Point_3(w0.x() + y.x(), w0.y() + y.y(), w0.z() + y.z());
}

// Most cells are well shaped and the fast formula is exact to rounding; its
// answer is kept when the four powers agree. Otherwise CGAL's robust
// construction, which guards against flat cells but not against two nearly
// identical balls in one cell (every polar ball near a sphere's centre is
// one); where that too is off the cell's power vertex, the vertex is
// constructed exactly and rounded.
Point power_vertex(const Regular::Cell_handle& c) {
  static const CGAL::Robust_weighted_circumcenter_filtered_traits_3<K> traits;
  const K::Point_3 fast = fast_power_vertex(c);
  if (power_gap(fast, c) < 1e-10) return Point(fast.x(), fast.y(), fast.z());
  const auto& p0 = c->vertex(0)->point(), &p1 = c->vertex(1)->point();
  const auto& p2 = c->vertex(2)->point(), &p3 = c->vertex(3)->point();
  const K::Point_3 x = traits.construct_weighted_circumcenter_3_object()(p0, p1, p2, p3);
  if (power_gap(x, c) < 1e-12) return Point(x.x(), x.y(), x.z());
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  const CGAL::Cartesian_converter<K, EK> to_exact;
  const EK::Point_3 e = EK().construct_weighted_circumcenter_3_object()(
      to_exact(p0), to_exact(p1), to_exact(p2), to_exact(p3));
  const auto exact = CGAL::exact(e);  // round the exact value, not the lazy interval
  return Point(CGAL::to_double(exact.x()), CGAL::to_double(exact.y()), CGAL::to_double(exact.z()));
}

void report(const ProgressCallback& progress, double fraction) {
  if (progress) progress(Phase::PowerDiagram, fraction);
}

// Index -> the bare point of a weighted point, for the spatial sort (a
// readable property map, as CGAL's own Index_to_Bare_point).
struct BarePointMap {
  using key_type = std::size_t;
  using value_type = K::Point_3;
  using reference = const K::Point_3&;
  using category = boost::readable_property_map_tag;
  const std::vector<Weighted_point>* points;
  friend reference get(const BarePointMap& map, key_type i) { return (*map.points)[i].point(); }
};

// What CGAL's range insertion with info does (Regular_triangulation_3::
// insert_with_info, sequential): the same spatial sort of the indices by
// bare point, then locate and insert each ball with the last cell as hint.
// Written out so that progress is reported (and a cancel can stop it)
// between insertions; the order, and so the triangulation, stays CGAL's.
Regular triangulate(const std::vector<Point>& centers, const std::vector<double>& radii,
                    const ProgressCallback& progress) {
  std::vector<Weighted_point> points;
  points.reserve(centers.size());
  for (std::size_t i = 0; i < centers.size(); ++i)
    points.emplace_back(K::Point_3(centers[i].x(), centers[i].y(), centers[i].z()),
                        radii[i] * radii[i]);
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  using SortTraits = CGAL::Spatial_sort_traits_adapter_3<K, BarePointMap>;
  CGAL::spatial_sort<CGAL::Sequential_tag>(order.begin(), order.end(),
                                           SortTraits(BarePointMap{&points}, K()));

  Regular rt;
  ProgressTicker ticker(progress, Phase::PowerDiagram, 0.02, 0.7, order.size(), kInsertStride);
  Regular::Cell_handle hint;
  for (const std::size_t i : order) {
    Regular::Locate_type lt;
    int li, lj;
    const Regular::Cell_handle c = rt.locate(points[i], lt, li, lj, hint);
    const Regular::Vertex_handle v = rt.insert(points[i], lt, c, li, lj);
    if (v != Regular::Vertex_handle()) {
      v->info() = static_cast<std::int32_t>(i);
      hint = v->cell();
    } else {
      hint = c;
    }
    ticker.step();
  }
  return rt;
}

// Cells get consecutive indices (infinite ones too, so that every neighbour
// has an index); a 3D triangulation is required for cells to exist.
void copy_cells(Regular& rt, PowerDiagram& pd, const ProgressCallback& progress) {
  std::int32_t index = 0;
  for (auto c : rt.all_cell_handles()) c->info() = index++;
  pd.cell_poles.resize(index);
  pd.cell_neighbors.resize(index);
  pd.power_vertices.assign(index, Point::Constant(std::numeric_limits<double>::quiet_NaN()));
  ProgressTicker ticker(progress, Phase::PowerDiagram, 0.7, 0.9, std::size_t(index), kLoopStride);
  for (auto c : rt.all_cell_handles()) {
    ticker.step();
    const std::int32_t i = c->info();
    bool finite = true;
    for (int k = 0; k < 4; ++k) {
      const bool infinite = rt.is_infinite(c->vertex(k));
      finite &= !infinite;
      pd.cell_poles[i][k] = infinite ? kInfinite : c->vertex(k)->info();
      pd.cell_neighbors[i][k] = c->neighbor(k)->info();
    }
    if (!finite) continue;
    ++pd.finite_cells;
    pd.power_vertices[i] = power_vertex(c);
  }
}

int edge_slot(int i, int j) {
  static const int slot[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};
  return slot[i][j];
}

// Each finite edge once, with a cell containing it: walking around an edge
// marks it done in every cell it passes, so every edge is walked once
// (CGAL's own edge iterator costs as much as the triangulation's copy).
void collect_edges(PowerDiagram& pd, const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::PowerDiagram, 0.9, 0.99, pd.cell_poles.size(),
                        kLoopStride);
  std::vector<std::uint8_t> done(pd.cell_poles.size(), 0);
  for (std::size_t c = 0; c < pd.cell_poles.size(); ++c) {
    ticker.step();
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const std::int32_t a = pd.cell_poles[c][i], b = pd.cell_poles[c][j];
        if (a == kInfinite || b == kInfinite || (done[c] >> edge_slot(i, j) & 1)) continue;
        pd.edges.push_back({a, b, static_cast<std::int32_t>(c)});
        circulate_edge(pd, a, b, static_cast<std::int32_t>(c), [&](std::int32_t cell) {
          const auto& v = pd.cell_poles[cell];
          done[cell] |= std::uint8_t(1u << edge_slot(detail::local_index(v, a), detail::local_index(v, b)));
        });
      }
  }
}

void mark_hull(PowerDiagram& pd) {
  for (std::size_t c = 0; c < pd.cell_poles.size(); ++c) {
    if (pd.is_finite(c)) continue;
    for (std::int32_t v : pd.cell_poles[c])
      if (v != kInfinite) pd.on_hull[v] = 1;
  }
}

}  // namespace

PowerDiagram compute_power_diagram(const std::vector<Point>& centers,
                                   const std::vector<double>& radii,
                                   const ProgressCallback& progress) {
  report(progress, 0.0);
  Regular rt = triangulate(centers, radii, progress);
  report(progress, 0.7);
  PowerDiagram pd;
  pd.hidden.assign(centers.size(), 1);
  pd.on_hull.assign(centers.size(), 0);
  for (auto v : rt.finite_vertex_handles()) pd.hidden[v->info()] = 0;
  if (rt.dimension() == 3) {
    copy_cells(rt, pd, progress);
    collect_edges(pd, progress);
    mark_hull(pd);
  } else {
    // Poles all on one plane: no cell has volume, every pole is on the hull.
    for (auto v : rt.finite_vertex_handles()) pd.on_hull[v->info()] = 1;
  }
  report(progress, 1.0);
  return pd;
}

}  // namespace powercrust::internal
