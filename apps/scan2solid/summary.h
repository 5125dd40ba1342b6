// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a scan2solid run did, for people (text) and for scripts (JSON).
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "powercrust/scan/handle_support.h"
#include "powercrust/scan/pipeline.h"
#include "scan_namespace.h"
#include "powercrust/progress.h"
#include "powercrust/surface_check.h"

namespace scan2solid {

struct CrustSummary {
  std::size_t samples = 0;  // distinct points the power crust used
  std::size_t vertices = 0, faces = 0;
  powercrust::SurfaceTopology topology;
  std::vector<std::string> removed;  // what the practical parts removed, a line each
  std::size_t components_removed = 0, voids_filled = 0;  // stray pieces
  std::size_t labels_settled = 0;                        // label settling
  std::size_t tunnels_filled = 0, bridges_cut = 0;       // small handles
  // Triangle pairs of the crust as written that crossed, touched or came
  // nearer than the clearance, before the repair and after it.
  std::size_t self_intersections_found = 0, self_intersections_left = 0;
  // Where each handle and tunnel the solid keeps is thinnest, and which
  // scans sampled the surface there (Options::locate_handles).
  bool handles_located = false;
  std::string handles_line;            // "handles kept      ..." (run_summary.h)
  std::vector<HandleSupport> handles;  // thinnest first
  std::array<double, powercrust::kPhaseCount> phase_seconds{};
  // Options::noise_auto: what was measured and the noise handling that ran.
  powercrust::NoiseEstimate noise;
  double noise_lambda = 0, outlier_factor = 0;
  unsigned smoothing_neighbors = 0;
  // Options::normal_use: the merged scans' normals, as checked.
  powercrust::NormalCheck normals;
};

struct RunSummary {
  std::string input;  // the conf file, or the first point file
  PipelineReport pipeline;
  bool has_crust = false;
  CrustSummary crust;
  double write_seconds = 0;
  double total_seconds = 0;
  std::vector<std::string> outputs;
};

// Lengths are shown in millimetres when the scans look metric (spacing
// below 1 cm), otherwise in the input's units.
void print_summary(const RunSummary& summary, std::FILE* out);

// The same facts as one JSON object; lengths in the input's units, NaN as
// null.
std::string summary_json(const RunSummary& summary);

}  // namespace scan2solid
