// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The run's own facts for the page's summary table: counts, the solid's
// topology (the genus row has the id "genus"), the time of every phase.
#include <vector>

#include "powercrust/report/html_report.h"
#include "powercrust/result.h"
#include "powercrust/surface_check.h"

namespace powercrust::report::internal {

std::vector<SummaryGroup> run_summary_groups(const Result& result, const SurfaceTopology& topology);

// 1234567 -> "1,234,567".
std::string grouped(std::size_t n);

}  // namespace powercrust::report::internal
