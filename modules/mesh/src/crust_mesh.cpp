// SPDX-License-Identifier: GPL-3.0-or-later
// crust_mesh: Result::crust as an OpenMesh polygon mesh with pole data.
#include <string>

#include "face_adder.h"
#include "mesh_properties.h"
#include "nearest_point.h"
#include "openmesh_messages.h"
#include "powercrust/error.h"
#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh {
namespace {

using internal::add_persistent;

void check_crust(const Result& r) {
  const Crust& c = r.crust;
  const std::size_t faces = c.faces.size();
  if (c.inner_pole.size() != faces || c.outer_pole.size() != faces) {
    throw Error("crust_mesh: the result's per-face pole lists do not match its faces");
  }
  for (Index v : c.faces.indices) {
    if (v >= c.vertices.size()) throw Error("crust_mesh: a crust face uses a vertex that does not exist");
  }
  for (std::size_t f = 0; f < faces; ++f) {
    if (c.inner_pole[f] >= r.poles.size() || c.outer_pole[f] >= r.poles.size()) {
      throw Error("crust_mesh: a crust face names a pole that does not exist");
    }
  }
}

// The face properties: which cells of the power diagram the face separates.
struct FaceProperties {
  explicit FaceProperties(PolyMesh& m)
      : inner_pole(add_persistent<OpenMesh::FPropHandleT<int>>(m, property::inner_pole)),
        outer_pole(add_persistent<OpenMesh::FPropHandleT<int>>(m, property::outer_pole)),
        inner_radius(add_persistent<OpenMesh::FPropHandleT<double>>(m, property::inner_radius)),
        outer_radius(add_persistent<OpenMesh::FPropHandleT<double>>(m, property::outer_radius)),
        inner_center(add_persistent<OpenMesh::FPropHandleT<OpenMesh::Vec3d>>(m, property::inner_center)),
        outer_center(add_persistent<OpenMesh::FPropHandleT<OpenMesh::Vec3d>>(m, property::outer_center)) {}

  void set(PolyMesh& m, OpenMesh::FaceHandle fh, const Result& r, std::size_t f) const {
    const Index in = r.crust.inner_pole[f], out = r.crust.outer_pole[f];
    m.property(inner_pole, fh) = static_cast<int>(in);
    m.property(outer_pole, fh) = static_cast<int>(out);
    m.property(inner_radius, fh) = r.poles[in].radius;
    m.property(outer_radius, fh) = r.poles[out].radius;
    m.property(inner_center, fh) = internal::to_vec3d(r.poles[in].center);
    m.property(outer_center, fh) = internal::to_vec3d(r.poles[out].center);
  }

  OpenMesh::FPropHandleT<int> inner_pole, outer_pole;
  OpenMesh::FPropHandleT<double> inner_radius, outer_radius;
  OpenMesh::FPropHandleT<OpenMesh::Vec3d> inner_center, outer_center;
};

// thickness and lfs: distances to the nearest inner pole and to the
// nearest labeled pole, for every vertex (duplicates included), on the
// threads the reconstruction had.
void add_vertex_distances(PolyMesh& m, const Result& r) {
  std::vector<Point> inner, labeled;
  for (const Pole& p : r.poles) {
    if (p.label == PoleLabel::Unlabeled) continue;
    labeled.push_back(p.center);
    if (p.label == PoleLabel::Inner) inner.push_back(p.center);
  }
  std::vector<Point> corners;
  corners.reserve(m.n_vertices());
  for (const OpenMesh::VertexHandle v : m.vertices()) corners.push_back(internal::to_point(m.point(v)));
  const unsigned threads = r.options_used.threads;
  const std::vector<double> to_inner = internal::NearestPoint(inner).distances(corners, threads);
  const std::vector<double> to_any = internal::NearestPoint(labeled).distances(corners, threads);
  const auto thickness = add_persistent<OpenMesh::VPropHandleT<double>>(m, property::thickness);
  const auto lfs = add_persistent<OpenMesh::VPropHandleT<double>>(m, property::lfs);
  for (const OpenMesh::VertexHandle v : m.vertices()) {
    m.property(thickness, v) = to_inner[v.idx()];
    m.property(lfs, v) = to_any[v.idx()];
  }
}

}  // namespace

PolyMesh crust_mesh(const Result& r, BuildReport* report) {
  check_crust(r);
  const Crust& c = r.crust;
  PolyMesh mesh;
  mesh.reserve(c.vertices.size(), c.faces.indices.size() / 2, c.faces.size());
  for (const Point& p : c.vertices) mesh.add_vertex(internal::to_vec3d(p));

  const FaceProperties props(mesh);
  internal::FaceAdder adder(mesh, /*may_flip=*/false);
  {
    internal::OpenMeshMessages quiet;  // add_face complains on omerr when it refuses
    for (const std::size_t f : internal::breadth_first_order(c.faces)) {
      const OpenMesh::FaceHandle fh = adder.add(c.faces.begin(f), c.faces.end(f));
      if (fh.is_valid()) props.set(mesh, fh, r, f);
    }
  }
  add_vertex_distances(mesh, r);
  mesh.update_normals();
  if (report) *report = adder.report();
  return mesh;
}

}  // namespace powercrust::mesh
