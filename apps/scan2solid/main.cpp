// SPDX-License-Identifier: GPL-3.0-or-later
// scan2solid: Cyberware-style range scans (a Stanford .conf and its scans)
// in; one watertight solid (the power crust) and its medial axis out.
// With no arguments it runs on the shipped Stanford bunny.
#include <chrono>
#include <cstdio>
#include <new>

#include <CLI/CLI.hpp>

#include "allocator_tuning.h"
#include "app_main.h"
#include "cli.h"
#include "crust_step.h"
#include "interrupt.h"
#include "memory_limit.h"
#include "options_cli.h"
#include "output_files.h"
#include "output_paths.h"
#include "powercrust/scan/pcl_console.h"
#include "powercrust/scan/range_grid_normals.h"
#include "plan.h"
#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/point_io.h"
#include "run_summary.h"
#include "powercrust/surface_check.h"
#include "scan_progress.h"
#include "summary.h"
#include "terminal_progress.h"

namespace {

namespace pm = powercrust::mesh;
using scan2solid::app::Arguments;
using scan2solid::app::Plan;
using powercrust::app::lower_extension;
using Clock = std::chrono::steady_clock;

// The mesh module reads PLY (with range_grid) and xyz, honouring
// --skip-nonfinite; the scan module reads PCD (pcl::io). Normals: the
// file's own where it has them, else the range grid's.
scan2solid::PointReader point_reader(const pm::ReadOptions& options) {
  return [options](const std::string& path) -> scan2solid::ScanPoints {
    if (lower_extension(path) == ".pcd") return scan2solid::read_pcd_points(path);
    pm::PointCloudData data = pm::read_point_file(path, options);
    std::vector<Eigen::Vector3d> normals(data.normals.begin(), data.normals.end());
    if (normals.empty() && !data.grid.empty())
      normals = scan2solid::range_grid_normals(
          data.points, {data.grid_width, data.grid_height, std::move(data.grid)});
    return {std::move(data.points), std::move(normals)};
  };
}

void apply_arguments(Arguments& a) {
  auto& r = a.pipeline.registration;
  r.refine = !a.no_refine;
  // No .conf (or one whose poses are not to be trusted): find the poses.
  const bool conf = a.inputs.empty() ||
                    (a.inputs.size() == 1 && lower_extension(a.inputs[0]) == ".conf");
  a.pipeline.find_poses = conf ? a.ignore_poses : !a.posed;
  r.global = a.global == "joint"    ? scan2solid::GlobalMethod::Joint
             : a.global == "rounds" ? scan2solid::GlobalMethod::Rounds
             : a.global == "lum"    ? scan2solid::GlobalMethod::Lum
             : a.global == "none"   ? scan2solid::GlobalMethod::None
                                    : scan2solid::GlobalMethod::Auto;
  r.icp_method = a.icp == "pcl" ? scan2solid::IcpMethod::Pcl : scan2solid::IcpMethod::Own;
  a.pipeline.search.icp_method = r.icp_method;
  // --threads counts for the scan steps too.
  r.threads = a.pipeline.search.threads = a.crust.threads;
}

scan2solid::CrustSummary crust_summary(const powercrust::Result& result,
                                       const powercrust::Options& options,
                                       const scan2solid::PipelineResult& scans) {
  scan2solid::CrustSummary c;
  c.handles_located = options.locate_handles;
  std::vector<bool> left_out;
  for (const auto& s : scans.report.scans) left_out.push_back(s.left_out);
  c.handles = scan2solid::handle_support(result.handles, scans.scans, left_out);
  c.handles_line = powercrust::app::handle_sites_line(result.handles);
  c.removed = powercrust::app::practical_part_report(result);
  c.samples = result.samples.size();
  c.components_removed = result.stats.components_removed;
  c.voids_filled = result.stats.voids_filled;
  c.labels_settled = result.stats.labels_settled;
  c.tunnels_filled = result.stats.tunnels_filled;
  c.bridges_cut = result.stats.bridges_cut;
  c.self_intersections_found = result.stats.crust_self_intersections_found;
  c.self_intersections_left = result.stats.crust_self_intersections_left;
  c.vertices = result.crust.vertices.size();
  c.faces = result.crust.faces.size();
  c.topology = powercrust::check_surface(result.crust.faces, result.crust.vertices.size());
  c.phase_seconds = result.stats.phase_seconds;
  c.noise = result.noise;
  c.normals = result.normals;
  c.noise_lambda = result.options_used.noise_lambda;
  c.outlier_factor = result.options_used.outlier_factor;
  c.smoothing_neighbors = result.options_used.smoothing_neighbors;
  return c;
}

int run(Arguments& a) {
  const auto start = Clock::now();
  apply_arguments(a);
  const Plan plan = scan2solid::app::make_plan(a);
  scan2solid::app::ScanProgress scan_progress(a.quiet);
  scan2solid::RunSummary summary;
  summary.input = plan.input_name;
  scan2solid::PipelineResult scans =
      scan2solid::run_pipeline(plan.input, point_reader(a.input.read), a.pipeline,
                               scan_progress.callback());
  summary.pipeline = scans.report;
  powercrust::app::check_memory(scans.points.size(), a.input.memory);

  powercrust::app::TerminalProgress crust_progress(a.quiet);
  const scan2solid::app::CrustOutput crust = powercrust::app::interruptible(  // Ctrl-C cancels it
      [&] {
        return scan2solid::app::crust_of_merged_scans(scans.points, scans.normals, a.crust,
                                                      crust_progress.callback());
      });
  const powercrust::Result& result = *crust.result;
  summary.has_crust = true;
  summary.crust = crust_summary(result, a.crust, scans);

  scan2solid::app::write_outputs(plan, crust, summary, start);
  if (!a.quiet) scan2solid::print_summary(summary, stderr);
  return powercrust::app::solid_exit_code("scan2solid", summary.crust.topology, result.stats);
}

}  // namespace

int main(int argc, char** argv) {
  powercrust::app::tune_memory_allocator(argv);
  CLI::App cli{
      "scan2solid: range scans (a Stanford .conf, or aligned point files) to one "
      "watertight solid by the power crust"};
  Arguments arguments;
  scan2solid::app::add_arguments(cli, arguments);
  const int parsed = powercrust::app::parse_arguments(cli, argc, argv, "scan2solid");
  if (parsed >= 0) return parsed;
  scan2solid::silence_pcl_console();  // errors come back as exceptions
  return powercrust::app::run_guarded("scan2solid", [&] {
    powercrust::app::finish_algorithm_options(cli, arguments.crust);
    return run(arguments);
  });
}
