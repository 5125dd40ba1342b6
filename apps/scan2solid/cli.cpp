// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include "options_cli.h"

namespace scan2solid::app {
namespace {

void add_pipeline_options(CLI::App& cli, Arguments& a) {
  PipelineOptions& p = a.pipeline;
  cli.add_flag("--no-refine", a.no_refine, "Keep the conf poses (residuals are still measured)");
  cli.add_option("--icp-iterations", p.registration.icp_iterations, "Iterations per ICP run")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cli.add_option("--icp", a.icp,
                 "Point-to-plane ICP: own, or pcl (pcl::IterativeClosestPointWithNormals with "
                 "PCL's normal and median-distance rejectors)")
      ->check(CLI::IsMember({"own", "pcl"}))
      ->capture_default_str();
  cli.add_option("--global", a.global, "Global alignment after pairwise ICP: joint (all poses at once), rounds, lum, none, or "
                 "auto (joint)")
      ->check(CLI::IsMember({"auto", "joint", "rounds", "lum", "none"}))
      ->capture_default_str();
  cli.add_option("--global-rounds", p.registration.global_rounds,
                 "Rounds of the global step (each stops early once no scan moves)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cli.add_option("--voxel", p.voxel_leaf,
                 "Merge voxel leaf in input units (default: 1.5 x the sample spacing)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--sor-k", p.outliers.k, "Outlier removal: neighbours per point")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cli.add_option("--sor-std", p.outliers.std_multiplier,
                 "Outlier removal: standard deviations kept")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cli.add_flag(
      "--no-filter", [&p](std::int64_t) { p.filter = false; }, "Skip outlier removal");
  cli.add_flag("--ignore-poses", a.ignore_poses,
               "Find the poses of a .conf's scans as if it had none (its poses are then only "
               "compared with)");
  cli.add_flag("--posed", a.posed,
               "Point files are already in one frame: refine their alignment, no pose search");
  cli.add_option("--turntable", p.search.turntable_degrees,
                 "Scans without poses are a turntable sequence, this many degrees apart, in order")
      ->check(CLI::Range(1.0, 180.0));
  cli.add_option("--write-conf", a.write_conf,
                 "Write the final poses as a Stanford .conf (scans that were left out omitted)");
}

}  // namespace

void add_arguments(CLI::App& cli, Arguments& a) {
  cli.add_option("INPUT", a.inputs,
                 "A Stanford .conf file, or scans (.ply/.pcd/.xyz) without poses, found from the "
                 "data (--posed: already in one frame) "
                 "(default: datasets/stanford_bunny/data/bun.conf)");
  cli.add_option("-o,--output", a.output,
                 "The solid: .ply, .om, .off, .obj or .stl "
                 "(default: out/NAME_solid.ply and .om)");
  cli.add_option("--mat", a.medial_axis,
                 "The medial axis (power shape) (default with no -o: out/NAME_mat.ply)");
  cli.add_option("--json", a.json, "Also write the summary as JSON here");
  cli.add_option("--samples", a.samples,
                 "Also write the merged samples handed to the power crust (before its noise "
                 "handling), with their normals where known (.xyz or .ply; powercrust run on "
                 "them with the same options builds the same solid)");
  cli.add_flag("-q,--quiet", a.quiet, "Print nothing but errors");
  powercrust::app::add_report_options(cli, a.report);  // default with no -o: out/NAME_report.html
  add_pipeline_options(cli, a);
  powercrust::app::add_input_options(cli, a.input);
  // The crust options' defaults are the powercrust app's: --noise auto
  // measures the merged scans (the bunny's 0.17, the Buddha's 0.22) and
  // turns §6.1's skinnyness test on from 0.1. A preset lambda here made
  // scan2solid's default differ from powercrust's on merges cleaner than
  // that (two bunny scans, joint-aligned: 0.099).
  // A handle the scans do not support is what a user looks for first:
  // say where each one is.
  a.crust.locate_handles = true;
  powercrust::app::add_algorithm_options(cli, a.crust);
}

}  // namespace scan2solid::app
