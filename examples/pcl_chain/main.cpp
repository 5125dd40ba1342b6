// SPDX-License-Identifier: GPL-3.0-or-later
// pcl_chain: the power crust at the end of an ordinary PCL pipeline.
//
//   load (PCD or PLY) -> pcl::StatisticalOutlierRemoval
//     -> pcl::PowerCrust<pcl::PointXYZ> -> OpenMesh PolyMesh -> STEM.om, STEM.ply
//
// Exit status: 0 for a closed solid, 2 if the crust is not closed, 1 on error.
#include <cstdio>
#include <new>
#include <string>

#include <CLI/CLI.hpp>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/surface/power_crust.h>

#include "load_cloud.h"
#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/surface_report.h"

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

struct Arguments {
  std::string input, stem;
  int mean_k = 20;
  double stddev = 2.0;
  bool quiet = false;
};

void add_arguments(CLI::App& cli, Arguments& a) {
  cli.add_option("INPUT", a.input, "Point cloud: .pcd or .ply (also .xyz/.txt/.pts)")->required();
  cli.add_option("-o,--output", a.stem, "Output stem: writes STEM.om and STEM.ply")->required();
  cli.add_option("--mean-k", a.mean_k, "Outlier removal: neighbours per point")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cli.add_option("--stddev", a.stddev,
                 "Outlier removal: drop points whose mean neighbour distance exceeds the "
                 "average by this many standard deviations")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cli.add_flag("-q,--quiet", a.quiet, "Print nothing but errors");
}

Cloud::Ptr remove_outliers(const Cloud::ConstPtr& cloud, const Arguments& a) {
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> filter;
  filter.setInputCloud(cloud);
  filter.setMeanK(a.mean_k);
  filter.setStddevMulThresh(a.stddev);
  Cloud::Ptr kept(new Cloud);
  filter.filter(*kept);
  return kept;
}

int run(const Arguments& a) {
  namespace pm = powercrust::mesh;
  const std::string om = a.stem + ".om", ply = a.stem + ".ply";
  pm::check_mesh_output(om);

  const pcl_chain::LoadedCloud loaded = pcl_chain::load_cloud(a.input);
  const Cloud::Ptr samples = remove_outliers(loaded.cloud, a);
  if (!a.quiet)
    std::fprintf(stderr, "pcl_chain: %zu points (%s; %zu NaN points dropped), %zu after outlier removal\n",
                 loaded.cloud->size(), loaded.reader.c_str(), loaded.dropped_nonfinite,
                 samples->size());

  pcl::PowerCrust<pcl::PointXYZ> power_crust;
  power_crust.setInputCloud(samples);
  pm::PolyMesh solid;
  if (!power_crust.reconstruct(solid)) return 1;  // PCL_ERROR gave the reason
  pm::write_mesh(solid, om);
  pm::write_mesh(solid, ply);

  const powercrust::SurfaceTopology t = pm::check_mesh(solid);
  if (!a.quiet)
    std::fprintf(stderr, "pcl_chain: %zu faces, %zu vertices, %s; wrote %s and %s\n",
                 solid.n_faces(), solid.n_vertices(),
                 t.closed_oriented_manifold() ? "closed" : "NOT closed", om.c_str(), ply.c_str());
  return t.closed_oriented_manifold() ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"pcl_chain: PCL outlier removal, then pcl::PowerCrust, then OpenMesh files"};
  Arguments arguments;
  add_arguments(cli, arguments);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pcl_chain: %s (see --help)\n", e.what());
    return 1;
  }
  powercrust::mesh::install_interrupt_cleanup();
  try {
    return run(arguments);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "pcl_chain: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcl_chain: %s\n", e.what());
  }
  return 1;
}
