// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A run as one self-contained HTML page that opens from disk with no
// network: an interactive three.js view (orbit, zoom, pan) of the crust
// (flat shaded, optionally coloured by the vertex properties thickness and
// lfs), the medial axis (the power shape coloured by ball radius, lone edges
// as lines) and the input samples, each a layer to toggle; markers where the
// run changed the solid (Result::repairs, holes left open, worst points to a
// reference); the run summary; for scans, the alignment residual per scan.
// three.js (MIT, modules/report/vendor/three) and the data are inlined.
// Meshes too big for a browser are thinned for the page only.
#include <cstddef>
#include <string>
#include <vector>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/result.h"

namespace powercrust::report {

struct SummaryRow {
  std::string key, value;
  std::string id;  // if set, the value's element gets the id "pc-" + id
};

struct SummaryGroup {
  std::string title;
  std::vector<SummaryRow> rows;
};

// Median alignment residual of one scan before and after the refinement
// (NaN: no overlap), for the bar chart.
struct ScanResidual {
  std::string name;
  double before = 0, after = 0;
};

// A crust point far from a reference surface, with that distance.
struct WorstPoint {
  Point position;
  double distance = 0;
};

// What the page may hold; the files on disk are not affected. Above these
// counts the crust and the medial axis are merged per grid cell (vertex
// clustering: shapes stay, thin sheets look blocky) and the samples are
// thinned evenly. The defaults keep a report
// below about 25 MB and let a software-rendered browser draw it in seconds.
struct PageBudget {
  std::size_t crust_triangles = 300000;
  std::size_t axis_triangles = 250000;
  std::size_t samples = 200000;
  std::size_t markers_per_kind = 20000;
};

struct ReportContent {
  std::string title = "Power crust";
  // Shown after the run's own counts (input, options, app-specific facts).
  std::vector<SummaryGroup> extra_summary;
  std::vector<ScanResidual> scan_residuals;  // empty: no chart
  std::string residual_unit = "input units";
  std::vector<WorstPoint> worst_points;      // empty: no such layer
  PageBudget budget;
  // Draw the solid and the medial axis side by side from a fixed view, with
  // no controls, on a canvas of this size (the page write_snapshot
  // photographs).
  bool snapshot = false;
  int snapshot_width = 1200, snapshot_height = 600;
};

// The page's HTML. `crust` is crust_mesh(result) (its thickness and lfs
// properties colour the crust; holes are its boundary edges).
std::string html_report(const Result& result, const mesh::PolyMesh& crust,
                        const ReportContent& content);

// Writes html_report(...) to path atomically (a temporary file renamed
// when complete). Throws powercrust::Error("cannot write PATH: ...").
void write_html_report(const Result& result, const mesh::PolyMesh& crust,
                       const ReportContent& content, const std::string& path);

// The same, building crust_mesh(result) itself.
void write_html_report(const Result& result, const ReportContent& content,
                       const std::string& path);

}  // namespace powercrust::report
