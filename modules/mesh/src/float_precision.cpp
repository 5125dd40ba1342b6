// SPDX-License-Identifier: GPL-3.0-or-later
#include "float_precision.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace powercrust::mesh::internal {
namespace {

constexpr double kTolerance = 1e-6;  // of the bounding-box diagonal

double rounding_error(const OpenMesh::Vec3d& p) {
  const OpenMesh::Vec3d rounded(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                static_cast<float>(p[2]));
  return (p - rounded).norm();
}

// The bounding-box diagonal and the largest coordinate magnitude of a mesh
// with vertices.
struct Extent {
  double diagonal = 0, farthest = 0;
};
Extent extent_of(const PolyMesh& mesh) {
  OpenMesh::Vec3d lo = mesh.point(*mesh.vertices().begin()), hi = lo;
  for (const OpenMesh::VertexHandle v : mesh.vertices()) lo.minimize(mesh.point(v)), hi.maximize(mesh.point(v));
  return {(hi - lo).norm(), std::max(lo.max_abs(), hi.max_abs())};
}

}  // namespace

std::string float_rounding_warning(const PolyMesh& mesh, const std::string& path) {
  if (mesh.n_vertices() == 0) return {};
  double worst = 0;
  for (const OpenMesh::VertexHandle v : mesh.vertices()) worst = std::max(worst, rounding_error(mesh.point(v)));
  const double diagonal = extent_of(mesh).diagonal;
  if (diagonal == 0 || worst <= kTolerance * diagonal) return {};
  std::ostringstream out;
  out.precision(3);
  out << path << ": this format stores float coordinates; rounding moves vertices by up to "
      << worst << " (" << worst / diagonal << " of the bounding-box diagonal); .om keeps doubles";
  return out.str();
}

bool float_step_too_coarse(const PolyMesh& mesh) {
  if (mesh.n_vertices() == 0) return false;
  const Extent e = extent_of(mesh);
  return std::ldexp(e.farthest, -23) > 0.5 * kTolerance * e.diagonal;
}

bool needs_double_coordinates(const PolyMesh& mesh) {
  for (const OpenMesh::VertexHandle v : mesh.vertices()) {
    const OpenMesh::Vec3d& p = mesh.point(v);
    for (int k = 0; k < 3; ++k)
      if (static_cast<double>(static_cast<float>(p[k])) != p[k]) return float_step_too_coarse(mesh);
  }
  return false;  // all floats: float coordinates lose nothing
}

}  // namespace powercrust::mesh::internal
