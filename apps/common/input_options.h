// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The input-side options both apps share: what to do with non-finite
// points, and the memory limit.
#include <CLI/CLI.hpp>

#include "memory_limit.h"
#include "powercrust/mesh/point_io.h"

namespace powercrust::app {

struct InputOptions {
  mesh::ReadOptions read;  // --skip-nonfinite
  MemoryLimit memory;      // --max-memory
};

void add_input_options(CLI::App& cli, InputOptions& options);

}  // namespace powercrust::app
