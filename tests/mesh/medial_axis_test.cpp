// SPDX-License-Identifier: GPL-3.0-or-later
// medial_axis_mesh on the power shape of a sampled unit sphere, whose
// medial axis is its centre: every polar ball there has radius about 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "powercrust/mesh/poly_mesh.h"
#include "test_support.h"

namespace powercrust::mesh::test {
namespace {

TEST(mesh_medial_axis, VerticesAreInnerPolesWithTheirRadii) {
  const Result& r = sphere_result();
  std::vector<std::array<Index, 2>> lone;
  BuildReport report;
  const PolyMesh m = medial_axis_mesh(r, &lone, &report);
  const PowerShape& s = r.power_shape;
  ASSERT_GT(s.vertex_pole.size(), 0u);
  EXPECT_EQ(m.n_vertices(), s.vertex_pole.size() + report.vertices_duplicated);
  EXPECT_EQ(m.n_faces(), s.triangles.size());
  EXPECT_EQ(report.faces, s.triangles.size());

  OpenMesh::VPropHandleT<double> radius;
  OpenMesh::VPropHandleT<int> pole;
  ASSERT_TRUE(m.get_property_handle(radius, property::radius));
  ASSERT_TRUE(m.get_property_handle(pole, property::pole));
  EXPECT_TRUE(m.property(radius).persistent());
  for (const auto v : m.vertices()) {
    const Pole& p = r.poles.at(m.property(pole, v));
    ASSERT_EQ(p.label, PoleLabel::Inner);
    ASSERT_EQ(m.point(v), OpenMesh::Vec3d(p.center.data()));
    ASSERT_EQ(m.property(radius, v), p.radius);
    ASSERT_NEAR(m.property(radius, v), 1.0, 0.1) << "vertex " << v.idx();
  }
  // Original vertices keep their power-shape index.
  for (std::size_t i = 0; i < s.vertex_pole.size(); ++i) {
    ASSERT_EQ(m.property(pole, m.vertex_handle(static_cast<unsigned>(i))), static_cast<int>(s.vertex_pole[i]));
  }
}

TEST(mesh_medial_axis, TrianglesAndLoneEdgesAreThePowerShapes) {
  const Result& r = sphere_result();
  std::vector<std::array<Index, 2>> lone;
  const PolyMesh m = medial_axis_mesh(r, &lone);
  OpenMesh::VPropHandleT<int> pole;
  ASSERT_TRUE(m.get_property_handle(pole, property::pole));

  // Each mesh triangle is a power-shape triangle, up to orientation and
  // vertex copies (compared through the poles).
  std::multiset<std::array<int, 3>> expected, got;
  for (const auto& t : r.power_shape.triangles) {
    std::array<int, 3> p = {static_cast<int>(r.power_shape.vertex_pole[t[0]]),
                            static_cast<int>(r.power_shape.vertex_pole[t[1]]),
                            static_cast<int>(r.power_shape.vertex_pole[t[2]])};
    std::sort(p.begin(), p.end());
    expected.insert(p);
  }
  for (const auto f : m.faces()) {
    std::array<int, 3> p{};
    int k = 0;
    for (const auto v : m.fv_range(f)) p[k++] = m.property(pole, v);
    ASSERT_EQ(k, 3);
    std::sort(p.begin(), p.end());
    got.insert(p);
  }
  EXPECT_EQ(got, expected);

  EXPECT_EQ(lone, r.power_shape.edges);
  OpenMesh::MPropHandleT<std::vector<int>> stored;
  ASSERT_TRUE(m.get_property_handle(stored, property::lone_edges));
  EXPECT_TRUE(m.mproperty(stored).persistent());
  const std::vector<int>& flat = m.property(stored);
  ASSERT_EQ(flat.size(), 2 * lone.size());
  for (std::size_t i = 0; i < lone.size(); ++i) {
    EXPECT_EQ(flat[2 * i], static_cast<int>(lone[i][0]));
    EXPECT_EQ(flat[2 * i + 1], static_cast<int>(lone[i][1]));
  }
}

TEST(mesh_medial_axis, NonManifoldTrianglesGetDuplicatedVertices) {
  // Three triangles on one edge, as the medial axis has at its seams: the
  // third cannot join OpenMesh's two-sided edge either way round.
  Result r;
  for (int i = 0; i < 5; ++i) {
    Pole p;
    p.center = Point(i == 2 ? 1 : 0, i == 3 ? 1 : (i == 4 ? -1 : 0), i == 1 ? 1 : (i == 2 ? 0 : 0.5));
    p.radius = 0.1 * (i + 1);
    p.label = PoleLabel::Inner;
    r.poles.push_back(p);
    r.power_shape.vertex_pole.push_back(static_cast<Index>(i));
  }
  r.power_shape.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}};
  r.power_shape.edges = {{2, 3}};
  BuildReport report;
  const PolyMesh m = medial_axis_mesh(r, nullptr, &report);
  EXPECT_EQ(m.n_faces(), 3u);
  EXPECT_EQ(report.faces_failed, 1u);
  EXPECT_EQ(report.vertices_duplicated, 3u);
  OpenMesh::VPropHandleT<double> radius;
  ASSERT_TRUE(m.get_property_handle(radius, property::radius));
  for (unsigned v = 5; v < m.n_vertices(); ++v) {  // copies carry their original's radius
    const auto vh = m.vertex_handle(v);
    bool found = false;
    for (unsigned o = 0; o < 5; ++o) {
      if (m.point(m.vertex_handle(o)) == m.point(vh)) {
        EXPECT_EQ(m.property(radius, vh), m.property(radius, m.vertex_handle(o)));
        found = true;
      }
    }
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace powercrust::mesh::test
