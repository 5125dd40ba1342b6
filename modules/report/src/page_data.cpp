// SPDX-License-Identifier: GPL-3.0-or-later
#include "page_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base64.h"
#include "page_markers.h"
#include "page_mesh.h"
#include "powercrust/mesh/surface_report.h"
#include "powercrust/report/json_text.h"
#include "run_summary_rows.h"
#include "vertex_clustering.h"

namespace powercrust::report::internal {
namespace {

// "key":"base64",... for each pair, each followed by a comma.
std::string arrays(std::initializer_list<std::pair<const char*, std::string>> named) {
  std::string out;
  for (const auto& [key, b64] : named) out += json_string(key) + ":" + json_string(b64) + ",";
  return out;
}

// `colours`: with the thickness and lfs values (the snapshot draws the
// crust plain and leaves them out).
std::string crust_json(const mesh::PolyMesh& crust, const PageBudget& budget, bool colours) {
  PageMesh page = crust_page_mesh(crust);
  if (!colours) page.values = {{}, {}};
  const std::size_t full = page.triangle_count();
  const bool thinned = cluster_vertices(page, budget.crust_triangles);
  return "{" +
         arrays({{"positions", base64_of(page.positions)},
                 {"indices", base64_of(page.triangles)}}) +
         (page.values[0].empty() ? "" : arrays({{"thickness", base64_of(page.values[0])}})) +
         (page.values[1].empty() ? "" : arrays({{"lfs", base64_of(page.values[1])}})) +
         "\"triangles\":" + std::to_string(full) +
         ",\"shown_triangles\":" + std::to_string(page.triangle_count()) +
         ",\"thinned\":" + (thinned ? "true" : "false") + "}";
}

std::string axis_json(const Result& result, const PageBudget& budget) {
  PageMesh page = medial_axis_page_mesh(result);
  const std::size_t full = page.triangle_count();
  const bool thinned = cluster_vertices(page, budget.axis_triangles);
  return "{" +
         arrays({{"positions", base64_of(page.positions)},
                 {"indices", base64_of(page.triangles)},
                 {"edges", base64_of(page.edges)},
                 {"radius", base64_of(page.values[0])}}) +
         "\"triangles\":" + std::to_string(full) +
         ",\"shown_triangles\":" + std::to_string(page.triangle_count()) +
         ",\"thinned\":" + (thinned ? "true" : "false") + "}";
}

std::string markers_json(const Result& result, const mesh::PolyMesh& crust, const PageBudget& b) {
  std::string out = "\"markers\":[";
  std::vector<MarkerLayer> layers = repair_markers(result, b.markers_per_kind);
  for (MarkerLayer& m : handle_markers(result, b.markers_per_kind)) layers.push_back(std::move(m));
  for (const MarkerLayer& m : layers) {
    if (out.back() != '[') out += ",";
    out += "{\"id\":" + json_string(m.id) + ",\"label\":" + json_string(m.label) +
           ",\"colour\":" + json_string(m.colour) + ",\"count\":" + std::to_string(m.count) +
           ",\"positions\":" + json_string(base64_of(m.positions)) + "}";
  }
  std::size_t edges = 0;
  const std::vector<float> segments = boundary_segments(crust, edges);
  return out + "],\"holes\":{\"edges\":" + std::to_string(edges) +
         ",\"segments\":" + json_string(base64_of(segments)) + "}";
}

std::string worst_json(const ReportContent& content) {
  std::vector<float> positions;
  double largest = 0;
  for (const WorstPoint& w : content.worst_points) {
    positions.insert(positions.end(), {float(w.position.x()), float(w.position.y()), float(w.position.z())});
    largest = std::max(largest, w.distance);
  }
  char label[96];
  std::snprintf(label, sizeof label, "Worst points to the reference (%zu, up to %.3g)",
                content.worst_points.size(), largest);
  return "\"worst\":{\"count\":" + std::to_string(content.worst_points.size()) +
         ",\"label\":" + json_string(label) + ",\"positions\":" + json_string(base64_of(positions)) + "}";
}

std::string summary_json(const std::vector<SummaryGroup>& groups) {
  std::string out = "\"summary\":[";
  for (const SummaryGroup& g : groups) {
    if (out.back() != '[') out += ",";
    out += "{\"title\":" + json_string(g.title) + ",\"rows\":[";
    for (std::size_t i = 0; i < g.rows.size(); ++i)
      out += std::string(i ? "," : "") + "[" + json_string(g.rows[i].key) + "," +
             json_string(g.rows[i].value) + "," + json_string(g.rows[i].id) + "]";
    out += "]}";
  }
  return out + "]";
}

std::string residuals_json(const ReportContent& content) {
  std::string out = "\"residuals\":{\"unit\":" + json_string(content.residual_unit) + ",\"scans\":[";
  for (std::size_t i = 0; i < content.scan_residuals.size(); ++i) {
    const ScanResidual& s = content.scan_residuals[i];
    out += std::string(i ? "," : "") + "{\"name\":" + json_string(s.name) +
           ",\"before\":" + json_number(s.before) + ",\"after\":" + json_number(s.after) + "}";
  }
  return out + "]}";
}

// The box of the crust and the samples (the camera frames it).
std::string bounds_json(const Result& result) {
  Point lo = Point::Constant(INFINITY), hi = Point::Constant(-INFINITY);
  for (const auto* list : {&result.crust.vertices, &result.samples})
    for (const Point& p : *list) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (!(lo.x() <= hi.x())) lo = hi = Point::Zero();
  const auto vec = [](const Point& p) {
    return "[" + json_number(p.x()) + "," + json_number(p.y()) + "," + json_number(p.z()) + "]";
  };
  return "\"bounds\":{\"min\":" + vec(lo) + ",\"max\":" + vec(hi) + "}";
}

std::string snapshot_json(const ReportContent& content) {
  if (!content.snapshot) return "false";
  return "{\"width\":" + std::to_string(content.snapshot_width) +
         ",\"height\":" + std::to_string(content.snapshot_height) + "}";
}

}  // namespace

std::string page_data_json(const Result& result, const mesh::PolyMesh& crust,
                           const ReportContent& content) {
  std::vector<SummaryGroup> groups = run_summary_groups(result, mesh::check_mesh(crust));
  groups.insert(groups.end(), content.extra_summary.begin(), content.extra_summary.end());
  const std::vector<float> samples = thinned_points(result.samples, content.budget.samples);
  return "{\"title\":" + json_string(content.title) +
         ",\"snapshot\":" + snapshot_json(content) + "," + bounds_json(result) +
         ",\"crust\":" + crust_json(crust, content.budget, !content.snapshot) +
         ",\"axis\":" + axis_json(result, content.budget) +
         ",\"samples\":{\"count\":" + std::to_string(result.samples.size()) +
         ",\"positions\":" + json_string(base64_of(samples)) + "}," +
         markers_json(result, crust, content.budget) + "," + worst_json(content) + "," +
         summary_json(groups) + "," + residuals_json(content) + "}";
}

}  // namespace powercrust::report::internal
