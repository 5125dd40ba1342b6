// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// scan2solid's command line: what the user asked for (plan.h fills in the
// defaults).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "input_options.h"
#include "pipeline.h"
#include "powercrust/options.h"
#include "report_outputs.h"

namespace scan2solid::app {

struct Arguments {
  std::vector<std::string> inputs;  // one .conf, or point files; none = the bunny
  std::string output, medial_axis, json, samples;
  std::string global = "rounds";
  bool quiet = false;
  bool no_refine = false;
  PipelineOptions pipeline;
  powercrust::app::InputOptions input;  // --skip-nonfinite, --max-memory
  powercrust::app::ReportOutputs report;  // --report, --snapshot
  powercrust::Options crust;
};

void add_arguments(CLI::App& cli, Arguments& arguments);

}  // namespace scan2solid::app
