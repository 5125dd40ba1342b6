// SPDX-License-Identifier: GPL-3.0-or-later
#include "output_files.h"

#include <filesystem>

#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/point_io.h"
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/report/html_report.h"
#include "powercrust/report/snapshot.h"
#include "powercrust/scan/conf_file.h"
#include "report_content.h"
#include "report_outputs.h"

namespace scan2solid::app {
namespace {

namespace fs = std::filesystem;
namespace pm = powercrust::mesh;

// Runs write(path) for each path; on a failure removes those done, rethrows.
template <typename Write>
void write_all(const std::vector<std::string>& paths, std::vector<std::string>& done, Write write) {
  try {
    for (const std::string& path : paths) write(path), done.push_back(path);
  } catch (...) {
    for (const std::string& path : done) fs::remove(path);
    throw;
  }
}

// The scan files as the written .conf will name them: relative to its folder.
std::vector<std::string> scan_files_for(const Plan& plan, const std::string& conf_path) {
  std::vector<std::string> paths = plan.input.point_files;
  if (!plan.input.conf.empty())
    for (const auto& scan : powercrust::scan::read_conf_file(plan.input.conf).scans)
      paths.push_back(scan.path);
  const fs::path folder = fs::absolute(fs::path(conf_path)).parent_path();
  for (std::string& p : paths) p = fs::absolute(p).lexically_normal().lexically_relative(folder).string();
  return paths;
}

// The final poses; scans that were left out have none and are omitted.
std::string conf_of(const Plan& plan, const RunSummary& summary) {
  const std::vector<std::string> all = scan_files_for(plan, plan.conf_out);
  std::vector<std::string> files;
  std::vector<powercrust::scan::Pose> poses;
  std::string left_out;
  for (std::size_t s = 0; s < summary.pipeline.scans.size() && s < all.size(); ++s) {
    const auto& scan = summary.pipeline.scans[s];
    if (scan.left_out) {
      left_out += "# left out (overlaps no other scan): " + all[s] + "\n";
      continue;
    }
    files.push_back(all[s]);
    poses.push_back(scan.pose);
  }
  return powercrust::scan::conf_text(files, poses) + left_out;
}

}  // namespace

void write_outputs(const Plan& plan, const CrustOutput& crust, RunSummary& summary,
                   std::chrono::steady_clock::time_point start) {
  const powercrust::Result& result = *crust.result;
  const pm::PolyMesh& solid = crust.solid;
  const auto writing = std::chrono::steady_clock::now();
  const pm::PolyMesh medial_axis =
      plan.medial_axis.empty() ? pm::PolyMesh() : pm::medial_axis_mesh(result);
  if (!plan.folder.empty()) fs::create_directories(plan.folder);
  std::vector<std::string> done;
  write_all(plan.solids, done, [&](const std::string& path) { pm::write_mesh(solid, path); });
  if (!plan.medial_axis.empty())
    write_all({plan.medial_axis}, done,
              [&](const std::string& path) { pm::write_mesh(medial_axis, path); });
  if (!plan.conf_out.empty())
    write_all({plan.conf_out}, done,
              [&](const std::string& path) { pm::write_text_file(conf_of(plan, summary), path); });
  if (!plan.samples.empty())
    write_all({plan.samples}, done, [&](const std::string& path) {
      powercrust::mesh::write_point_file(crust.samples, path, crust.normals);
    });
  powercrust::report::ReportContent content = report_content(summary);
  powercrust::app::add_worst_points({plan.report, plan.snapshot, plan.reference}, solid, content);
  if (!plan.report.empty())
    write_all({plan.report}, done, [&](const std::string& path) {
      powercrust::report::write_html_report(result, solid, content, path);
    });
  if (!plan.snapshot.empty())
    write_all({plan.snapshot}, done, [&](const std::string& path) {
      powercrust::report::write_snapshot(result, solid, content, path);
    });
  summary.outputs = done;
  if (!plan.json.empty()) summary.outputs.push_back(plan.json);
  const auto now = std::chrono::steady_clock::now();
  summary.write_seconds = std::chrono::duration<double>(now - writing).count();
  summary.total_seconds = std::chrono::duration<double>(now - start).count();
  if (!plan.json.empty())
    write_all({plan.json}, done,
              [&](const std::string& path) { pm::write_text_file(summary_json(summary), path); });
}

}  // namespace scan2solid::app
