// SPDX-License-Identifier: GPL-3.0-or-later
#include "self_intersections.h"

#include <iterator>
#include <utility>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include "surface_distance.h"

namespace powercrust::test {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Face = Mesh::Face_index;
}  // namespace

SelfIntersectionCount self_intersections(const TriangleMesh& in) {
  SelfIntersectionCount count;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex;
  vertex.reserve(in.vertices.size());
  for (const Point& p : in.vertices) vertex.push_back(mesh.add_vertex({p.x(), p.y(), p.z()}));
  for (const auto& t : in.triangles) {
    const auto& a = mesh.point(vertex[t[0]]);
    const auto& b = mesh.point(vertex[t[1]]);
    const auto& c = mesh.point(vertex[t[2]]);
    if (CGAL::collinear(a, b, c)) {
      ++count.degenerate;  // PMP's predicates assume non-degenerate faces
      continue;
    }
    if (mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]) == Mesh::null_face())
      ++count.not_added;
  }
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh, std::back_inserter(pairs));
  count.pairs = pairs.size();
  return count;
}

TriangleMesh manifold_part(const TriangleMesh& in) {
  TriangleMesh out{in.vertices, {}};
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex;
  for (const Point& p : in.vertices) vertex.push_back(mesh.add_vertex({p.x(), p.y(), p.z()}));
  for (const auto& t : in.triangles)
    if (!CGAL::collinear(mesh.point(vertex[t[0]]), mesh.point(vertex[t[1]]), mesh.point(vertex[t[2]])) &&
        mesh.add_face(vertex[t[0]], vertex[t[1]], vertex[t[2]]) != Mesh::null_face())
      out.triangles.push_back(t);
  return out;
}

SelfIntersectionCount self_intersections(const Crust& crust) {
  return self_intersections(triangulate(crust));
}

}  // namespace powercrust::test
