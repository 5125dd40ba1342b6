// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// --report FILE.html and --snapshot FILE.png, shared by both apps: the
// options, the checks made before the work starts, and the writing.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/report/html_report.h"
#include "powercrust/result.h"

namespace powercrust::app {

struct ReportOutputs {
  std::string report;     // .html; empty: none
  std::string snapshot;   // .png; empty: none
  std::string reference;  // a mesh file; the report marks the crust's worst points to it
};

void add_report_options(CLI::App& cli, ReportOutputs& outputs);

// Before the work: the extensions, the folders, and Chromium for a
// snapshot. Throws powercrust::Error. `created` is a folder the app will
// create itself (its default output folder), or empty.
void check_report_outputs(const ReportOutputs& outputs, const std::string& created = {});

// The lines of practical_part_report ("noise test   812 poles ...") as a
// summary group of the page.
report::SummaryGroup practical_parts_group(const std::vector<std::string>& lines);

// content.worst_points: the 50 crust vertices farthest from the reference
// mesh's vertices, if outputs.reference is set (read here).
void add_worst_points(const ReportOutputs& outputs, const mesh::PolyMesh& crust,
                      report::ReportContent& content);

// Writes the report and the snapshot that were asked for (with
// add_worst_points); returns the paths written, in that order.
std::vector<std::string> write_report_outputs(const ReportOutputs& outputs, const Result& result,
                                              const mesh::PolyMesh& crust,
                                              report::ReportContent content);

}  // namespace powercrust::app
