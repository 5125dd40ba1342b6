// SPDX-License-Identifier: GPL-3.0-or-later
// Result.stats and Result.phase_seconds: powercrust::Statistics as dicts.
#include "powercrust/progress.h"
#include "result_object.h"

namespace py = pybind11;

namespace powercrust::python {

py::dict ResultObject::stats() const {
  const Statistics& s = r_->stats;
  py::dict d;
#define POWERCRUST_STAT(name) d[#name] = s.name;
  POWERCRUST_STAT(input_points) POWERCRUST_STAT(samples) POWERCRUST_STAT(duplicates_merged)
  POWERCRUST_STAT(outliers_removed) POWERCRUST_STAT(samples_smoothed)
  POWERCRUST_STAT(mean_smoothing_shift) POWERCRUST_STAT(edge_samples_added)
  POWERCRUST_STAT(noise_estimate_seconds)
  POWERCRUST_STAT(delaunay_cells) POWERCRUST_STAT(poles)
  POWERCRUST_STAT(hidden_poles) POWERCRUST_STAT(inner_poles) POWERCRUST_STAT(outer_poles)
  POWERCRUST_STAT(power_cells) POWERCRUST_STAT(poles_discarded_noise)
  POWERCRUST_STAT(samples_without_poles) POWERCRUST_STAT(poles_same_side)
  POWERCRUST_STAT(poles_thinned) POWERCRUST_STAT(labels_settled) POWERCRUST_STAT(tunnels_filled) POWERCRUST_STAT(bridges_cut)
  POWERCRUST_STAT(components_removed) POWERCRUST_STAT(voids_filled)
  POWERCRUST_STAT(faces_omitted_holes) POWERCRUST_STAT(balls_dropped_offset)
  POWERCRUST_STAT(poles_unstable) POWERCRUST_STAT(poles_redundant) POWERCRUST_STAT(crust_vertices)
  POWERCRUST_STAT(crust_faces) POWERCRUST_STAT(degenerate_faces_dropped)
  POWERCRUST_STAT(crust_vertices_welded) POWERCRUST_STAT(non_manifold_vertices_split)
  POWERCRUST_STAT(crust_vertices_separated) POWERCRUST_STAT(crust_self_intersections_found)
  POWERCRUST_STAT(crust_self_intersections_left) POWERCRUST_STAT(crust_faces_retriangulated)
  POWERCRUST_STAT(power_shape_vertices)
  POWERCRUST_STAT(power_shape_triangles) POWERCRUST_STAT(power_shape_edges)
#undef POWERCRUST_STAT
  // Options::noise_auto: what was measured and what ran.
  d["noise_measured"] = r_->noise.measured;
  d["noise_level"] = r_->noise.level;
  d["outlier_fraction"] = r_->noise.outlier_fraction;
  d["noise_lambda_used"] = r_->options_used.noise_lambda;
  d["outlier_factor_used"] = r_->options_used.outlier_factor;
  d["smoothing_neighbors_used"] = r_->options_used.smoothing_neighbors;
  // Options::normal_use: the normals given, as checked.
  d["normals_given"] = r_->normals.samples;
  d["normals_agreement"] = r_->normals.agreement;
  d["normals_used"] = r_->normals.used;
  d["normals_flipped"] = r_->normals.flipped;
  return d;
}

// Keyed by the Phase enum's Python names, lower case (Phase.PowerDiagram ->
// "power_diagram"); a phase that did not run has 0.
py::dict ResultObject::phase_seconds() const {
  static const char* const names[kPhaseCount] = {"preparing",    "denoising", "delaunay",
                                                 "poles",        "power_diagram", "labeling",
                                                 "refinement",   "crust",     "power_shape"};
  py::dict d;
  for (int i = 0; i < kPhaseCount; ++i) d[names[i]] = r_->stats.phase_seconds[i];
  return d;
}

}  // namespace powercrust::python
