// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The JSON object the page's viewer (web/report.js) reads from #pc-data:
// meshes and points as base64 typed arrays, markers, summary, residuals.
#include <string>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/report/html_report.h"
#include "powercrust/result.h"

namespace powercrust::report::internal {

std::string page_data_json(const Result& result, const mesh::PolyMesh& crust,
                           const ReportContent& content);

}  // namespace powercrust::report::internal
