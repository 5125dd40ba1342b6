// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdio>

#include "powercrust/result.h"
#include "powercrust/surface_check.h"

namespace powercrust::app {

// The counts of a run and whether its crust bounds a solid, for people.
void print_summary(const Result& result, const SurfaceTopology& topology, std::FILE* out);

}  // namespace powercrust::app
