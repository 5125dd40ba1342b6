// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "internal/pole_set.h"

namespace powercrust::internal {

// Drops every polar ball that a larger kept ball stands in for (see the
// .cpp), largest balls first, and hands its samples to that ball. factor is
// Options::pole_thinning. Returns the number of poles dropped; `poles` is
// compacted and re-indexed. Reports Phase::Poles fractions 0.92 to 0.99.
std::size_t thin_contained_poles(PoleSet& poles, const std::vector<Point>& samples,
                                 double factor, const ProgressCallback& progress);

}  // namespace powercrust::internal
