// SPDX-License-Identifier: GPL-3.0-or-later
#include "summary.h"

#include <cmath>
#include <string>

namespace scan2solid {
namespace {

constexpr std::size_t kHandlesShown = 10;

struct Units {
  double scale;
  const char* name;
};

// Metric scans (the bunny: 0.5 mm spacing) read better in millimetres.
Units units_of(const PipelineReport& r) {
  return r.spacing > 0 && r.spacing < 0.01 ? Units{1e3, "mm"} : Units{1, ""};
}

std::string length(double value, const Units& u) {
  if (!std::isfinite(value)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.4f%s%s", value * u.scale, *u.name ? " " : "", u.name);
  return text;
}

void print_scans(const PipelineReport& r, std::FILE* out) {
  const Units u = units_of(r);
  std::fprintf(out, "%-14s %8s %8s %5s %14s %14s %8s %8s %12s\n", "scan", "points", "kept", "nbrs",
               "residual before", "after", "overlap", "to given", "");
  for (const ScanSummary& s : r.scans) {
    char angle[32];
    std::snprintf(angle, sizeof angle, "%.3f deg", s.rotation_to_given);
    std::fprintf(out, "%-14s %8zu %8zu %5zu %14s %14s %7.0f%% %8s %12s%s\n", s.name.c_str(),
                 s.points_read, s.points_kept, s.alignment.neighbours.size(),
                 length(s.alignment.residual_before, u).c_str(),
                 length(s.alignment.residual_after, u).c_str(), 100 * s.alignment.overlap_after,
                 angle, length(s.offset_to_given, u).c_str(), s.left_out ? "  LEFT OUT" : "");
  }
}

void print_pose_search(const PipelineReport& r, std::FILE* out) {
  if (!r.poses_searched) return;
  std::fprintf(out, "pose search       %zu pairs aligned (FPFH voxel %s), %zu kept after ICP\n",
               r.pairs_tried, length(r.feature_voxel, units_of(r)).c_str(), r.pairs_kept.size());
  for (const ScanSummary& s : r.scans)
    if (!s.left_out && s.placed_against != std::size_t(&s - r.scans.data()) &&
        s.placed_against < r.scans.size())
      std::fprintf(out, "  %s placed against %s\n", s.name.c_str(),
                   r.scans[s.placed_against].name.c_str());
}

void print_points(const PipelineReport& r, std::FILE* out) {
  const Units u = units_of(r);
  std::fprintf(out, "scans read        %zu, %zu points\n", r.scans.size(), r.points_read);
  std::fprintf(out, "after filtering   %zu points\n", r.points_kept);
  std::fprintf(out, "registration      global step %s; normals %zu read, %zu fitted\n",
               global_method_name(r.global), r.normals_given, r.normals_fitted);
  std::fprintf(out, "after merging     %zu points (leaf %s; spacing %s per scan, %s merged)\n",
               r.points_merged, length(r.leaf, u).c_str(), length(r.spacing, u).c_str(),
               length(r.merged_spacing, u).c_str());
}

void print_crust(const CrustSummary& c, std::FILE* out) {
  const auto& t = c.topology;
  for (const std::string& line : c.removed) std::fprintf(out, "%s\n", line.c_str());
  std::fprintf(out, "crust             %zu vertices, %zu faces\n", c.vertices, c.faces);
  std::fprintf(out, "closed 2-manifold %s (oriented %s), genus %ld, %zu component(s)\n",
               t.closed() && t.manifold() ? "yes" : "NO", t.oriented() ? "yes" : "NO", t.genus(),
               t.components);
}

std::string handle_line(const HandleSupport& h, const PipelineReport& r) {
  const Units u = units_of(r);
  const Point c = h.site.center * u.scale;
  char text[240];
  std::snprintf(text, sizeof text, "  %-6s at (%.2f, %.2f, %.2f)%s, ball %s (%.1f spacings)",
                h.site.kind == powercrust::HandleSite::Kind::Bridge ? "bridge" : "tunnel", c.x(),
                c.y(), c.z(), *u.name ? " mm" : "", length(h.site.radius, u).c_str(), h.site.size);
  std::string line = text;
  if (h.site.loops > 1) line += ", closes " + std::to_string(h.site.loops) + " loops";
  line += ", " + std::to_string(h.scans.size()) + " scans";
  for (std::size_t k = 0; k < h.scans.size() && k < 3; ++k)
    line += (k ? ", " : ": ") + r.scans[h.scans[k].scan].name + " " +
            std::to_string(h.scans[k].points);
  return line + (h.scans.size() > 3 ? ", ..." : "");
}

// The thinnest first: the likeliest to be an artefact of the scans.
void print_handles(const CrustSummary& c, const PipelineReport& r, std::FILE* out) {
  if (!c.handles_located) return;
  std::fprintf(out, "%s\n", c.handles_line.c_str());
  for (std::size_t k = 0; k < c.handles.size() && k < kHandlesShown; ++k)
    std::fprintf(out, "%s\n", handle_line(c.handles[k], r).c_str());
  if (c.handles.size() > kHandlesShown)
    std::fprintf(out, "  (%zu more in --json)\n", c.handles.size() - kHandlesShown);
}

void print_times(const RunSummary& s, std::FILE* out) {
  std::fprintf(out, "time:");
  for (int i = 0; i < kStageCount; ++i)
    std::fprintf(out, " %s %.2f s,", stage_name(Stage(i)), s.pipeline.stage_seconds[i]);
  if (s.has_crust) {
    double crust = 0;
    for (double t : s.crust.phase_seconds) crust += t;
    std::fprintf(out, " power crust %.2f s, writing %.2f s,", crust, s.write_seconds);
  }
  std::fprintf(out, " total %.2f s\n", s.total_seconds);
}

}  // namespace

void print_summary(const RunSummary& s, std::FILE* out) {
  print_scans(s.pipeline, out);
  print_pose_search(s.pipeline, out);
  print_points(s.pipeline, out);
  if (s.has_crust) print_crust(s.crust, out);
  if (s.has_crust) print_handles(s.crust, s.pipeline, out);
  print_times(s, out);
  for (const std::string& note : s.pipeline.notes) std::fprintf(out, "note: %s\n", note.c_str());
  for (const std::string& path : s.outputs) std::fprintf(out, "wrote %s\n", path.c_str());
}

}  // namespace scan2solid
