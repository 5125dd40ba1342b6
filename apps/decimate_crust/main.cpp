// SPDX-License-Identifier: GPL-3.0-or-later
// decimate_crust: a power crust mesh in, a decimated triangle mesh out.
#include <cstdio>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "allocator_tuning.h"
#include "app_main.h"

#include "crust_decimation.h"
#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/surface_report.h"

namespace {

struct Arguments {
  std::string input, output;
  double ratio = 0.25;
  bool quiet = false;
};

void add_arguments(CLI::App& cli, Arguments& a) {
  cli.add_option("INPUT", a.input, "The crust: .om, .ply, .off or .obj (e.g. from powercrust)")
      ->required();
  cli.add_option("-o,--output", a.output, "The decimated mesh: .om, .ply, .off, .obj or .stl")
      ->required();
  cli.add_option("--ratio", a.ratio,
                 "Fraction of faces to keep, in (0, 1], counted on the triangulated crust "
                 "(a polygon with k corners is k - 2 triangles), not on its polygons")
      ->capture_default_str();
  cli.add_flag("-q,--quiet", a.quiet, "Print nothing but errors");
}

void print_summary(const powercrust::decimate::DecimationReport& r,
                   const powercrust::SurfaceTopology& t) {
  std::fprintf(stderr,
               "decimate_crust: %zu polygons -> %zu triangles -> %zu triangles (target %zu), "
               "%zu -> %zu vertices; %s\n",
               r.polygons, r.triangles, r.faces, r.target_triangles, r.vertices_before,
               r.vertices,
               t.closed_oriented_manifold() ? "closed oriented manifold" : "NOT closed");
}

// Exit 0, or 2 if a closed input came out open (OpenMesh should prevent it).
int run(const Arguments& a) {
  namespace pm = powercrust::mesh;
  pm::check_mesh_output(a.output);
  powercrust::decimate::check_ratio(a.ratio);
  const pm::PolyMesh crust = pm::read_mesh(a.input);
  powercrust::decimate::DecimationReport report;
  const pm::PolyMesh decimated = powercrust::decimate::decimate_crust(crust, a.ratio, &report);
  pm::write_mesh(decimated, a.output);

  const powercrust::SurfaceTopology t = pm::check_mesh(decimated);
  if (!a.quiet) print_summary(report, t);
  const bool was_closed = pm::check_mesh(crust).closed_oriented_manifold();
  return was_closed && !t.closed_oriented_manifold() ? 2 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  powercrust::app::tune_memory_allocator(argv);
  CLI::App cli{"decimate_crust: quadric decimation of a power crust (OpenMesh), "
               "keeping its face properties"};
  Arguments arguments;
  add_arguments(cli, arguments);
  const int parsed = powercrust::app::parse_arguments(cli, argc, argv, "decimate_crust");
  if (parsed >= 0) return parsed;
  return powercrust::app::run_guarded("decimate_crust", [&] { return run(arguments); });
}
