// SPDX-License-Identifier: GPL-3.0-or-later
// write_mesh / read_mesh round trips of the sphere's crust and medial axis.
#include <gtest/gtest.h>

#include <cmath>

#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/surface_report.h"
#include "test_support.h"

namespace powercrust::mesh::test {
namespace {

const PolyMesh& sphere_crust() {
  static const PolyMesh mesh = crust_mesh(sphere_result());
  return mesh;
}

std::vector<std::vector<int>> face_lists(const PolyMesh& m) {
  std::vector<std::vector<int>> faces;
  for (const auto f : m.faces()) {
    faces.emplace_back();
    for (const auto v : m.fv_range(f)) faces.back().push_back(v.idx());
  }
  return faces;
}

template <class T, class Handle, class Elements>
void expect_same_property(const PolyMesh& a, const PolyMesh& b, const char* name, Elements elements) {
  Handle ha, hb;
  ASSERT_TRUE(a.get_property_handle(ha, name)) << name;
  ASSERT_TRUE(b.get_property_handle(hb, name)) << name << " not read back";
  for (const auto e : elements) ASSERT_EQ(a.property(ha, e), b.property(hb, e)) << name << " " << e.idx();
}

void expect_same_scalar_properties(const PolyMesh& a, const PolyMesh& b) {
  using VD = OpenMesh::VPropHandleT<double>;
  using FD = OpenMesh::FPropHandleT<double>;
  using FI = OpenMesh::FPropHandleT<int>;
  expect_same_property<double, VD>(a, b, property::thickness, a.vertices());
  expect_same_property<double, VD>(a, b, property::lfs, a.vertices());
  expect_same_property<int, FI>(a, b, property::inner_pole, a.faces());
  expect_same_property<int, FI>(a, b, property::outer_pole, a.faces());
  expect_same_property<double, FD>(a, b, property::inner_radius, a.faces());
  expect_same_property<double, FD>(a, b, property::outer_radius, a.faces());
}

// Float coordinates: within float rounding of the double ones.
void expect_points_to_float_precision(const PolyMesh& a, const PolyMesh& b) {
  ASSERT_EQ(a.n_vertices(), b.n_vertices());
  for (const auto v : a.vertices()) {
    const OpenMesh::Vec3d pa = a.point(v), pb = b.point(b.vertex_handle(v.idx()));
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(pa[k], pb[k], 1e-7 * (1 + std::abs(pa[k])));
  }
}

TEST(mesh_io, OmKeepsEverythingExactly) {
  TempDir tmp;
  const PolyMesh& m = sphere_crust();
  std::string warning = "stale";
  write_mesh(m, tmp.path("crust.om"), {}, &warning);
  EXPECT_TRUE(warning.empty()) << ".om keeps doubles: " << warning;
  const PolyMesh back = read_mesh(tmp.path("crust.om"));
  ASSERT_EQ(back.n_vertices(), m.n_vertices());
  for (const auto v : m.vertices()) ASSERT_EQ(back.point(v), m.point(v));
  EXPECT_EQ(face_lists(back), face_lists(m));
  expect_same_scalar_properties(m, back);
  using FV = OpenMesh::FPropHandleT<OpenMesh::Vec3d>;
  expect_same_property<OpenMesh::Vec3d, FV>(m, back, property::inner_center, m.faces());
  expect_same_property<OpenMesh::Vec3d, FV>(m, back, property::outer_center, m.faces());
  EXPECT_TRUE(back._get_vprop(property::thickness)->persistent());
}

TEST(mesh_io, PlyKeepsPolygonsAndScalarProperties) {
  TempDir tmp;
  const PolyMesh& m = sphere_crust();
  for (const bool binary : {true, false}) {
    const std::string path = tmp.path(binary ? "crust.ply" : "crust_ascii.ply");
    std::string warning;
    write_mesh(m, path, WriteOptions{binary, true}, &warning);
    EXPECT_TRUE(warning.empty()) << warning;  // unit sphere at the origin: float is plenty
    const PolyMesh back = read_mesh(path);
    expect_points_to_float_precision(m, back);
    EXPECT_EQ(face_lists(back), face_lists(m));
    // OpenMesh writes double properties as PLY doubles (ascii with 17
    // digits), so they come back exactly, not just to float precision.
    expect_same_scalar_properties(m, back);
    EXPECT_TRUE(back._get_fprop(property::inner_pole)->persistent());
  }
}

TEST(mesh_io, WithoutPropertiesNoneAreWritten) {
  TempDir tmp;
  for (const char* name : {"bare.om", "bare.ply"}) {
    write_mesh(sphere_crust(), tmp.path(name), WriteOptions{true, false});
    const PolyMesh back = read_mesh(tmp.path(name));
    EXPECT_EQ(back.n_faces(), sphere_crust().n_faces());
    EXPECT_EQ(back._get_vprop(property::thickness), nullptr) << name;
    EXPECT_EQ(back._get_fprop(property::inner_pole), nullptr) << name;
  }
  // The mesh written from is untouched.
  EXPECT_TRUE(sphere_crust()._get_vprop(property::thickness)->persistent());
}

TEST(mesh_io, OffAndObjKeepTopology) {
  TempDir tmp;
  const PolyMesh& m = sphere_crust();
  for (const char* name : {"crust.off", "crust.obj"}) {
    write_mesh(m, tmp.path(name));
    const PolyMesh back = read_mesh(tmp.path(name));
    expect_points_to_float_precision(m, back);
    EXPECT_EQ(face_lists(back), face_lists(m)) << name;
    const SurfaceTopology t = check_mesh(back);
    EXPECT_TRUE(t.closed_oriented_manifold()) << name;
    EXPECT_EQ(t.euler_characteristic, 2) << name;
  }
}

TEST(mesh_io, StlIsATriangulatedCopy) {
  TempDir tmp;
  const PolyMesh& m = sphere_crust();
  std::size_t triangles = 0;
  for (const auto f : m.faces()) triangles += m.valence(f) - 2;
  for (const bool binary : {true, false}) {
    write_mesh(m, tmp.path("crust.stl"), WriteOptions{binary, true});
    const PolyMesh back = read_mesh(tmp.path("crust.stl"));
    EXPECT_EQ(back.n_faces(), triangles);
    const SurfaceTopology t = check_mesh(back);  // STL readers weld by position
    EXPECT_TRUE(t.closed_oriented_manifold());
    EXPECT_EQ(t.euler_characteristic, 2);
  }
}

TEST(mesh_io, MedialAxisOmKeepsLoneEdgesAndRadii) {
  TempDir tmp;
  const PolyMesh m = medial_axis_mesh(sphere_result());
  write_mesh(m, tmp.path("axis.om"));
  const PolyMesh back = read_mesh(tmp.path("axis.om"));
  EXPECT_EQ(face_lists(back), face_lists(m));
  using VD = OpenMesh::VPropHandleT<double>;
  using VI = OpenMesh::VPropHandleT<int>;
  expect_same_property<double, VD>(m, back, property::radius, m.vertices());
  expect_same_property<int, VI>(m, back, property::pole, m.vertices());
  OpenMesh::MPropHandleT<std::vector<int>> a, b;
  ASSERT_TRUE(m.get_property_handle(a, property::lone_edges));
  ASSERT_TRUE(back.get_property_handle(b, property::lone_edges));
  EXPECT_EQ(back.property(b), m.property(a));
}

TEST(mesh_io, FloatFormatsWarnWhenCoordinatesAreFarFromTheOrigin) {
  PolyMesh far = sphere_crust();
  for (const auto v : far.vertices()) far.point(v) += OpenMesh::Vec3d(3e6, -2e6, 5e5);
  TempDir tmp;
  std::string warning;
  write_mesh(far, tmp.path("far.ply"), {}, &warning);
  EXPECT_NE(warning.find("far.ply"), std::string::npos) << warning;
  EXPECT_EQ(warning.find('\n'), std::string::npos);
  write_mesh(far, tmp.path("far.om"), {}, &warning);
  EXPECT_TRUE(warning.empty()) << warning;
}

TEST(mesh_io, ErrorsNameTheFile) {
  TempDir tmp;
  std::string m = error_message([&] { write_mesh(sphere_crust(), tmp.path("mesh.xyz")); });
  EXPECT_NE(m.find("mesh.xyz"), std::string::npos) << m;
  EXPECT_NE(m.find(".om"), std::string::npos) << m;  // lists the supported extensions
  m = error_message([&] { read_mesh(tmp.path("missing.ply")); });
  EXPECT_NE(m.find("missing.ply"), std::string::npos) << m;
  write_bytes(tmp.path("junk.off"), "this is not an OFF file\n");
  m = error_message([&] { read_mesh(tmp.path("junk.off")); });
  EXPECT_NE(m.find("junk.off"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

}  // namespace
}  // namespace powercrust::mesh::test
