// SPDX-License-Identifier: GPL-3.0-or-later
#include "point_collector.h"

#include <cmath>

namespace powercrust::mesh::internal {
namespace {

bool finite3(const double* v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

Added add_point(PointCloudData& out, const ReadOptions& options, const double* p,
                const double* normal) {
  // A NaN normal is as harmful downstream as a NaN coordinate.
  if (!finite3(p) || (normal && !finite3(normal))) {
    if (!options.skip_nonfinite) return Added::NonFinite;
    ++out.skipped_nonfinite;
    return Added::Skipped;
  }
  out.points.emplace_back(p[0], p[1], p[2]);
  if (normal) out.normals.emplace_back(normal[0], normal[1], normal[2]);
  return Added::Yes;
}

}  // namespace powercrust::mesh::internal
