// SPDX-License-Identifier: GPL-3.0-or-later
#include "report_content.h"

#include <cstdio>
#include <filesystem>

#include "report_outputs.h"

namespace scan2solid::app {
namespace {

namespace pr = powercrust::report;

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

pr::SummaryGroup scans_group(const PipelineReport& r, double scale, const std::string& unit) {
  char spacing[64];
  std::snprintf(spacing, sizeof spacing, "%.4g %s", r.spacing * scale, unit.c_str());
  pr::SummaryGroup g{"Scans",
                     {{"scans", std::to_string(r.scans.size()), "scans"},
                      {"points read", std::to_string(r.points_read), ""},
                      {"after outlier removal", std::to_string(r.points_kept), ""},
                      {"after merging", std::to_string(r.points_merged), ""},
                      {"sample spacing per scan", spacing, ""}}};
  for (int s = 0; s < kStageCount; ++s)
    g.rows.push_back({std::string("time: ") + stage_name(Stage(s)), seconds(r.stage_seconds[s]), ""});
  return g;
}

}  // namespace

pr::ReportContent report_content(const RunSummary& summary) {
  const PipelineReport& r = summary.pipeline;
  // As the text summary: millimetres for metric scans (spacing below 1 cm).
  const bool metric = r.spacing > 0 && r.spacing < 0.01;
  const double scale = metric ? 1e3 : 1;
  pr::ReportContent content;
  content.title = "scan2solid: " + std::filesystem::path(summary.input).filename().string();
  content.residual_unit = metric ? "mm" : "input units";
  for (const ScanSummary& s : r.scans)
    content.scan_residuals.push_back(
        {s.name, s.alignment.residual_before * scale, s.alignment.residual_after * scale});
  content.extra_summary = {scans_group(r, scale, content.residual_unit),
                           powercrust::app::practical_parts_group(summary.crust.removed)};
  return content;
}

}  // namespace scan2solid::app
