// SPDX-License-Identifier: GPL-3.0-or-later
// crust_mesh on the power crust of a sampled unit sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/mesh/surface_report.h"
#include "test_support.h"

namespace powercrust::mesh::test {
namespace {

class mesh_crust : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { mesh_ = new PolyMesh(crust_mesh(sphere_result(), &report_)); }
  static void TearDownTestSuite() {
    delete mesh_;
    mesh_ = nullptr;
  }
  static const PolyMesh& mesh() { return *mesh_; }

  template <class Handle>
  static Handle handle(const char* name) {
    Handle h;
    EXPECT_TRUE(mesh_->get_property_handle(h, name)) << name;
    return h;
  }

  static PolyMesh* mesh_;
  static BuildReport report_;
};
PolyMesh* mesh_crust::mesh_ = nullptr;
BuildReport mesh_crust::report_;

TEST_F(mesh_crust, IsAClosedSphereOfPolygons) {
  const Result& r = sphere_result();
  EXPECT_EQ(mesh().n_faces(), r.crust.faces.size());
  EXPECT_EQ(mesh().n_vertices(), r.crust.vertices.size());  // nothing duplicated
  EXPECT_EQ(report_.faces, r.crust.faces.size());
  EXPECT_EQ(report_.faces_failed, 0u);
  EXPECT_EQ(report_.vertices_duplicated, 0u);

  for (const auto h : mesh().halfedges()) ASSERT_FALSE(mesh().is_boundary(h));
  std::size_t polygons = 0;
  for (const auto f : mesh().faces()) {
    std::set<int> corners;
    for (const auto v : mesh().fv_range(f)) corners.insert(v.idx());
    ASSERT_GE(corners.size(), 3u);
    ASSERT_EQ(corners.size(), mesh().valence(f));
    polygons += corners.size() > 3;
  }
  EXPECT_GT(polygons, 0u) << "power crust faces are polygons, not only triangles";

  const long euler = static_cast<long>(mesh().n_vertices()) - static_cast<long>(mesh().n_edges()) +
                     static_cast<long>(mesh().n_faces());
  EXPECT_EQ(euler, 2);
  const SurfaceTopology t = check_mesh(mesh());
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.components, 1u);
}

// A polygon's corners rotated to start at the smallest index: the same key
// for the same oriented polygon wherever it starts.
std::vector<Index> canonical(std::vector<Index> corners) {
  std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
  return corners;
}

std::vector<Index> mesh_corners(const PolyMesh& m, OpenMesh::FaceHandle f) {
  std::vector<Index> corners;
  for (const auto v : m.fv_range(f)) corners.push_back(static_cast<Index>(v.idx()));
  return canonical(corners);
}

TEST_F(mesh_crust, FacesAreTheCrustPolygonsWithTheirPoleData) {
  // Faces went in breadth-first, so mesh face i is not crust face i: each
  // mesh face is matched to its crust polygon by its oriented corners.
  const Result& r = sphere_result();
  const Crust& c = r.crust;
  std::map<std::vector<Index>, std::size_t> polygon;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    polygon[canonical(std::vector<Index>(c.faces.begin(f), c.faces.end(f)))] = f;
  }
  const auto inner = handle<OpenMesh::FPropHandleT<int>>(property::inner_pole);
  const auto outer = handle<OpenMesh::FPropHandleT<int>>(property::outer_pole);
  const auto inner_r = handle<OpenMesh::FPropHandleT<double>>(property::inner_radius);
  const auto outer_r = handle<OpenMesh::FPropHandleT<double>>(property::outer_radius);
  const auto inner_c = handle<OpenMesh::FPropHandleT<OpenMesh::Vec3d>>(property::inner_center);
  const auto outer_c = handle<OpenMesh::FPropHandleT<OpenMesh::Vec3d>>(property::outer_center);
  std::set<std::size_t> matched;
  for (const auto fh : mesh().faces()) {
    const auto it = polygon.find(mesh_corners(mesh(), fh));
    ASSERT_NE(it, polygon.end()) << "face " << fh.idx() << " is no crust polygon (with its orientation)";
    const std::size_t f = it->second;
    matched.insert(f);
    const Pole& pi = r.poles[c.inner_pole[f]];
    const Pole& po = r.poles[c.outer_pole[f]];
    ASSERT_EQ(mesh().property(inner, fh), static_cast<int>(c.inner_pole[f]));
    ASSERT_EQ(mesh().property(outer, fh), static_cast<int>(c.outer_pole[f]));
    ASSERT_EQ(pi.label, PoleLabel::Inner);
    ASSERT_EQ(po.label, PoleLabel::Outer);
    ASSERT_EQ(mesh().property(inner_r, fh), pi.radius);
    ASSERT_EQ(mesh().property(outer_r, fh), po.radius);
    ASSERT_EQ(mesh().property(inner_c, fh), OpenMesh::Vec3d(pi.center.data()));
    ASSERT_EQ(mesh().property(outer_c, fh), OpenMesh::Vec3d(po.center.data()));
  }
  EXPECT_EQ(matched.size(), c.faces.size());
  for (const auto v : mesh().vertices()) {
    ASSERT_EQ(mesh().point(v), OpenMesh::Vec3d(c.vertices[v.idx()].data()));
  }
}

TEST_F(mesh_crust, VertexDistancesAreSensibleOnTheUnitSphere) {
  const auto thickness = handle<OpenMesh::VPropHandleT<double>>(property::thickness);
  const auto lfs = handle<OpenMesh::VPropHandleT<double>>(property::lfs);
  for (const auto v : mesh().vertices()) {
    // The inner poles of a sphere cluster at its centre.
    ASSERT_NEAR(mesh().property(thickness, v), 1.0, 0.1) << "vertex " << v.idx();
    ASSERT_GT(mesh().property(lfs, v), 0.0);
    // Inner poles are among all poles, so the nearest pole is no farther.
    ASSERT_LE(mesh().property(lfs, v), mesh().property(thickness, v));
  }
}

TEST_F(mesh_crust, NormalsPointOutOfTheSphere) {
  for (const auto f : mesh().faces()) {
    ASSERT_GT(OpenMesh::dot(mesh().normal(f), mesh().calc_face_centroid(f)), 0.0);
  }
  for (const auto v : mesh().vertices()) ASSERT_GT(OpenMesh::dot(mesh().normal(v), mesh().point(v)), 0.0);
}

TEST_F(mesh_crust, PropertiesArePersistent) {
  for (const char* name : {property::thickness, property::lfs}) {
    const auto* p = mesh()._get_vprop(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_TRUE(p->persistent()) << name;
  }
  for (const char* name : {property::inner_pole, property::outer_pole, property::inner_radius,
                           property::outer_radius, property::inner_center, property::outer_center}) {
    const auto* p = mesh()._get_fprop(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_TRUE(p->persistent()) << name;
  }
}

TEST_F(mesh_crust, FanTriangulationIntoTriMeshStaysClosed) {
  // TriMesh shares the traits: the crust's convex faces fanned into it.
  TriMesh tri;
  for (const auto v : mesh().vertices()) tri.add_vertex(mesh().point(v));
  std::size_t expected = 0;
  for (const auto f : mesh().faces()) {
    std::vector<TriMesh::VertexHandle> c;
    for (const auto v : mesh().fv_range(f)) c.push_back(tri.vertex_handle(v.idx()));
    // Two faces may share two corners that neither joins by an edge; a fan
    // from such a corner would double an edge, so start at a free corner.
    const std::size_t n = c.size();
    std::size_t apex = 0;
    auto fan_is_free = [&](std::size_t a) {
      for (std::size_t k = 2; k + 1 < n; ++k)
        if (tri.find_halfedge(c[a], c[(a + k) % n]).is_valid()) return false;
      return true;
    };
    while (apex < n && !fan_is_free(apex)) ++apex;
    ASSERT_LT(apex, n) << "face " << f.idx() << " has no corner to fan from";
    for (std::size_t k = 1; k + 1 < n; ++k)
      ASSERT_TRUE(tri.add_face(c[apex], c[(apex + k) % n], c[(apex + k + 1) % n]).is_valid());
    expected += c.size() - 2;
  }
  EXPECT_EQ(tri.n_faces(), expected);
  for (const auto h : tri.halfedges()) ASSERT_FALSE(tri.is_boundary(h));
}

TEST(mesh_crust_input, InconsistentResultThrows) {
  Result r = sphere_result();
  r.crust.inner_pole.pop_back();
  EXPECT_FALSE(error_message([&] { crust_mesh(r); }).empty());
  r = sphere_result();
  r.crust.faces.indices[0] = static_cast<Index>(r.crust.vertices.size());
  EXPECT_FALSE(error_message([&] { crust_mesh(r); }).empty());
}

}  // namespace
}  // namespace powercrust::mesh::test
