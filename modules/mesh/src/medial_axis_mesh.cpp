// SPDX-License-Identifier: GPL-3.0-or-later
// medial_axis_mesh: Result::power_shape as an OpenMesh mesh.
#include "face_adder.h"
#include "mesh_properties.h"
#include "openmesh_messages.h"
#include "powercrust/error.h"
#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh {
namespace {

using internal::add_persistent;

void check_power_shape(const Result& r) {
  const PowerShape& s = r.power_shape;
  for (Index p : s.vertex_pole) {
    if (p >= r.poles.size()) throw Error("medial_axis_mesh: a power-shape vertex names a pole that does not exist");
  }
  const std::size_t n = s.vertex_pole.size();
  for (const auto& t : s.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) throw Error("medial_axis_mesh: a triangle uses a vertex that does not exist");
  }
  for (const auto& e : s.edges) {
    if (e[0] >= n || e[1] >= n) throw Error("medial_axis_mesh: an edge uses a vertex that does not exist");
  }
}

Polygons triangles_as_polygons(const PowerShape& s) {
  Polygons out;
  out.indices.reserve(3 * s.triangles.size());
  out.offsets.reserve(s.triangles.size() + 1);
  for (const auto& t : s.triangles) out.add(t.data(), t.data() + 3);
  return out;
}

void store_lone_edges(PolyMesh& mesh, const PowerShape& s) {
  const auto h = internal::add_persistent_mesh_property<std::vector<int>>(mesh, property::lone_edges);
  std::vector<int>& flat = mesh.property(h);
  flat.reserve(2 * s.edges.size());
  for (const auto& e : s.edges) {
    flat.push_back(static_cast<int>(e[0]));
    flat.push_back(static_cast<int>(e[1]));
  }
}

}  // namespace

PolyMesh medial_axis_mesh(const Result& r, std::vector<std::array<Index, 2>>* lone_edges,
                          BuildReport* report) {
  check_power_shape(r);
  const PowerShape& s = r.power_shape;
  PolyMesh mesh;
  const auto radius = add_persistent<OpenMesh::VPropHandleT<double>>(mesh, property::radius);
  const auto pole = add_persistent<OpenMesh::VPropHandleT<int>>(mesh, property::pole);
  for (const Index p : s.vertex_pole) {
    const OpenMesh::VertexHandle v = mesh.add_vertex(internal::to_vec3d(r.poles[p].center));
    mesh.property(radius, v) = r.poles[p].radius;
    mesh.property(pole, v) = static_cast<int>(p);
  }

  const Polygons triangles = triangles_as_polygons(s);
  internal::FaceAdder adder(mesh, /*may_flip=*/true);
  {
    internal::OpenMeshMessages quiet;  // add_face complains on omerr when it refuses
    for (const std::size_t f : internal::breadth_first_order(triangles)) {
      adder.add(triangles.begin(f), triangles.end(f));
    }
  }
  for (const auto& [copy, original] : adder.copies()) {
    mesh.property(radius, copy) = mesh.property(radius, original);
    mesh.property(pole, copy) = mesh.property(pole, original);
  }
  store_lone_edges(mesh, s);
  mesh.update_normals();
  if (lone_edges) *lone_edges = s.edges;
  if (report) *report = adder.report();
  return mesh;
}

}  // namespace powercrust::mesh
