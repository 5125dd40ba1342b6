// SPDX-License-Identifier: GPL-3.0-or-later
#include "output_files.h"

#include <filesystem>
#include <fstream>

#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/point_io.h"
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/report/html_report.h"
#include "powercrust/report/snapshot.h"
#include "report_content.h"
#include "report_outputs.h"

namespace scan2solid::app {
namespace {

namespace fs = std::filesystem;
namespace pm = powercrust::mesh;

void write_json(const std::string& text, const std::string& path) {
  pm::AtomicFile file(path);
  std::ofstream out(file.temp_path());
  out << text;
  out.close();
  if (!out) throw powercrust::Error("cannot write " + path);
  file.commit();
}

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

}  // namespace

void write_outputs(const Plan& plan, const powercrust::Result& result, RunSummary& summary,
                   std::chrono::steady_clock::time_point start) {
  const auto writing = std::chrono::steady_clock::now();
  const pm::PolyMesh solid = pm::crust_mesh(result);
  const pm::PolyMesh medial_axis =
      plan.medial_axis.empty() ? pm::PolyMesh() : pm::medial_axis_mesh(result);
  if (!plan.folder.empty()) fs::create_directories(plan.folder);
  std::vector<std::string> done;
  write_all(plan.solids, done, [&](const std::string& path) { pm::write_mesh(solid, path); });
  if (!plan.medial_axis.empty())
    write_all({plan.medial_axis}, done,
              [&](const std::string& path) { pm::write_mesh(medial_axis, path); });
  if (!plan.samples.empty())
    write_all({plan.samples}, done, [&](const std::string& path) {
      powercrust::mesh::write_point_file(result.samples, path);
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
              [&](const std::string& path) { write_json(summary_json(summary), path); });
}

}  // namespace scan2solid::app
