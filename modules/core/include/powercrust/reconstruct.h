// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust {

// The power crust of a point sample: the whole algorithm of §5, from samples
// to the crust (a closed, oriented polygon surface) and the power shape.
// Throws powercrust::Error on input that bounds no solid (fewer than four
// distinct points, all points coplanar, NaN or infinite coordinates) and on
// options out of range.
Result reconstruct(const std::vector<Point>& points, const Options& options = {},
                   const ProgressCallback& progress = {});

// The same with oriented normals (pointing out of the solid), one per point,
// as evidence for the labeling (Options::normal_use); empty: none. A zero
// or non-finite normal counts as unknown. Throws powercrust::Error when the
// counts differ.
Result reconstruct_with_normals(const std::vector<Point>& points,
                                const std::vector<Point>& normals, const Options& options = {},
                                const ProgressCallback& progress = {});

}  // namespace powercrust
