// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "powercrust/options.h"

#include "powercrust/result.h"
#include "powercrust/surface_check.h"

namespace powercrust::app {

// What each enabled practical part (§6-7, small handles) removed, one line
// each, e.g. "noise test        812 poles discarded, 0 samples without poles".
std::vector<std::string> practical_part_report(const Statistics& stats, const Options& options);

// How many loops the solid keeps and how thin the thinnest is, e.g.
// "handles kept      2 bridges (thinnest 4.1 spacings), 2 tunnels (6.3)".
std::string handle_sites_line(const std::vector<HandleSite>& sites);

// The first `limit` sites (Result::handles: the thinnest), a line each:
// kind, centre, ball radius.
std::vector<std::string> handle_site_lines(const std::vector<HandleSite>& sites, std::size_t limit);

// The counts of a run and whether its crust bounds a solid, for people.
void print_summary(const Result& result, const Options& options, const SurfaceTopology& topology,
                   std::FILE* out);

}  // namespace powercrust::app
