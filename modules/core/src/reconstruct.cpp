// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline of §5, one step per file:
//   input_preparation (+ noise_estimate, outlier_removal, noise_smoothing) -> delaunay_poles (+ pole_thinning) -> power_diagram
//   -> labeling (+ normal_evidence, label_settling, small_handle_removal, thin_handle_removal, stray_pieces)
//   -> [sharp_corners, offset_surface, medial_axis_simplification: a new power diagram]
//   -> crust_extraction (+ intentional_holes, crust_cleanup) -> power_shape
#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "internal/ball_refinement.h"
#include "internal/crust_cleanup.h"
#include "internal/crust_extraction.h"
#include "internal/handle_locations.h"
#include "internal/intentional_holes.h"
#include "internal/label_settling.h"
#include "internal/labeling.h"
#include "internal/nearest_samples.h"
#include "internal/noise_estimate.h"
#include "internal/normal_evidence.h"
#include "internal/pole_set.h"
#include "internal/power_diagram.h"
#include "internal/power_shape.h"
#include "internal/prepared_samples.h"
#include "internal/self_intersection_repair.h"
#include "internal/small_handle_removal.h"
#include "internal/stray_pieces.h"
#include "internal/thin_handle_removal.h"
#include "internal/thread_limit.h"
#include "powercrust/error.h"
#include "powercrust/reconstruct.h"

namespace powercrust {
namespace {

static_assert(std::tuple_size<decltype(Statistics::phase_seconds)>::value == kPhaseCount);

// Forwards progress and times each phase from its first to its last report.
class PhaseClock {
 public:
  PhaseClock(const ProgressCallback& user, Statistics& stats) : user_(user), stats_(stats) {}
  ProgressCallback callback() {
    return [this](Phase phase, double fraction) {
      const auto now = std::chrono::steady_clock::now();
      const int i = static_cast<int>(phase);
      if (fraction <= 0.0) start_[i] = now;
      if (fraction >= 1.0)
        stats_.phase_seconds[i] = std::chrono::duration<double>(now - start_[i]).count();
      if (user_) user_(phase, fraction);
    };
  }

 private:
  const ProgressCallback& user_;
  Statistics& stats_;
  std::array<std::chrono::steady_clock::time_point, kPhaseCount> start_{};
};

// The balls of the final power diagram: all poles, or after §7.2/§7.3 a
// subset with new radii. ball_pole maps a ball back to its pole.
struct FinalBalls {
  std::vector<std::int32_t> ball_pole;
  std::vector<Point> centers;
  std::vector<double> radii;
  std::vector<PoleLabel> labels;
};

bool refines(const Options& o) {
  return o.sharp_corners || o.offset != 0.0 || o.simplify_epsilon > 0.0;
}

FinalBalls refine_balls(const internal::PoleSet& poles, const std::vector<Point>& samples,
                        const internal::PowerDiagram& diagram,
                        const std::vector<PoleLabel>& labels, const Options& o, Statistics& st) {
  std::vector<std::uint8_t> keep(poles.size(), 1);
  std::vector<double> radii = poles.radii;
  internal::RefinementCounts counts;
  if (o.sharp_corners) internal::drop_same_side_poles(poles, labels, keep, counts);
  if (o.simplify_epsilon > 0) {
    internal::remove_unstable_balls(poles, samples, o.simplify_epsilon, keep, counts);
    internal::remove_redundant_balls(poles.centers, radii, labels, diagram, o.simplify_delta,
                                     keep, counts);
  }
  if (o.offset != 0.0) internal::offset_balls(labels, o.offset, radii, keep, counts);
  st.poles_same_side = counts.same_side;
  st.poles_unstable = counts.unstable;
  st.poles_redundant = counts.redundant;
  st.balls_dropped_offset = counts.dropped_by_offset;
  FinalBalls fb;
  for (std::size_t p = 0; p < poles.size(); ++p)
    if (keep[p]) {
      fb.ball_pole.push_back(static_cast<std::int32_t>(p));
      fb.centers.push_back(poles.centers[p]);
      fb.radii.push_back(radii[p]);
      fb.labels.push_back(labels[p]);
    }
  return fb;
}

void copy_poles(const internal::PoleSet& ps, const FinalBalls& fb,
                const internal::PowerDiagram& pd, const std::vector<PoleLabel>& labels,
                Result& r) {
  r.poles.resize(ps.size());
  for (std::size_t p = 0; p < ps.size(); ++p)
    r.poles[p] = {ps.centers[p], ps.radii[p], labels[p], true, true};
  for (std::size_t b = 0; b < fb.ball_pole.size(); ++b) {
    Pole& pole = r.poles[fb.ball_pole[b]];
    pole.radius = fb.radii[b];
    pole.removed = false;
    pole.hidden = pd.hidden[b] != 0;
  }
  for (const Pole& pole : r.poles) {
    r.stats.hidden_poles += pole.hidden && !pole.removed;
    r.stats.inner_poles += pole.label == PoleLabel::Inner;
    r.stats.outer_poles += pole.label == PoleLabel::Outer;
  }
  r.pole_sample_offsets = ps.sample_offsets;
  r.pole_samples = ps.samples;
  r.stats.poles = ps.size();
  r.stats.poles_discarded_noise = ps.discarded_by_noise_test;
  r.stats.samples_without_poles = ps.samples_without_poles;
  r.stats.poles_thinned = ps.thinned;
}

internal::FaceFilter hole_filter(const internal::PoleSet& poles, const FinalBalls& fb,
                                 const Options& o) {
  if (o.hole_factor <= 0) return {};
  auto spacing = std::make_shared<std::vector<double>>(internal::pole_spacing(poles));
  return [spacing, &fb, &o](std::int32_t in, std::int32_t out) {
    return internal::is_hole_face(fb.centers[in], fb.radii[in], (*spacing)[fb.ball_pole[in]],
                                  fb.centers[out], fb.radii[out], (*spacing)[fb.ball_pole[out]],
                                  o);
  };
}

// Sheets of the crust that touch at a vertex are parted by this fraction of
// the weld tolerance (1e-7 of the diagonal by default): far below the data's
// precision, far above double rounding.
constexpr double kTouchingGap = 0.01;

// The second half of Phase::Crust (extract_crust reports 0 to 0.5), with a
// report between steps so that a cancel is seen.
void clean_crust(double tolerance, bool repair, Result& r, const ProgressCallback& report) {
  internal::CleanupCounts counts;
  internal::weld_short_edges(r.crust, tolerance, counts);
  report(Phase::Crust, 0.7);
  internal::dissolve_two_face_vertices(r.crust, counts, report);
  report(Phase::Crust, 0.8);
  internal::split_non_manifold_vertices(r.crust, counts);
  report(Phase::Crust, 0.9);
  internal::separate_touching_vertices(r.crust, kTouchingGap * tolerance, counts, report);
  const internal::EmbeddingCounts embedding =
      repair ? internal::make_crust_embedded(r.crust, report) : internal::EmbeddingCounts{};
  report(Phase::Crust, 1.0);
  r.stats.crust_self_intersections_found = embedding.pairs_found;
  r.stats.crust_self_intersections_left = embedding.pairs_left;
  r.stats.crust_faces_retriangulated = embedding.faces_retriangulated;
  r.stats.crust_vertices_separated = counts.vertices_separated;
  r.stats.crust_vertices_welded = counts.vertices_welded + counts.vertices_dissolved;
  r.stats.degenerate_faces_dropped += counts.faces_dropped;
  r.stats.non_manifold_vertices_split = counts.vertices_duplicated;
}

// The power shape is taken from the diagram before the crust cleanup, so
// that the diagram and the poles are gone by the cleanup's check, the peak of
// memory on small inputs (20k ellipsoid: 25.5 MB of the library's heap before).
// Quietly: its phase is still reported after the crust's (phases start and end
// in order), with its own time. Returns that time.
double extract_power_shape_early(internal::PowerDiagram& diagram, internal::PoleSet& poles,
                                 FinalBalls& balls, Result& r) {
  const auto start = std::chrono::steady_clock::now();
  r.power_shape = internal::extract_power_shape(diagram, balls.labels, ProgressCallback{});
  diagram = internal::PowerDiagram{};
  poles = internal::PoleSet{};
  balls.centers = {}, balls.radii = {};
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The power shape's phase, reported once the crust's has ended; the crust's
// clock ran over the power shape's extraction, which is its own time.
void report_power_shape(double seconds, Result& r, const ProgressCallback& report) {
  report(Phase::PowerShape, 0.0);
  report(Phase::PowerShape, 1.0);
  auto& phase_seconds = r.stats.phase_seconds;
  phase_seconds[static_cast<int>(Phase::PowerShape)] = seconds;
  double& crust = phase_seconds[static_cast<int>(Phase::Crust)];
  crust = std::max(0.0, crust - seconds);
}

// Crust and power shape refer to balls; the result refers to poles.
void map_balls_to_poles(const FinalBalls& fb, Result& r) {
  for (Index& p : r.crust.inner_pole) p = fb.ball_pole[p];
  for (Index& p : r.crust.outer_pole) p = fb.ball_pole[p];
  for (Index& p : r.power_shape.vertex_pole) p = fb.ball_pole[p];
}

void count_outputs(Result& r) {
  r.stats.crust_vertices = r.crust.vertices.size();
  r.stats.crust_faces = r.crust.faces.size();
  r.stats.power_shape_vertices = r.power_shape.vertex_pole.size();
  r.stats.power_shape_triangles = r.power_shape.triangles.size();
  r.stats.power_shape_edges = r.power_shape.edges.size();
}

// The poles the handle passes relabeled, as repairs and counts: outer ->
// inner fills a tunnel, inner -> outer cuts a bridge. Counted by net change,
// since a later pass may undo a flip of an earlier one.
void record_handle_repairs(const std::vector<PoleLabel>& before,
                           const std::vector<PoleLabel>& after, Result& r) {
  for (std::size_t p = 0; p < before.size(); ++p) {
    if (before[p] == after[p]) continue;
    const bool tunnel = after[p] == PoleLabel::Inner;
    r.repairs.push_back({tunnel ? Repair::Kind::TunnelFilled : Repair::Kind::BridgeCut,
                         static_cast<Index>(p)});
    ++(tunnel ? r.stats.tunnels_filled : r.stats.bridges_cut);
  }
}

// Fig. 8, then its labels settled (with the normals, if they pass the
// check); the poles settling changed, as repairs.
std::vector<PoleLabel> label(const std::vector<Point>& samples, const std::vector<Point>& normals,
                             const internal::PoleSet& poles,
                             const internal::PowerDiagram& diagram, const Options& o, Result& r,
                             const ProgressCallback& fig8) {
  const internal::DeepNeighbors deep =
      internal::deep_neighbors(poles, diagram, o.deep_intersection_cos);
  std::vector<PoleLabel> labels = internal::label_poles(samples, poles, diagram, deep, fig8);
  r.normals = internal::check_normals(samples, normals, poles, labels, o);
  if (!o.settle_labels) return labels;
  const std::vector<PoleLabel> before = labels;
  internal::settle_labels(samples, poles, diagram, deep,
                          internal::pole_normal_votes(samples, normals, poles, r.normals), labels);
  for (std::size_t p = 0; p < labels.size(); ++p) {
    if (before[p] == labels[p]) continue;
    r.repairs.push_back({Repair::Kind::LabelSettled, static_cast<Index>(p)});
    ++r.stats.labels_settled;
  }
  return labels;
}

void remove_first_handles(const internal::PoleSet& poles, const internal::PowerDiagram& diagram,
                          const Options& o, std::vector<PoleLabel>& labels, Result& r,
                          const ProgressCallback& report) {
  const std::vector<PoleLabel> before = labels;
  internal::remove_small_handles(poles, diagram, o.handle_factor, labels);
  report(Phase::Labeling, 0.6);
  internal::remove_thin_handles(poles, diagram, o.handle_factor, labels, report);
  record_handle_repairs(before, labels, r);
}

void remove_pieces(const internal::PoleSet& poles, const internal::PowerDiagram& diagram,
                   const Point& reference, const Options& o, std::vector<PoleLabel>& labels,
                   Result& r, const ProgressCallback& report) {
  const auto pieces =
      internal::remove_stray_pieces(poles, diagram, reference, o, labels, r.repairs, report);
  r.stats.components_removed = pieces.components_removed;
  r.stats.voids_filled = pieces.voids_filled;
}

// The sharp-corner pass can join two sheets of a thin part through the ball
// it drops (measured: one bridge in the bunny scans); the new diagram's
// small handles go as the first diagram's did.
void remove_new_handles(const internal::PoleSet& poles, const internal::PowerDiagram& diagram,
                        const Options& o, FinalBalls& balls, std::vector<PoleLabel>& labels,
                        Result& r) {
  const std::vector<PoleLabel> before = labels;
  internal::remove_small_handles(poles, balls.ball_pole, balls.radii, diagram, o.handle_factor,
                                 balls.labels);
  for (std::size_t b = 0; b < balls.ball_pole.size(); ++b)
    labels[balls.ball_pole[b]] = balls.labels[b];
  record_handle_repairs(before, labels, r);
}

// On the final diagram's balls; the sites then name poles.
void locate_handles(const internal::PoleSet& poles, const internal::PowerDiagram& diagram,
                    const FinalBalls& balls, Result& r) {
  const std::vector<double> pole_spacing = internal::pole_spacing(poles);
  std::vector<double> spacing(balls.ball_pole.size());
  for (std::size_t b = 0; b < spacing.size(); ++b) spacing[b] = pole_spacing[balls.ball_pole[b]];
  r.handles = internal::locate_handles(
      diagram, internal::LabeledBalls{balls.centers, balls.radii, spacing, balls.labels});
  for (HandleSite& site : r.handles) site.pole = static_cast<Index>(balls.ball_pole[site.pole]);
}

// With a second thread, the Delaunay triangulation of the samples starts
// while the noise estimate runs: it only waits if the estimate chooses to
// move or drop samples (300k ellipsoid, two threads: the estimate's
// 0.12 s off the run). One thread keeps one thread.
std::unique_ptr<internal::EarlyDelaunay> early_delaunay(const internal::PreparedSamples& prepared,
                                                        const Options& options) {
  const unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
  if (!options.noise_auto || threads < 2) return nullptr;
  return std::make_unique<internal::EarlyDelaunay>(prepared.samples, prepared.bounds,
                                                   options.box_scale);
}

FinalBalls all_balls(const internal::PoleSet& poles, const std::vector<PoleLabel>& labels) {
  FinalBalls fb{std::vector<std::int32_t>(poles.size()), poles.centers, poles.radii, labels};
  for (std::size_t p = 0; p < poles.size(); ++p) fb.ball_pole[p] = static_cast<std::int32_t>(p);
  return fb;
}

}  // namespace

Result reconstruct(const std::vector<Point>& points, const Options& options,
                   const ProgressCallback& progress) {
  return reconstruct_with_normals(points, {}, options, progress);
}

Result reconstruct_with_normals(const std::vector<Point>& points,
                                const std::vector<Point>& normals, const Options& options,
                                const ProgressCallback& progress) {
  validate(options);
  if (!normals.empty() && normals.size() != points.size())
    throw Error("got " + std::to_string(normals.size()) + " normals for " +
                std::to_string(points.size()) + " points");
  // Every parallel step below runs on at most options.threads workers.
  const internal::ThreadLimit threads(options.threads);
  Result r;
  PhaseClock clock(progress, r.stats);
  const ProgressCallback report = clock.callback();

  report(Phase::Preparing, 0.0);
  internal::PreparedSamples prepared = internal::prepare_samples(points);
  r.stats.input_points = points.size();
  r.options_used = options;
  std::unique_ptr<internal::EarlyDelaunay> early = early_delaunay(prepared, options);
  // One kd-tree for the estimate, the outlier test and the first smoothing
  // round (nearest_samples.h); it is part of the estimate's time.
  std::unique_ptr<internal::NearestSamples> nearest;
  if (options.noise_auto) {
    const auto start = std::chrono::steady_clock::now();
    nearest = std::make_unique<internal::NearestSamples>(prepared.samples);
    r.noise = internal::estimate_noise(prepared.samples, *nearest);
    r.options_used = internal::choose_noise_handling(options, r.noise);
    r.stats.noise_estimate_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  report(Phase::Preparing, 1.0);
  const Options& used = r.options_used;
  if (used.outlier_factor > 0 || used.smoothing_neighbors > 0) {
    early.reset();  // the samples are about to change
    if (!nearest) nearest = std::make_unique<internal::NearestSamples>(prepared.samples);
    // The smoothing reads the normals as they come: whether they point out
    // or in, the two sides of a gap or a thin part face away from each other.
    const std::vector<Point> oriented =
        used.normal_use == Options::NormalUse::Off
            ? std::vector<Point>{}
            : internal::sample_normals(normals, prepared.input_to_sample, prepared.samples.size());
    internal::denoise_samples(prepared, *nearest, used, oriented, r.stats, report);
  }
  nearest.reset();
  r.stats.samples = prepared.samples.size();
  r.stats.duplicates_merged = prepared.duplicates;

  internal::PoleSet poles =
      internal::compute_poles(prepared.samples, prepared.bounds, used, report, early.get(),
                              internal::constructed_samples(prepared));
  early.reset();
  r.stats.delaunay_cells = poles.delaunay_cells;
  internal::PowerDiagram diagram =
      internal::compute_power_diagram(poles.centers, poles.radii, report);
  // The labeling phase takes in the repairs of the labels (handles, stray
  // pieces): Fig. 8 reports up to 0.5 of it, the phase ends after them.
  const ProgressCallback fig8 = [&report](Phase phase, double fraction) {
    report(phase, 0.5 * fraction);
  };
  r.sample_normals =
      internal::sample_normals(normals, prepared.input_to_sample, prepared.samples.size());
  auto labels = label(prepared.samples, r.sample_normals, poles, diagram, used, r, fig8);
  remove_first_handles(poles, diagram, used, labels, r, report);
  remove_pieces(poles, diagram, prepared.bounds.center(), used, labels, r, report);
  report(Phase::Labeling, 1.0);

  FinalBalls balls = all_balls(poles, labels);
  if (refines(used)) {
    report(Phase::Refinement, 0.0);
    balls = refine_balls(poles, prepared.samples, diagram, labels, used, r.stats);
    // Its reports inside Refinement (never 0 or 1, which time the phase),
    // so that a cancel stops this diagram too.
    diagram = internal::compute_power_diagram(
        balls.centers, balls.radii,
        [&](Phase, double f) { report(Phase::Refinement, 0.1 + 0.8 * f); });
    if (r.stats.poles_same_side > 0)
      remove_new_handles(poles, diagram, used, balls, labels, r);
    report(Phase::Refinement, 1.0);
  }
  r.stats.power_cells = diagram.finite_cells;
  copy_poles(poles, balls, diagram, labels, r);
  if (std::find(balls.labels.begin(), balls.labels.end(), PoleLabel::Inner) == balls.labels.end())
    throw Error(r.stats.inner_poles == 0
                    ? "no pole was labeled inner: the points enclose no volume"
                    : "the sharp-corner pass, offset or simplification removed every inner ball");
  if (used.locate_handles) locate_handles(poles, diagram, balls, r);

  r.crust = internal::extract_crust(diagram, balls.labels, hole_filter(poles, balls, used),
                                    r.stats.degenerate_faces_dropped, r.stats.faces_omitted_holes,
                                    report);
  const double shape_seconds = extract_power_shape_early(diagram, poles, balls, r);
  clean_crust(used.weld_tolerance * prepared.bounds.diagonal().norm(),
              used.repair_self_intersections, r, report);
  report_power_shape(shape_seconds, r, report);
  map_balls_to_poles(balls, r);
  r.samples = std::move(prepared.samples);
  r.input_to_sample = std::move(prepared.input_to_sample);
  count_outputs(r);
  return r;
}

}  // namespace powercrust
