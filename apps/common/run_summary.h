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
// The options are those the run used (Result::options_used); first, when the
// noise was measured (Options::noise_auto), the level and the choice, e.g.
// "noise estimate    level 0.45, outliers 0% of 20000 samples: the test (lambda 0.2)".
std::vector<std::string> practical_part_report(const Result& result);
std::string noise_estimate_line(const Result& result);
// "normals           60000 samples, 97.1% agree with the labeling: used"
std::string normals_line(const NormalCheck& normals);

// How many loops the solid keeps and how thin the thinnest is, e.g.
// "handles kept      2 bridges (thinnest 4.1 spacings), 2 tunnels (6.3)".
std::string handle_sites_line(const std::vector<HandleSite>& sites);

// The first `limit` sites (Result::handles: the thinnest), a line each:
// kind, centre, ball radius.
std::vector<std::string> handle_site_lines(const std::vector<HandleSite>& sites, std::size_t limit);

// The counts of a run and whether its crust bounds a solid, for people.
void print_summary(const Result& result, const SurfaceTopology& topology, std::FILE* out);

// 0 when the crust bounds a valid solid: closed, oriented, 2-manifold and
// with no crossing or touching triangle pairs left by the repair; else 2,
// after a line on stderr naming the crossings (printed even when quiet:
// the file written is then not what the app promises).
int solid_exit_code(const char* app, const SurfaceTopology& topology, const Statistics& stats);

}  // namespace powercrust::app
