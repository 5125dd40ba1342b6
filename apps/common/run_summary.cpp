// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_summary.h"

namespace powercrust::app {
namespace {

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

std::string line(const char* format, std::size_t a, std::size_t b = 0) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

}  // namespace

std::string handle_sites_line(const std::vector<HandleSite>& sites) {
  if (sites.empty()) return "handles kept      none";
  std::size_t count[2] = {0, 0};
  double thinnest[2] = {0, 0};
  for (const HandleSite& h : sites) {
    const int k = h.kind == HandleSite::Kind::Bridge ? 0 : 1;
    if (count[k] == 0 || h.size < thinnest[k]) thinnest[k] = h.size;
    count[k] += h.loops;
  }
  char text[200];
  std::snprintf(text, sizeof text,
                "handles kept      %zu bridges (thinnest %.3g spacings), %zu tunnels (%.3g)",
                count[0], thinnest[0], count[1], thinnest[1]);
  return text;
}

std::vector<std::string> handle_site_lines(const std::vector<HandleSite>& sites, std::size_t limit) {
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < sites.size() && k < limit; ++k) {
    const HandleSite& h = sites[k];
    char text[200];
    std::snprintf(text, sizeof text, "  %s at (%.6g, %.6g, %.6g), ball radius %.4g (%.1f spacings)%s",
                  h.kind == HandleSite::Kind::Bridge ? "bridge" : "tunnel", h.center.x(),
                  h.center.y(), h.center.z(), h.radius, h.size,
                  h.loops > 1 ? (", closes " + std::to_string(h.loops) + " loops").c_str() : "");
    lines.push_back(text);
  }
  return lines;
}

std::string noise_estimate_line(const Result& r) {
  const NoiseEstimate& e = r.noise;
  const Options& o = r.options_used;
  std::string chosen;
  if (o.noise_lambda > 0) chosen += ", the test (lambda " + number(o.noise_lambda) + ")";
  if (o.outlier_factor > 0) chosen += ", outliers";
  if (o.smoothing_neighbors > 0) chosen += ", smoothing " + std::to_string(o.smoothing_neighbors);
  char text[200];
  std::snprintf(text, sizeof text, "noise estimate    level %.3g, outliers %.2g%% of %zu samples: %s",
                e.level, 100.0 * e.outlier_fraction, e.probes,
                chosen.empty() ? "clean, nothing done" : chosen.c_str() + 2);
  return text;
}

std::string normals_line(const NormalCheck& n) {
  char text[200];
  std::snprintf(text, sizeof text, "normals           %zu samples, %.1f%% agree with the labeling: %s",
                n.samples, 100.0 * n.agreement,
                n.used ? (n.flipped ? "used, flipped" : "used") : "ignored");
  return text;
}

std::vector<std::string> practical_part_report(const Result& r) {
  const Statistics& s = r.stats;
  const Options& o = r.options_used;
  std::vector<std::string> lines;
  if (r.noise.measured) lines.push_back(noise_estimate_line(r));
  // Without smoothing, the edge points come with the outlier removal.
  if (o.outlier_factor > 0 && o.smoothing_neighbors == 0 && s.edge_samples_added > 0)
    lines.push_back(line("outliers          %zu samples removed; %zu added on sharp edges",
                         s.outliers_removed, s.edge_samples_added));
  else if (o.outlier_factor > 0)
    lines.push_back(line("outliers          %zu samples removed", s.outliers_removed));
  if (o.smoothing_neighbors > 0) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "smoothing         %zu samples moved, %.3g on average; %zu added on sharp edges",
                  s.samples_smoothed, s.mean_smoothing_shift, s.edge_samples_added);
    lines.push_back(text);
  }
  if (o.noise_lambda > 0)
    lines.push_back(line("noise test        %zu poles discarded, %zu samples without poles",
                         s.poles_discarded_noise, s.samples_without_poles));
  if (o.sharp_corners)
    lines.push_back(line("sharp corners     %zu second poles dropped (labeled as the first)",
                         s.poles_same_side));
  if (r.normals.samples > 0) lines.push_back(normals_line(r.normals));
  if (o.settle_labels)
    lines.push_back(line("settled labels    %zu poles relabeled", s.labels_settled));
  if (o.handle_factor > 0)
    lines.push_back(line("small handles     %zu tunnels filled, %zu bridges cut", s.tunnels_filled,
                         s.bridges_cut));
  if (o.min_component_volume > 0 || !o.keep_voids)
    lines.push_back(line("stray pieces      %zu components removed, %zu voids filled",
                         s.components_removed, s.voids_filled));
  if (o.hole_factor > 0)
    lines.push_back(line("holes             %zu crust faces omitted", s.faces_omitted_holes));
  if (o.offset != 0)
    lines.push_back(line("offset            %zu balls dropped (radius <= 0)", s.balls_dropped_offset));
  if (o.simplify_epsilon > 0)
    lines.push_back(line("simplification    %zu unstable, %zu redundant balls removed",
                         s.poles_unstable, s.poles_redundant));
  return lines;
}

void print_summary(const Result& r, const SurfaceTopology& t, std::FILE* out) {
  const Statistics& s = r.stats;
  const Options& o = r.options_used;
  std::fprintf(out, "samples           %zu (%zu duplicates merged)\n", s.samples,
               s.duplicates_merged);
  std::fprintf(out, "poles             %zu (%zu inner, %zu outer, %zu hidden; %zu thinned)\n",
               s.poles, s.inner_poles, s.outer_poles, s.hidden_poles, s.poles_thinned);
  std::fprintf(out, "crust             %zu vertices, %zu faces (%zu welded, %zu dropped)\n",
               s.crust_vertices, s.crust_faces, s.crust_vertices_welded,
               s.degenerate_faces_dropped);
  std::fprintf(out, "power shape       %zu vertices, %zu triangles, %zu lone edges\n",
               s.power_shape_vertices, s.power_shape_triangles, s.power_shape_edges);
  std::fprintf(out, "non-manifold      %zu vertices split, %zu touching vertices parted\n",
               s.non_manifold_vertices_split, s.crust_vertices_separated);
  std::fprintf(out, "self-intersection %zu triangle pairs repaired (%zu left), %zu faces retriangulated\n",
               s.crust_self_intersections_found - s.crust_self_intersections_left,
               s.crust_self_intersections_left, s.crust_faces_retriangulated);
  for (const std::string& l : practical_part_report(r)) std::fprintf(out, "%s\n", l.c_str());
  if (o.locate_handles) {
    std::fprintf(out, "%s\n", handle_sites_line(r.handles).c_str());
    for (const std::string& l : handle_site_lines(r.handles, 10)) std::fprintf(out, "%s\n", l.c_str());
  }
  std::fprintf(out, "closed 2-manifold %s, oriented %s, genus %ld, %zu component(s)\n",
               t.closed() && t.manifold() ? "yes" : "NO", t.oriented() ? "yes" : "NO",
               t.genus(), t.components);
}

int solid_exit_code(const char* app, const SurfaceTopology& topology, const Statistics& stats) {
  const std::size_t crossings = stats.crust_self_intersections_left;
  if (crossings > 0)
    std::fprintf(stderr,
                 "%s: the crust keeps %zu crossing or touching triangle pairs: not a valid solid\n",
                 app, crossings);
  return topology.closed_oriented_manifold() && crossings == 0 ? 0 : 2;
}

}  // namespace powercrust::app
