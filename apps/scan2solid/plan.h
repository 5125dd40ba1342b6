// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What a scan2solid run reads and writes, with the defaults that turn
// "scan2solid" alone into a run on the shipped Stanford bunny.
#include <string>
#include <vector>

#include "cli.h"
#include "powercrust/scan/pipeline.h"

namespace scan2solid::app {

struct Plan {
  PipelineInput input;
  std::string input_name;           // for the summary
  std::vector<std::string> solids;  // the crust goes into each of these
  std::string medial_axis;          // empty: not written
  std::string json;                 // empty: not written
  std::string samples;              // empty: not written
  std::string conf_out;             // --write-conf; empty: not written
  std::string report, snapshot;     // .html and .png; empty: not written
  std::string reference;            // mesh for the report's worst points; empty: none
  std::string folder;               // to create before writing (default outputs)
};

// Throws powercrust::Error when the inputs mix a .conf with point files, an
// output's extension is not a mesh format, or (no inputs) the bunny cannot
// be found. Touches no file.
Plan make_plan(const Arguments& arguments);

// datasets/stanford_bunny/data/bun.conf: next to the build (<build>/bin/../../
// datasets), else in the source tree this binary was built from.
std::string find_bunny_conf();

}  // namespace scan2solid::app
