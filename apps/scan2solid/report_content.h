// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What scan2solid adds to the HTML report: the scans (points read, kept,
// merged, the time of each stage) and the alignment residual per scan.
#include "powercrust/report/html_report.h"
#include "summary.h"

namespace scan2solid::app {

powercrust::report::ReportContent report_content(const RunSummary& summary);

}  // namespace scan2solid::app
