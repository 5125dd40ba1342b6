// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline of §5, one step per file:
//   input_preparation -> delaunay_poles -> power_diagram -> labeling
//   -> crust_extraction -> power_shape
#include <chrono>

#include "internal/crust_cleanup.h"
#include "internal/crust_extraction.h"
#include "internal/labeling.h"
#include "internal/pole_set.h"
#include "internal/power_diagram.h"
#include "internal/power_shape.h"
#include "internal/prepared_samples.h"
#include "powercrust/error.h"
#include "powercrust/reconstruct.h"

namespace powercrust {
namespace {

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

void copy_poles(const internal::PoleSet& ps, const internal::PowerDiagram& pd,
                const std::vector<PoleLabel>& labels, Result& r) {
  r.poles.resize(ps.size());
  for (std::size_t p = 0; p < ps.size(); ++p) {
    r.poles[p] = {ps.centers[p], ps.radii[p], labels[p], pd.hidden[p] != 0};
    r.stats.hidden_poles += pd.hidden[p] != 0;
    r.stats.inner_poles += labels[p] == PoleLabel::Inner;
    r.stats.outer_poles += labels[p] == PoleLabel::Outer;
  }
  r.pole_sample_offsets = ps.sample_offsets;
  r.pole_samples = ps.samples;
  r.stats.poles = ps.size();
}

void clean_crust(double tolerance, Result& r) {
  internal::CleanupCounts counts;
  internal::weld_short_edges(r.crust, tolerance, counts);
  internal::split_non_manifold_vertices(r.crust, counts);
  r.stats.crust_vertices_welded = counts.vertices_welded;
  r.stats.degenerate_faces_dropped += counts.faces_dropped;
  r.stats.non_manifold_vertices_split = counts.vertices_duplicated;
}

void count_outputs(Result& r) {
  r.stats.crust_vertices = r.crust.vertices.size();
  r.stats.crust_faces = r.crust.faces.size();
  r.stats.power_shape_vertices = r.power_shape.vertex_pole.size();
  r.stats.power_shape_triangles = r.power_shape.triangles.size();
  r.stats.power_shape_edges = r.power_shape.edges.size();
}

}  // namespace

Result reconstruct(const std::vector<Point>& points, const Options& options,
                   const ProgressCallback& progress) {
  validate(options);
  Result r;
  PhaseClock clock(progress, r.stats);
  const ProgressCallback report = clock.callback();

  report(Phase::Preparing, 0.0);
  internal::PreparedSamples prepared = internal::prepare_samples(points);
  r.stats.input_points = points.size();
  r.stats.samples = prepared.samples.size();
  r.stats.duplicates_merged = prepared.duplicates;
  report(Phase::Preparing, 1.0);

  const internal::PoleSet poles =
      internal::compute_poles(prepared.samples, prepared.bounds, options, report);
  r.stats.delaunay_cells = poles.delaunay_cells;
  const internal::PowerDiagram diagram =
      internal::compute_power_diagram(poles.centers, poles.radii, report);
  r.stats.power_cells = diagram.finite_cells;
  const auto labels = internal::label_poles(prepared.samples, poles, diagram, options, report);
  copy_poles(poles, diagram, labels, r);
  if (r.stats.inner_poles == 0)
    throw Error("no pole was labeled inner: the points enclose no volume");

  r.crust = internal::extract_crust(diagram, labels, r.stats.degenerate_faces_dropped, report);
  clean_crust(options.weld_tolerance * prepared.bounds.diagonal().norm(), r);
  r.power_shape = internal::extract_power_shape(diagram, labels, report);
  r.samples = std::move(prepared.samples);
  r.input_to_sample = std::move(prepared.input_to_sample);
  count_outputs(r);
  return r;
}

}  // namespace powercrust
