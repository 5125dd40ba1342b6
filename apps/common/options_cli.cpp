// SPDX-License-Identifier: GPL-3.0-or-later
#include "options_cli.h"

namespace powercrust::app {

void add_algorithm_options(CLI::App& cli, Options& o) {
  cli.add_option("--deep-angle-cos", o.deep_intersection_cos,
                 "Polar balls intersect deeply when -cos(alpha) exceeds this (paper: 0.4)")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  cli.add_option("--box-scale", o.box_scale, "Size of the bounding box corners added (paper: 5)")
      ->check(CLI::Range(1.000001, 1e6))
      ->capture_default_str();
  cli.add_option("--weld-tolerance", o.weld_tolerance,
                 "Merge crust vertices closer than this fraction of the bounding-box diagonal")
      ->check(CLI::Range(0.0, 1e-3))
      ->capture_default_str();
  cli.add_option("--threads", o.threads, "Worker threads (0 = all cores)")->capture_default_str();
}

}  // namespace powercrust::app
