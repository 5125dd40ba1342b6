// SPDX-License-Identifier: GPL-3.0-or-later
#include "run_summary_rows.h"

#include <cstdio>

#include "powercrust/progress.h"

namespace powercrust::report::internal {
namespace {

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

SummaryGroup counts(const Result& r) {
  const Statistics& s = r.stats;
  return {"Counts",
          {{"input points", grouped(s.input_points), "input-points"},
           {"samples used", grouped(r.samples.size()), "samples"},
           {"poles (inner / outer)", grouped(s.poles) + " (" + grouped(s.inner_poles) + " / " +
                                         grouped(s.outer_poles) + ")", ""},
           {"poles relabeled", grouped(r.repairs.size()), "repairs"},
           {"crust vertices", grouped(r.crust.vertices.size()), ""},
           {"crust faces (polygons)", grouped(r.crust.faces.size()), "crust-faces"},
           {"power shape triangles", grouped(r.power_shape.triangles.size()), ""},
           {"power shape lone edges", grouped(r.power_shape.edges.size()), ""}}};
}

SummaryGroup solid(const SurfaceTopology& t) {
  const bool valid = t.closed_oriented_manifold();
  return {"Solid",
          {{"closed", t.closed() ? "yes" : "no (" + grouped(t.boundary_edges) + " boundary edges)",
            "closed"},
           {"2-manifold, oriented", t.manifold() && t.oriented() ? "yes" : "no", ""},
           {"components", grouped(t.components), "components"},
           {"genus", valid ? std::to_string(t.genus()) : "undefined (not a closed surface)",
            "genus"},
           {"Euler characteristic", std::to_string(t.euler_characteristic), ""}}};
}

SummaryGroup phases(const Statistics& s) {
  SummaryGroup g{"Time per phase", {}};
  double total = 0;
  for (int p = 0; p < kPhaseCount; ++p) {
    total += s.phase_seconds[p];
    g.rows.push_back({phase_name(Phase(p)), seconds(s.phase_seconds[p]), ""});
  }
  g.rows.push_back({"reconstruction in all", seconds(total), "reconstruction-seconds"});
  return g;
}

}  // namespace

std::string grouped(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::vector<SummaryGroup> run_summary_groups(const Result& result, const SurfaceTopology& topology) {
  return {counts(result), solid(topology), phases(result.stats)};
}

}  // namespace powercrust::report::internal
