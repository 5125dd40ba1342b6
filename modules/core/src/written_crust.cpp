// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/written_crust.h"

#include <algorithm>

#include <Eigen/Geometry>

#include "internal/parallel_blocks.h"

namespace powercrust::internal {

Written::Written(const std::vector<Point>& vertices) {
  Eigen::AlignedBox3d box;
  for (const Point& v : vertices) box.extend(v);
  const double far = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
  step_ = std::ldexp(far, -23);
  floats_ = !box.isEmpty() && step_ <= 1e-6 * box.diagonal().norm();
}

WrittenTriangles written_triangles(const Crust& crust, const Written& as_written) {
  WrittenTriangles w;
  w.points.resize(crust.vertices.size());
  parallel_range(0, w.points.size(), [&](std::size_t v) { w.points[v] = as_written(crust.vertices[v]); });
  std::size_t count = 0;  // reserved: the check's peak holds these arrays
  for (std::size_t f = 0; f < crust.faces.size(); ++f) count += std::max<std::size_t>(crust.faces.degree(f), 2) - 2;
  w.triangles.reserve(count);
  w.polygon_of.reserve(count);
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    const Index* c = crust.faces.begin(f);
    for (std::uint32_t k = 1; k + 1 < crust.faces.degree(f); ++k) {
      w.triangles.push_back({c[0], c[k], c[k + 1]});
      w.polygon_of.push_back(std::int64_t(f));
    }
  }
  return w;
}

double clearance_of(const std::vector<Point>& vertices) {
  Eigen::AlignedBox3d box;
  for (const Point& v : vertices) box.extend(v);
  return box.isEmpty() ? 0.0 : 2e-9 * box.diagonal().norm();
}

Contacts contacts_as_written(const Crust& crust, const Written& as_written, double clearance) {
  Contacts c{written_triangles(crust, as_written), {}, {}};
  c.meeting = find_triangle_intersections(c.written.points, c.written.triangles, nullptr, clearance, &c.near);
  return c;
}

Contacts contacts_after_change(const Contacts& before, const Crust& crust, const Written& as_written,
                               double clearance) {
  Contacts c{written_triangles(crust, as_written), {}, {}};
  TriangleContacts now = updated_triangle_intersections({before.written.points, before.written.triangles},
                                                        {before.meeting, before.near},
                                                        {c.written.points, c.written.triangles}, clearance);
  c.meeting = std::move(now.meeting), c.near = std::move(now.near);
  return c;
}

std::vector<std::int64_t> polygons_of(const WrittenTriangles& w, const std::vector<TriangleIndexPair>& pairs) {
  std::vector<std::int64_t> polygons;
  for (const auto& [a, b] : pairs) polygons.push_back(w.polygon_of[a]), polygons.push_back(w.polygon_of[b]);
  std::sort(polygons.begin(), polygons.end());
  polygons.erase(std::unique(polygons.begin(), polygons.end()), polygons.end());
  return polygons;
}

}  // namespace powercrust::internal
