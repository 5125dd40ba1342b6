// SPDX-License-Identifier: GPL-3.0-or-later
// A solid far from the origin for its size, as a scan in a georeferenced
// frame is (here 4.5 million units out, a shape 2 across): float
// coordinates would put its vertices on a grid of half units. The mesh
// files keep it exactly, and read_mesh reads it back exactly.
#include <gtest/gtest.h>

#include <filesystem>

#include "powercrust/mesh/mesh_io.h"
#include "powercrust/reconstruct.h"
#include "self_intersections.h"
#include "test_support.h"

namespace powercrust::mesh::test {
namespace {

const Point kFarOffset(4.5e6, 5.2e6, 100.0);

const PolyMesh& far_crust() {
  static const PolyMesh mesh = [] {
    std::vector<Point> points = sphere_points(3000, 20240611);
    for (Point& p : points) p += kFarOffset;
    return crust_mesh(reconstruct(points));
  }();
  return mesh;
}

void expect_same_mesh(const PolyMesh& a, const PolyMesh& b, const std::string& what) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices()) << what;
  ASSERT_EQ(a.n_faces(), b.n_faces()) << what;
  for (const auto v : a.vertices()) ASSERT_EQ(a.point(v), b.point(b.vertex_handle(v.idx()))) << what << " vertex " << v.idx();
  for (const auto f : a.faces()) {
    std::vector<int> fa, fb;
    for (const auto v : a.fv_range(f)) fa.push_back(v.idx());
    for (const auto v : b.fv_range(b.face_handle(f.idx()))) fb.push_back(v.idx());
    ASSERT_EQ(fa, fb) << what << " face " << f.idx();
  }
}

// The crust as its triangles (each polygon fanned from its first corner).
powercrust::test::TriangleMesh triangles_of(const PolyMesh& m) {
  powercrust::test::TriangleMesh t;
  for (const auto v : m.vertices()) t.vertices.emplace_back(m.point(v)[0], m.point(v)[1], m.point(v)[2]);
  for (const auto f : m.faces()) {
    std::vector<Index> c;
    for (const auto v : m.fv_range(f)) c.push_back(static_cast<Index>(v.idx()));
    for (std::size_t k = 1; k + 1 < c.size(); ++k) t.triangles.push_back({c[0], c[k], c[k + 1]});
  }
  return t;
}

TEST(mesh_far_coordinates, TheSolidIsStillValidFarFromTheOrigin) {
  ASSERT_GT(far_crust().n_faces(), 1000u);
  const auto count = powercrust::test::self_intersections(triangles_of(far_crust()));
  EXPECT_EQ(count.pairs, 0u);
  EXPECT_EQ(count.degenerate, 0u);
}

TEST(mesh_far_coordinates, PlyObjAndOffKeepTheCoordinatesExactly) {
  TempDir tmp;
  for (const char* name : {"crust.ply", "crust_ascii.ply", "crust.obj", "crust.off"}) {
    const std::string path = tmp.path(name);
    write_mesh(far_crust(), path, WriteOptions{std::string(name) != "crust_ascii.ply", true});
    const PolyMesh back = read_mesh(path);
    expect_same_mesh(far_crust(), back, name);
    const auto count = powercrust::test::self_intersections(triangles_of(back));
    EXPECT_EQ(count.pairs, 0u) << name;
    EXPECT_EQ(count.degenerate, 0u) << name;
  }
}

TEST(mesh_far_coordinates, PlyKeepsTheScalarProperties) {
  TempDir tmp;
  write_mesh(far_crust(), tmp.path("crust.ply"));
  EXPECT_NE(read_bytes(tmp.path("crust.ply")).find("property double x\n"), std::string::npos);
  const PolyMesh back = read_mesh(tmp.path("crust.ply"));
  for (const char* name : {property::inner_radius, property::outer_radius}) {
    OpenMesh::FPropHandleT<double> ha, hb;
    ASSERT_TRUE(far_crust().get_property_handle(ha, name));
    ASSERT_TRUE(back.get_property_handle(hb, name)) << name;
    for (const auto f : far_crust().faces()) ASSERT_EQ(far_crust().property(ha, f), back.property(hb, f)) << name;
  }
  OpenMesh::FPropHandleT<int> ia, ib;
  ASSERT_TRUE(far_crust().get_property_handle(ia, property::inner_pole));
  ASSERT_TRUE(back.get_property_handle(ib, property::inner_pole));
  for (const auto f : far_crust().faces()) ASSERT_EQ(far_crust().property(ia, f), back.property(ib, f));
}

TEST(mesh_far_coordinates, StlIsRefusedWithoutAFileLeft) {
  TempDir tmp;
  const std::string message = error_message([&] { write_mesh(far_crust(), tmp.path("crust.stl")); });
  EXPECT_NE(message.find("STL holds float coordinates"), std::string::npos) << message;
  EXPECT_TRUE(tmp.entries().empty());
}

TEST(mesh_far_coordinates, MeshesNearTheOriginKeepFloatPly) {
  TempDir tmp;
  write_mesh(crust_mesh(sphere_result()), tmp.path("crust.ply"));
  EXPECT_NE(read_bytes(tmp.path("crust.ply")).find("property float x\n"), std::string::npos);
}

}  // namespace
}  // namespace powercrust::mesh::test
