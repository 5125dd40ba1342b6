// SPDX-License-Identifier: GPL-3.0-or-later
// Steps 1 and 2 of §5: the Delaunay triangulation of the samples plus eight
// box corners (§3.2), and the two poles of every sample (§5.1).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <system_error>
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

#include "internal/parallel_blocks.h"
#include "internal/pole_set.h"
#include "internal/pole_thinning.h"
#include "internal/progress_ticker.h"
#include "internal/voronoi_vertices.h"

namespace powercrust::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::int32_t, K>;
using Cb = CGAL::Triangulation_cell_base_with_info_3<std::int32_t, K,
                                                     CGAL::Delaunay_triangulation_cell_base_3<K>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;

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
// insertion order, and so the triangulation, stays exactly CGAL's. A
// sample's vertex gets its rank in that order as info (the positions by
// rank are filled once the triangulation is gone: spatial_positions).
void triangulate(const std::vector<Point>& samples, const Eigen::AlignedBox3d& bounds,
                 double box_scale, const ProgressCallback& progress, SpatialSamples& spatial,
                 Delaunay& dt) {
  const Sites sites = make_sites(samples, bounds, box_scale);
  report(progress, Phase::Delaunay, 0.01);
  std::vector<std::size_t> order(sites.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  using SortTraits =
      CGAL::Spatial_sort_traits_adapter_3<K, CGAL::Pointer_property_map<K::Point_3>::const_type>;
  // CGAL's parallel Hilbert sort makes the same median splits as its
  // sequential one, so the order is the same on any number of threads.
  CGAL::spatial_sort<CGAL::Parallel_if_available_tag>(
      order.begin(), order.end(), SortTraits(CGAL::make_property_map(sites.points), K()));
  report(progress, Phase::Delaunay, 0.05);
  spatial.sample_of_rank.clear();
  spatial.sample_of_rank.reserve(samples.size());

  ProgressTicker ticker(progress, Phase::Delaunay, 0.05, 0.99, order.size(), kInsertStride);
  Delaunay::Vertex_handle hint;
  for (const std::size_t i : order) {
    hint = dt.insert(sites.points[i], hint);
    const std::int32_t sample = sites.infos[i];
    if (sample != kCorner) {
      hint->info() = static_cast<std::int32_t>(spatial.sample_of_rank.size());
      spatial.sample_of_rank.push_back(sample);
    } else {
      hint->info() = kCorner;
    }
    ticker.step();
  }
}

// Below this volume, in cubes of its longest edge from its first corner, a
// cell's centre comes from CGAL's robust construction.
constexpr double kFlatCell = 1e-6;

// A cell's circumcentre as CGAL's robust construction gives it, without
// its in-sphere check where the cell is far from flat. The double formula
// (the one the construction tries first) solves a system whose condition
// number is below 6 / kFlatCell there, so the centre lies within about
// 1e-9 of the radius of the true one: the check, which sends only centres
// outside the sphere to exact arithmetic, would pass and return the same
// doubles. It cost a third of this step (1M ellipsoid, one thread: 0.87 s,
// 0.62 s without).
K::Point_3 circumcenter(const K::Point_3& p, const K::Point_3& q, const K::Point_3& r,
                        const K::Point_3& s) {
  double nx, ny, nz, den;
  CGAL::determinants_for_circumcenterC3(p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), r.x(), r.y(),
                                        r.z(), s.x(), s.y(), s.z(), nx, ny, nz, den);
  const double longest2 = std::max({CGAL::squared_distance(p, q), CGAL::squared_distance(p, r),
                                    CGAL::squared_distance(p, s)});
  if (den * den > kFlatCell * kFlatCell * longest2 * longest2 * longest2) {
    const double inv = 1 / (2 * den);
    return K::Point_3(p.x() + nx * inv, p.y() - ny * inv, p.z() + nz * inv);
  }
  static const CGAL::Robust_circumcenter_filtered_traits_3<K> traits;
  return traits.construct_circumcenter_3_object()(p, q, r, s);
}

// The samples' positions by rank, for the per-sample passes' nearby reads.
void spatial_positions(const std::vector<Point>& samples, SpatialSamples& spatial) {
  spatial.positions.resize(spatial.sample_of_rank.size());
  for (std::size_t r = 0; r < spatial.sample_of_rank.size(); ++r)
    spatial.positions[r] = samples[spatial.sample_of_rank[r]];
}

// Every finite cell's circumcentre, computed once and robustly (above).
// Cells keep CGAL's order, which is also their order in memory (sorting
// them by sample was measured slower: the cells' reads then jump around).
// They are read a block of kLoopStride at a time: a handle array for all of
// them would add 8 bytes a cell to the peak memory, which comes while both
// the triangulation and these arrays are alive. Each cell writes only its
// own slots.
VoronoiVertices voronoi_vertices(const Delaunay& dt, const ProgressCallback& progress) {
  const std::size_t count = dt.number_of_finite_cells();
  ProgressTicker ticker(progress, Phase::Poles, 0.0, 0.4, count, kLoopStride);
  VoronoiVertices vv;
  vv.centers.resize(count);
  vv.ranks.resize(count);
  std::vector<Delaunay::Cell_handle> block;
  block.reserve(kLoopStride);
  std::size_t begin = 0;
  const auto compute_block = [&] {
    parallel_range(0, block.size(), [&](std::size_t j) {
      const Delaunay::Cell_handle c = block[j];
      const K::Point_3 p = circumcenter(c->vertex(0)->point(), c->vertex(1)->point(),
                                        c->vertex(2)->point(), c->vertex(3)->point());
      vv.centers[begin + j] = Point(p.x(), p.y(), p.z());
      for (int k = 0; k < 4; ++k) vv.ranks[begin + j][k] = c->vertex(k)->info();
    });
    ticker.steps(block.size());
    begin += block.size();
    block.clear();
  };
  for (auto c : dt.finite_cell_handles()) {
    block.push_back(c);
    if (block.size() == kLoopStride) compute_block();
  }
  compute_block();
  return vv;
}

// A Voronoi vertex chosen by several samples becomes one pole. The poles
// are numbered in the samples' spatial order, so that the pole thinning's
// reads of a ball's neighbours stay in nearby memory (300k ellipsoid: the
// poles step 0.84 -> 0.75 s; numbered in input order, a shuffled cloud's
// poles lie all over).
PoleSet gather_poles(const std::vector<Point>& samples, const SpatialSamples& spatial,
                     const VoronoiVertices& vv,
                     const std::vector<std::array<std::int32_t, 2>>& pole_cells,
                     const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::Poles, 0.8, 0.85, samples.size(), kLoopStride);
  PoleSet poles;
  std::vector<std::int32_t> pole_of_cell(vv.centers.size(), kNoPole);
  poles.sample_poles.assign(samples.size(), {kNoPole, kNoPole});
  for (const std::int32_t s : spatial.sample_of_rank) {
    ticker.step();
    for (int k = 0; k < 2; ++k) {
      const std::int32_t cell = pole_cells[s][k];
      if (cell == kNoPole) continue;
      if (pole_of_cell[cell] == kNoPole) {
        pole_of_cell[cell] = static_cast<std::int32_t>(poles.centers.size());
        poles.centers.push_back(vv.centers[cell]);
        poles.radii.push_back((vv.centers[cell] - samples[s]).norm());
        poles.touches_box.push_back(vv.touches_box(cell));
        std::array<std::int32_t, 4> on_ball;
        for (int i = 0; i < 4; ++i)
          on_ball[i] = vv.ranks[cell][i] == kCorner ? kNoPole : spatial.sample_of_rank[vv.ranks[cell][i]];
        poles.ball_samples.push_back(on_ball);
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

// Thrown on the early triangulation's thread when it is told to stop.
struct Stopped {};

}  // namespace

struct EarlyDelaunay::State {
  State(const std::vector<Point>& s, const Eigen::AlignedBox3d& b, double scale)
      : samples(s), bounds(b), box_scale(scale), count(s.size()) {}

  const std::vector<Point>& samples;
  Eigen::AlignedBox3d bounds;
  double box_scale;
  std::size_t count;  // of the samples when it started
  std::unique_ptr<Delaunay> dt = std::make_unique<Delaunay>();
  SpatialSamples spatial;
  std::atomic<bool> stopping{false};
  std::atomic<double> fraction{0.0};  // of Phase::Delaunay, as triangulate reports it
  std::future<bool> finished;         // true: dt and spatial are complete

  bool fits(const std::vector<Point>& s, const Eigen::AlignedBox3d& b, double scale) const {
    return &s == &samples && s.size() == count && b.min() == bounds.min() &&
           b.max() == bounds.max() && scale == box_scale;
  }
};

EarlyDelaunay::EarlyDelaunay(const std::vector<Point>& samples, const Eigen::AlignedBox3d& bounds,
                             double box_scale)
    : state_(std::make_unique<State>(samples, bounds, box_scale)) {
  State& s = *state_;
  try {
    s.finished = std::async(std::launch::async, [&s] { return run(s); });
  } catch (const std::system_error&) {  // no thread to be had: compute_poles triangulates
  }
}

bool EarlyDelaunay::run(State& s) {
  // The progress calls of triangulate (every few thousand insertions) are
  // where it hears of a stop.
  const ProgressCallback watch = [&s](Phase, double fraction) {
    s.fraction.store(fraction, std::memory_order_relaxed);
    if (s.stopping.load(std::memory_order_relaxed)) throw Stopped{};
  };
  try {
    triangulate(s.samples, s.bounds, s.box_scale, watch, s.spatial, *s.dt);
    return true;
  } catch (...) {  // stopped, or out of memory: compute_poles triangulates itself
    return false;
  }
}

EarlyDelaunay::~EarlyDelaunay() { stop(); }

void EarlyDelaunay::stop() {
  state_->stopping = true;
  if (state_->finished.valid()) state_->finished.wait();
}

namespace {

// Waits for the early triangulation, passing its progress on: the caller's
// callback hears of each of its reports within 20 ms (and may cancel), and
// once more when it is done, so that the phase always reports from inside.
// False if it stopped or did not finish.
bool wait_for(EarlyDelaunay::State& early, const ProgressCallback& progress) {
  using namespace std::chrono_literals;
  double reported = 0.0;
  while (early.finished.wait_for(20ms) != std::future_status::ready) {
    const double now = std::clamp(early.fraction.load(), 0.01, 0.98);
    if (now > reported) report(progress, Phase::Delaunay, reported = now);
  }
  report(progress, Phase::Delaunay, 0.99);
  return early.finished.get();
}

// The triangulation of `samples`: the early one if it is theirs and
// complete, else made here.
std::unique_ptr<Delaunay> triangulation(const std::vector<Point>& samples,
                                        const Eigen::AlignedBox3d& bounds, double box_scale,
                                        const ProgressCallback& progress, EarlyDelaunay* early,
                                        SpatialSamples& spatial) {
  if (early) {
    EarlyDelaunay::State& e = early->state();
    if (e.fits(samples, bounds, box_scale) && e.finished.valid() && wait_for(e, progress)) {
      spatial = std::move(e.spatial);
      return std::move(e.dt);
    }
    early->stop();
    e.dt.reset();
  }
  auto dt = std::make_unique<Delaunay>();
  triangulate(samples, bounds, box_scale, progress, spatial, *dt);
  return dt;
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
                      const Options& options, const ProgressCallback& progress,
                      EarlyDelaunay* early, const std::vector<std::uint8_t>& constructed) {
  SpatialSamples spatial;
  VoronoiVertices vv;
  {
    report(progress, Phase::Delaunay, 0.0);
    const std::unique_ptr<Delaunay> dt =
        triangulation(samples, bounds, options.box_scale, progress, early, spatial);
    report(progress, Phase::Delaunay, 1.0);
    report(progress, Phase::Poles, 0.0);
    vv = voronoi_vertices(*dt, progress);
    report(progress, Phase::Poles, 0.4);
  }  // the triangulation is no longer needed: its memory goes before the poles'
  spatial_positions(samples, spatial);
  report(progress, Phase::Poles, 0.45);
  const SamplePoles chosen = choose_sample_poles(spatial, vv, options, constructed, progress);
  report(progress, Phase::Poles, 0.8);
  PoleSet poles = gather_poles(samples, spatial, vv, chosen.cells, progress);
  poles.delaunay_cells = vv.size();
  poles.discarded_by_noise_test = count_cells(chosen.chosen, vv.size()) - poles.size();
  poles.sample_spacing = chosen.spacing;
  report(progress, Phase::Poles, 0.85);
  index_pole_samples(poles);
  report(progress, Phase::Poles, 0.9);
  poles.thinned = thin_contained_poles(poles, samples, options.pole_thinning, progress);
  report(progress, Phase::Poles, 1.0);
  return poles;
}

}  // namespace powercrust::internal
