// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_summary.h"

namespace powercrust::app {

void print_summary(const Result& r, const SurfaceTopology& t, std::FILE* out) {
  const Statistics& s = r.stats;
  std::fprintf(out, "samples           %zu (%zu duplicates merged)\n", s.samples,
               s.duplicates_merged);
  std::fprintf(out, "poles             %zu (%zu inner, %zu outer, %zu hidden; %zu thinned)\n",
               s.poles, s.inner_poles, s.outer_poles, s.hidden_poles, s.poles_thinned);
  std::fprintf(out, "crust             %zu vertices, %zu faces (%zu welded, %zu dropped)\n",
               s.crust_vertices, s.crust_faces, s.crust_vertices_welded,
               s.degenerate_faces_dropped);
  std::fprintf(out, "power shape       %zu vertices, %zu triangles, %zu lone edges\n",
               s.power_shape_vertices, s.power_shape_triangles, s.power_shape_edges);
  std::fprintf(out, "non-manifold      %zu vertices split\n", s.non_manifold_vertices_split);
  std::fprintf(out, "closed 2-manifold %s, oriented %s, genus %ld, %zu component(s)\n",
               t.closed() && t.manifold() ? "yes" : "NO", t.oriented() ? "yes" : "NO",
               t.genus(), t.components);
}

}  // namespace powercrust::app
