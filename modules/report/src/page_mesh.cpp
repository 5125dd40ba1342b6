// SPDX-License-Identifier: GPL-3.0-or-later
#include "page_mesh.h"

#include <string>

#include "powercrust/mesh/property_names.h"

namespace powercrust::report::internal {
namespace {

void append(std::vector<float>& out, double x, double y, double z) {
  out.push_back(float(x));
  out.push_back(float(y));
  out.push_back(float(z));
}

// A vertex property of type double as floats; empty if there is none.
std::vector<float> vertex_values(const mesh::PolyMesh& m, const char* name) {
  OpenMesh::VPropHandleT<double> handle;
  std::vector<float> values;
  if (!m.get_property_handle(handle, name)) return values;
  values.reserve(m.n_vertices());
  for (const auto v : m.vertices()) values.push_back(float(m.property(handle, v)));
  return values;
}

}  // namespace

PageMesh crust_page_mesh(const mesh::PolyMesh& crust) {
  PageMesh page;
  page.positions.reserve(3 * crust.n_vertices());
  for (const auto v : crust.vertices()) {
    const auto& p = crust.point(v);
    append(page.positions, p[0], p[1], p[2]);
  }
  std::vector<std::uint32_t> corners;
  for (const auto f : crust.faces()) {
    if (crust.status(f).deleted()) continue;
    corners.clear();
    for (const auto v : crust.fv_range(f)) corners.push_back(std::uint32_t(v.idx()));
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
      page.triangles.insert(page.triangles.end(), {corners[0], corners[i], corners[i + 1]});
  }
  page.values.push_back(vertex_values(crust, mesh::property::thickness));
  page.values.push_back(vertex_values(crust, mesh::property::lfs));
  return page;
}

PageMesh medial_axis_page_mesh(const Result& result) {
  const PowerShape& shape = result.power_shape;
  PageMesh page;
  page.values.resize(1);
  for (const Index pole : shape.vertex_pole) {
    const Pole& p = result.poles[pole];
    append(page.positions, p.center.x(), p.center.y(), p.center.z());
    page.values[0].push_back(float(p.radius));
  }
  for (const auto& t : shape.triangles) page.triangles.insert(page.triangles.end(), t.begin(), t.end());
  for (const auto& e : shape.edges) page.edges.insert(page.edges.end(), e.begin(), e.end());
  return page;
}

std::vector<float> thinned_points(const std::vector<Point>& points, std::size_t limit) {
  std::vector<float> out;
  if (points.empty() || limit == 0) return out;
  const double step = points.size() <= limit ? 1.0 : double(points.size()) / double(limit);
  for (double i = 0; i < double(points.size()); i += step) {
    const Point& p = points[std::size_t(i)];
    append(out, p.x(), p.y(), p.z());
  }
  return out;
}

}  // namespace powercrust::report::internal
