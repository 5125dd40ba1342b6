// SPDX-License-Identifier: GPL-3.0-or-later
// powercrust: one point file in, the power crust (a watertight solid) and
// its medial axis out.
#include <chrono>
#include <cstdio>
#include <future>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "allocator_tuning.h"
#include "app_main.h"
#include "input_options.h"
#include "interrupt.h"
#include "memory_limit.h"
#include "options_cli.h"
#include "output_paths.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/point_io.h"
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "report_outputs.h"
#include "run_json.h"
#include "run_summary.h"
#include "terminal_progress.h"

namespace {

struct Arguments {
  std::string input, output, medial_axis, json;
  bool quiet = false;
  powercrust::app::InputOptions input_options;
  powercrust::app::ReportOutputs report;
  powercrust::Options options;
};

void add_arguments(CLI::App& cli, Arguments& a) {
  cli.add_option("INPUT", a.input,
                 "Point file: .xyz/.txt/.pts (x y z [nx ny nz] per line) or .ply (normals, if "
                 "any, see --normals)")
      ->required();
  cli.add_option("-o,--output", a.output, "The solid: .ply, .om, .off, .obj or .stl")->required();
  cli.add_option("--mat", a.medial_axis, "The medial axis (power shape): .ply, .om or .off");
  cli.add_flag("-q,--quiet", a.quiet, "Print nothing but errors");
  cli.add_option("--json", a.json,
                 "Also write the summary as JSON here: counts, noise estimate and choice, "
                 "options used, topology, handles, phase times");
  powercrust::app::add_report_options(cli, a.report);
  powercrust::app::add_input_options(cli, a.input_options);
  powercrust::app::add_algorithm_options(cli, a.options);
}

// --report and --snapshot, if asked for.
void write_pictures(const Arguments& a, const powercrust::Result& result,
                    const powercrust::mesh::PolyMesh& solid) {
  powercrust::report::ReportContent content;
  content.title = "powercrust: " + a.input;
  content.extra_summary = {
      powercrust::app::practical_parts_group(
          powercrust::app::practical_part_report(result))};
  powercrust::app::write_report_outputs(a.report, result, solid, content);
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The files a run writes, in the order it writes them, the summary last.
std::vector<std::string> outputs_of(const Arguments& a) {
  std::vector<std::string> files{a.output};
  for (const std::string* f : {&a.medial_axis, &a.report.report, &a.report.snapshot, &a.json})
    if (!f->empty()) files.push_back(*f);
  return files;
}

int run(const Arguments& a) {
  namespace pm = powercrust::mesh;
  const Clock::time_point start = Clock::now();
  pm::check_mesh_output(a.output);
  if (!a.medial_axis.empty()) pm::check_mesh_output(a.medial_axis);
  if (!a.json.empty()) powercrust::app::require_folder(a.json);
  powercrust::app::check_report_outputs(a.report);
  powercrust::app::TerminalProgress progress(a.quiet);

  const pm::PointCloudData cloud = pm::read_point_file(a.input, a.input_options.read);
  powercrust::app::check_memory(cloud.points.size(), a.input_options.memory);
  progress.note("read " + std::to_string(cloud.points.size()) + " points from " + a.input +
                (cloud.skipped_nonfinite == 0
                     ? std::string()
                     : " (" + std::to_string(cloud.skipped_nonfinite) + " non-finite skipped)"));
  // Ctrl-C cancels the library run (interrupt.h); later, it removes the
  // half-written output.
  const powercrust::Result result = powercrust::app::interruptible(
      [&] {
        return powercrust::reconstruct_with_normals(cloud.points, cloud.normals, a.options,
                                                    progress.callback());
      });

  const Clock::time_point writing = Clock::now();
  // The topology check only reads the result: with a second thread it runs
  // while the meshes are built and written (300k ellipsoid: 0.11 s).
  auto checking = std::async(
      result.options_used.threads == 1 ? std::launch::deferred : std::launch::async, [&] {
        return powercrust::check_surface(result.crust.faces, result.crust.vertices.size());
      });
  pm::BuildReport report;
  const pm::PolyMesh solid = pm::crust_mesh(result, &report);
  pm::write_mesh(solid, a.output);
  if (!a.medial_axis.empty()) pm::write_mesh(pm::medial_axis_mesh(result), a.medial_axis);
  write_pictures(a, result, solid);

  const powercrust::SurfaceTopology topology = checking.get();
  if (!a.json.empty()) {
    powercrust::app::RunJsonInput run{a.input, cloud.points.size() + cloud.skipped_nonfinite,
                                      cloud.skipped_nonfinite, outputs_of(a), 0, 0};
    run.write_seconds = seconds_since(writing);
    run.total_seconds = seconds_since(start);
    pm::write_text_file(powercrust::app::run_json(run, result, topology), a.json);
  }
  if (!a.quiet) powercrust::app::print_summary(result, topology, stderr);
  return powercrust::app::solid_exit_code("powercrust", topology, result.stats);
}

}  // namespace

int main(int argc, char** argv) {
  powercrust::app::tune_memory_allocator(argv);
  CLI::App cli{"powercrust: a watertight solid and its medial axis from surface samples "
               "(Amenta, Choi, Kolluri 2001)"};
  Arguments arguments;
  add_arguments(cli, arguments);
  const int parsed = powercrust::app::parse_arguments(cli, argc, argv, "powercrust");
  if (parsed >= 0) return parsed;
  return powercrust::app::run_guarded("powercrust", [&] {
    powercrust::app::finish_algorithm_options(cli, arguments.options);
    return run(arguments);
  });
}
