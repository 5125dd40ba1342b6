// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// scan2solid's command line: what the user asked for (plan.h fills in the
// defaults).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "input_options.h"
#include "powercrust/scan/pipeline.h"
#include "scan_namespace.h"
#include "powercrust/options.h"
#include "report_outputs.h"

namespace scan2solid::app {

struct Arguments {
  std::vector<std::string> inputs;  // one .conf, or point files; none = the bunny
  std::string output, medial_axis, json, samples, write_conf;
  std::string global = "auto";
  std::string icp = "own";
  bool quiet = false;
  bool no_refine = false;
  bool ignore_poses = false;  // a .conf's poses are not used: found as for point files
  bool posed = false;         // point files are already in one frame: no pose search
  PipelineOptions pipeline;
  powercrust::app::InputOptions input;  // --skip-nonfinite, --max-memory
  powercrust::app::ReportOutputs report;  // --report, --snapshot
  powercrust::Options crust;
};

void add_arguments(CLI::App& cli, Arguments& arguments);

}  // namespace scan2solid::app
