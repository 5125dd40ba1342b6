// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A still PNG of the solid and its medial axis side by side from a fixed
// view. It is the report page in snapshot mode, photographed by headless
// Chromium with WebGL on SwiftShader (a CPU renderer): the same three.js
// code and colours as the interactive report, no display and no GPU needed,
// and no second renderer to keep in step. (VTK's offscreen rendering, which
// PCL brings, needs an OSMesa or EGL build of VTK; Debian 12's VTK 9.1 is
// built for X11 only, so it would still need an X server such as Xvfb.)
#include <string>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/report/html_report.h"
#include "powercrust/result.h"

namespace powercrust::report {

struct SnapshotOptions {
  // Pixels, both halves together. Every pixel costs SwiftShader (a CPU)
  // time; 1200 x 600 keeps a bunny snapshot to a few seconds.
  int width = 1200, height = 600;
  // The browser; empty: $POWERCRUST_CHROMIUM, else the first of chromium,
  // chromium-browser, google-chrome found in PATH.
  std::string chromium;
  double timeout_seconds = 120;  // the browser is stopped after this
};

// The Chromium executable that write_snapshot would run. Throws
// powercrust::Error (one line: what to install) when there is none.
std::string find_chromium(const SnapshotOptions& options = {});

// Writes the PNG atomically. Throws powercrust::Error("cannot write PATH:
// ...") when Chromium is missing, fails or times out.
void write_snapshot(const Result& result, const mesh::PolyMesh& crust, ReportContent content,
                    const std::string& png_path, const SnapshotOptions& options = {});

}  // namespace powercrust::report
