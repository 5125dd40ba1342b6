// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_json.h"

#include "powercrust/progress.h"
#include "powercrust/report/json_text.h"

namespace powercrust::app {
namespace {

using report::json_number;
using report::json_string;

// A JSON object written field by field: {"key": value, ...}.
class Object {
 public:
  Object& raw(const char* key, const std::string& value) {
    text_ += (text_.size() > 1 ? ", " : "") + json_string(key) + ": " + value;
    return *this;
  }
  Object& count(const char* key, std::size_t value) { return raw(key, std::to_string(value)); }
  Object& real(const char* key, double value) { return raw(key, json_number(value)); }
  Object& flag(const char* key, bool value) { return raw(key, value ? "true" : "false"); }
  Object& text(const char* key, const std::string& value) { return raw(key, json_string(value)); }
  std::string str() const { return text_ + "}"; }

 private:
  std::string text_ = "{";
};

std::string point(const Point& p) {
  return "[" + json_number(p.x()) + ", " + json_number(p.y()) + ", " + json_number(p.z()) + "]";
}

std::string noise(const Result& r) {
  const Options& o = r.options_used;
  return Object()
      .flag("measured", r.noise.measured)
      .count("probes", r.noise.probes)
      .real("level", r.noise.level)
      .real("outlier_fraction", r.noise.outlier_fraction)
      .real("lambda", o.noise_lambda)
      .real("outlier_factor", o.outlier_factor)
      .count("smoothing_neighbors", o.smoothing_neighbors)
      .count("outliers_removed", r.stats.outliers_removed)
      .count("samples_smoothed", r.stats.samples_smoothed)
      .real("mean_smoothing_shift", r.stats.mean_smoothing_shift)
      .count("edge_samples_added", r.stats.edge_samples_added)
      .real("estimate_seconds", r.stats.noise_estimate_seconds)
      .str();
}

std::string normals(const NormalCheck& n) {
  return Object()
      .count("samples", n.samples)
      .count("pairs", n.pairs)
      .real("agreement", n.agreement)
      .flag("used", n.used)
      .flag("flipped", n.flipped)
      .str();
}

// The options that decide the output (the thread count does not).
std::string options(const Options& o) {
  return Object()
      .real("box_scale", o.box_scale)
      .real("deep_intersection_cos", o.deep_intersection_cos)
      .real("pole_thinning", o.pole_thinning)
      .flag("noise_auto", o.noise_auto)
      .flag("sharp_corners", o.sharp_corners)
      .real("hole_factor", o.hole_factor)
      .real("offset", o.offset)
      .real("simplify_epsilon", o.simplify_epsilon)
      .real("simplify_delta", o.simplify_delta)
      .flag("settle_labels", o.settle_labels)
      .text("normal_use", normal_use_name(o.normal_use))
      .real("handle_factor", o.handle_factor)
      .real("min_component_volume", o.min_component_volume)
      .flag("keep_voids", o.keep_voids)
      .real("weld_tolerance", o.weld_tolerance)
      .flag("repair_self_intersections", o.repair_self_intersections)
      .str();
}

std::string poles(const Statistics& s) {
  return Object()
      .count("total", s.poles)
      .count("inner", s.inner_poles)
      .count("outer", s.outer_poles)
      .count("hidden", s.hidden_poles)
      .count("thinned", s.poles_thinned)
      .count("discarded_noise", s.poles_discarded_noise)
      .count("samples_without_poles", s.samples_without_poles)
      .count("same_side", s.poles_same_side)
      .str();
}

std::string repairs(const Statistics& s) {
  return Object()
      .count("labels_settled", s.labels_settled)
      .count("tunnels_filled", s.tunnels_filled)
      .count("bridges_cut", s.bridges_cut)
      .count("components_removed", s.components_removed)
      .count("voids_filled", s.voids_filled)
      .count("faces_omitted_holes", s.faces_omitted_holes)
      .count("balls_dropped_offset", s.balls_dropped_offset)
      .count("poles_unstable", s.poles_unstable)
      .count("poles_redundant", s.poles_redundant)
      .str();
}

std::string crust(const Statistics& s, const SurfaceTopology& t) {
  return Object()
      .count("vertices", s.crust_vertices)
      .count("faces", s.crust_faces)
      .count("welded", s.crust_vertices_welded)
      .count("dropped", s.degenerate_faces_dropped)
      .count("non_manifold_vertices_split", s.non_manifold_vertices_split)
      .count("touching_vertices_parted", s.crust_vertices_separated)
      .count("self_intersections_found", s.crust_self_intersections_found)
      .count("self_intersections_left", s.crust_self_intersections_left)
      .count("faces_retriangulated", s.crust_faces_retriangulated)
      .flag("closed_2_manifold", t.closed() && t.manifold())
      .flag("oriented", t.oriented())
      .raw("genus", std::to_string(t.genus()))
      .count("components", t.components)
      .flag("valid", t.closed_oriented_manifold() && s.crust_self_intersections_left == 0)
      .str();
}

std::string power_shape(const Statistics& s) {
  return Object()
      .count("vertices", s.power_shape_vertices)
      .count("triangles", s.power_shape_triangles)
      .count("edges", s.power_shape_edges)
      .str();
}

// [{"kind": "bridge", "center": [...], "radius": r, "spacings": s, "loops": n}, ...]
std::string handles(const std::vector<HandleSite>& sites) {
  std::string out = "[";
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const HandleSite& h = sites[i];
    out += (i ? ", " : "") +
           Object()
               .text("kind", h.kind == HandleSite::Kind::Bridge ? "bridge" : "tunnel")
               .raw("center", point(h.center))
               .real("radius", h.radius)
               .real("spacings", h.size)
               .count("loops", h.loops)
               .str();
  }
  return out + "]";
}

std::string seconds(const Statistics& s, const RunJsonInput& run) {
  Object out;
  for (int i = 0; i < kPhaseCount; ++i) out.real(phase_name(Phase(i)), s.phase_seconds[std::size_t(i)]);
  return out.real("writing", run.write_seconds).real("total", run.total_seconds).str();
}

std::string strings(const std::vector<std::string>& list) {
  std::string out = "[";
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + json_string(list[i]);
  return out + "]";
}

}  // namespace

std::string run_json(const RunJsonInput& run, const Result& r, const SurfaceTopology& topology) {
  const Statistics& s = r.stats;
  Object top;
  top.text("input", run.input)
      .count("points_read", run.points_read)
      .count("skipped_nonfinite", run.skipped_nonfinite)
      .count("samples", s.samples)
      .count("duplicates_merged", s.duplicates_merged)
      .raw("noise", noise(r))
      .raw("normals", normals(r.normals))
      .raw("options", options(r.options_used))
      .raw("poles", poles(s))
      .raw("repairs", repairs(s))
      .raw("crust", crust(s, topology))
      .raw("power_shape", power_shape(s));
  if (r.options_used.locate_handles) top.raw("handles", handles(r.handles));
  return top.raw("seconds", seconds(s, run)).raw("outputs", strings(run.outputs)).str() + "\n";
}

}  // namespace powercrust::app
