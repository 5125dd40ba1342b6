// SPDX-License-Identifier: GPL-3.0-or-later
// powercrust: one point file in, the power crust (a watertight solid) and
// its medial axis out.
#include <cstdio>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "options_cli.h"
#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/point_io.h"
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "run_summary.h"
#include "terminal_progress.h"

namespace {

struct Arguments {
  std::string input, output, medial_axis;
  bool quiet = false;
  bool skip_nonfinite = false;
  powercrust::Options options;
};

void add_arguments(CLI::App& cli, Arguments& a) {
  cli.add_option("INPUT", a.input, "Point file: .xyz/.txt/.pts (x y z per line) or .ply")
      ->required();
  cli.add_option("-o,--output", a.output, "The solid: .ply, .om, .off, .obj or .stl")->required();
  cli.add_option("--mat", a.medial_axis, "The medial axis (power shape): .ply, .om or .off");
  cli.add_flag("-q,--quiet", a.quiet, "Print nothing but errors");
  cli.add_flag("--skip-nonfinite", a.skip_nonfinite,
               "Skip points with NaN/Inf coordinates instead of failing");
  powercrust::app::add_algorithm_options(cli, a.options);
}

int run(const Arguments& a) {
  namespace pm = powercrust::mesh;
  pm::check_mesh_output(a.output);
  if (!a.medial_axis.empty()) pm::check_mesh_output(a.medial_axis);
  powercrust::app::TerminalProgress progress(a.quiet);

  pm::ReadOptions read;
  read.skip_nonfinite = a.skip_nonfinite;
  const pm::PointCloudData cloud = pm::read_point_file(a.input, read);
  progress.note("read " + std::to_string(cloud.points.size()) + " points from " + a.input);
  const powercrust::Result result = powercrust::reconstruct(cloud.points, a.options,
                                                            progress.callback());

  pm::BuildReport report;
  const pm::PolyMesh solid = pm::crust_mesh(result, &report);
  pm::write_mesh(solid, a.output);
  if (!a.medial_axis.empty()) pm::write_mesh(pm::medial_axis_mesh(result), a.medial_axis);

  const auto topology = powercrust::check_surface(result.crust.faces, result.crust.vertices.size());
  if (!a.quiet) powercrust::app::print_summary(result, topology, stderr);
  return topology.closed_oriented_manifold() ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"powercrust: a watertight solid and its medial axis from surface samples "
               "(Amenta, Choi, Kolluri 2001)"};
  Arguments arguments;
  add_arguments(cli, arguments);
  try {
    cli.parse(argc, argv);
    powercrust::app::finish_algorithm_options(cli, arguments.options);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "powercrust: %s (see --help)\n", e.what());
    return 1;
  }
  powercrust::mesh::install_interrupt_cleanup();
  try {
    return run(arguments);
  } catch (const powercrust::Error& e) {
    std::fprintf(stderr, "powercrust: %s\n", e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "powercrust: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "powercrust: %s\n", e.what());
  }
  return 1;
}
