// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where the point readers put what they parse, so that every format treats
// NaN and infinite values the same way.
#include "powercrust/mesh/point_io.h"

namespace powercrust::mesh::internal {

enum class Added { Yes, Skipped, NonFinite };

// Appends point p (3 values) and, if normal is not null, its normal.
// A non-finite value makes the point Skipped (counted) when the options
// allow it, and NonFinite otherwise: the caller then reports its location.
Added add_point(PointCloudData& out, const ReadOptions& options, const double* p,
                const double* normal);

}  // namespace powercrust::mesh::internal
