// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writing a run's files: all of them or none.
#include <chrono>

#include "crust_step.h"
#include "plan.h"
#include "summary.h"

namespace scan2solid::app {

// Builds every mesh before the first file is written (a failure there
// leaves nothing behind), writes the solids, the medial axis and the JSON
// summary (each atomically), and removes the files already written if a
// later one fails. Fills summary.outputs, write_seconds and total_seconds
// (counted from `start`).
// crust: the Result and solid as pcl::PowerCrust made them, and the
// samples it was given (for --samples).
void write_outputs(const Plan& plan, const CrustOutput& crust, RunSummary& summary,
                   std::chrono::steady_clock::time_point start);

}  // namespace scan2solid::app
