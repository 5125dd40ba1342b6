// SPDX-License-Identifier: GPL-3.0-or-later
// summary_json: a tiny hand-written JSON writer (no JSON library in the
// dependency list, and the summary is flat enough).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "summary.h"

namespace scan2solid {
namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\')
      out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
    } else
      out += c;
  }
  return out + "\"";
}

std::string number(double value) {
  if (!std::isfinite(value)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string strings(const std::vector<std::string>& list) {
  std::string out = "[";
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + quoted(list[i]);
  return out + "]";
}

void write_scans(std::ostream& out, const PipelineReport& r) {
  out << "  \"scans\": [\n";
  for (std::size_t i = 0; i < r.scans.size(); ++i) {
    const ScanSummary& s = r.scans[i];
    out << "    {\"name\": " << quoted(s.name) << ", \"points\": " << s.points_read
        << ", \"kept\": " << s.points_kept << ", \"neighbours\": " << s.alignment.neighbours.size()
        << ", \"residual_before\": " << number(s.alignment.residual_before)
        << ", \"residual_after\": " << number(s.alignment.residual_after)
        << ", \"overlap_after\": " << number(s.alignment.overlap_after)
        << ", \"moved\": " << number(s.alignment.moved) << "}"
        << (i + 1 < r.scans.size() ? "," : "") << "\n";
  }
  out << "  ],\n";
}

void write_points(std::ostream& out, const PipelineReport& r) {
  out << "  \"points_read\": " << r.points_read << ",\n  \"points_kept\": " << r.points_kept
      << ",\n  \"points_merged\": " << r.points_merged << ",\n  \"spacing\": " << number(r.spacing)
      << ",\n  \"merge_leaf\": " << number(r.leaf)
      << ",\n  \"merged_spacing\": " << number(r.merged_spacing) << ",\n";
}

void write_crust(std::ostream& out, const CrustSummary& c) {
  const auto& t = c.topology;
  out << "  \"crust\": {\"samples\": " << c.samples << ", \"vertices\": " << c.vertices
      << ", \"faces\": " << c.faces
      << ", \"closed_2_manifold\": " << (t.closed() && t.manifold() ? "true" : "false")
      << ", \"oriented\": " << (t.oriented() ? "true" : "false") << ", \"genus\": " << t.genus()
      << ", \"components\": " << t.components
      << ", \"components_removed\": " << c.components_removed
      << ", \"voids_filled\": " << c.voids_filled << "},\n";
}

void write_times(std::ostream& out, const RunSummary& s) {
  out << "  \"seconds\": {";
  for (int i = 0; i < kStageCount; ++i)
    out << quoted(stage_name(Stage(i))) << ": " << number(s.pipeline.stage_seconds[i]) << ", ";
  if (s.has_crust) {
    for (int i = 0; i < powercrust::kPhaseCount; ++i)
      out << quoted(std::string("crust ") + powercrust::phase_name(powercrust::Phase(i))) << ": "
          << number(s.crust.phase_seconds[std::size_t(i)]) << ", ";
    out << "\"writing\": " << number(s.write_seconds) << ", ";
  }
  out << "\"total\": " << number(s.total_seconds) << "},\n";
}

}  // namespace

std::string summary_json(const RunSummary& s) {
  std::ostringstream out;
  out << "{\n  \"input\": " << quoted(s.input) << ",\n";
  write_scans(out, s.pipeline);
  write_points(out, s.pipeline);
  if (s.has_crust) write_crust(out, s.crust);
  write_times(out, s);
  out << "  \"notes\": " << strings(s.pipeline.notes) << ",\n  \"outputs\": " << strings(s.outputs)
      << "\n}\n";
  return out.str();
}

}  // namespace scan2solid
