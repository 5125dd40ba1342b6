// SPDX-License-Identifier: GPL-3.0-or-later
// apps/decimate_crust: the crust of 20000 ellipsoid samples decimated to a
// quarter of its triangles stays closed and within 1% of the bounding-box
// diagonal of the true surface; face properties follow every triangle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "crust_decimation.h"
#include "powercrust/error.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/mesh/property_names.h"
#include "powercrust/mesh/surface_report.h"
#include "powercrust/reconstruct.h"
#include "process_support.h"
#include "shapes.h"
#include "surface_distance.h"

namespace powercrust::decimate {
namespace {

namespace prop = mesh::property;

// The mesh as a Crust, for the distance helpers of tests/support.
Crust as_crust(const mesh::PolyMesh& m) {
  Crust c;
  for (const auto v : m.vertices()) c.vertices.push_back(Point(m.point(v)[0], m.point(v)[1], m.point(v)[2]));
  std::vector<Index> corners;
  for (const auto f : m.faces()) {
    corners.clear();
    for (const auto v : m.fv_range(f)) corners.push_back(Index(v.idx()));
    c.faces.add(corners.data(), corners.data() + corners.size());
  }
  return c;
}

std::size_t fan_triangles(const mesh::PolyMesh& m) {
  std::size_t n = 0;
  for (const auto f : m.faces()) n += m.valence(f) - 2;
  return n;
}

class decimate_crust_ellipsoid : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const test::Shape shape = test::ellipsoid();
    const Result result = reconstruct(shape.sample(20000, test::Density::Uniform, 7));
    crust_ = new mesh::PolyMesh(mesh::crust_mesh(result));
    decimated_ = new mesh::PolyMesh(decimate::decimate_crust(*crust_, 0.25, &report_));
    reference_ = new test::TriangleMesh(shape.reference());
  }
  static void TearDownTestSuite() {
    delete crust_;
    delete decimated_;
    delete reference_;
  }
  static double diagonal() { return test::bbox_diagonal(reference_->vertices); }

  static mesh::PolyMesh* crust_;
  static mesh::PolyMesh* decimated_;
  static test::TriangleMesh* reference_;
  static DecimationReport report_;
};
mesh::PolyMesh* decimate_crust_ellipsoid::crust_ = nullptr;
mesh::PolyMesh* decimate_crust_ellipsoid::decimated_ = nullptr;
test::TriangleMesh* decimate_crust_ellipsoid::reference_ = nullptr;
DecimationReport decimate_crust_ellipsoid::report_;

TEST_F(decimate_crust_ellipsoid, KeepsAQuarterOfTheTriangles) {
  EXPECT_EQ(report_.polygons, crust_->n_faces());
  EXPECT_EQ(report_.triangles, fan_triangles(*crust_));
  EXPECT_EQ(report_.target_triangles, std::size_t(std::llround(0.25 * double(report_.triangles))));
  EXPECT_EQ(report_.faces, decimated_->n_faces());
  EXPECT_LE(report_.faces, report_.target_triangles);
  EXPECT_GE(report_.faces + 2, report_.target_triangles) << "stops at the target, not before";
  EXPECT_EQ(report_.vertices, decimated_->n_vertices());
  for (const auto f : decimated_->faces()) ASSERT_EQ(decimated_->valence(f), 3u);
  std::printf("[ measured ] %zu polygons -> %zu triangles -> %zu triangles, %zu -> %zu vertices\n",
              report_.polygons, report_.triangles, report_.faces, report_.vertices_before,
              report_.vertices);
}

TEST_F(decimate_crust_ellipsoid, StaysAClosedOrientedSphere) {
  ASSERT_TRUE(mesh::check_mesh(*crust_).closed_oriented_manifold());
  const SurfaceTopology t = mesh::check_mesh(*decimated_);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.genus(), 0);
}

TEST_F(decimate_crust_ellipsoid, StaysWithinOnePercentOfTheTrueSurface) {
  const double before = test::hausdorff(as_crust(*crust_), *reference_, 100000);
  const double after = test::hausdorff(as_crust(*decimated_), *reference_, 100000);
  // Also the mean distance of the decimated surface from the true one: the
  // Hausdorff distance of both meshes is set by the same worst spot.
  const test::DistanceStats from = test::distances(
      test::surface_points(test::triangulate(as_crust(*decimated_)), 100000, 3),
      test::MeshDistance(*reference_));
  std::printf("[ measured ] two-sided Hausdorff / bbox diagonal: crust %.5f%%, decimated %.5f%%; "
              "decimated -> true surface mean %.5f%%, max %.5f%%\n",
              100 * before / diagonal(), 100 * after / diagonal(), 100 * from.mean / diagonal(),
              100 * from.max / diagonal());
  EXPECT_LT(after, 0.01 * diagonal());
}

// Every triangle of the fan carries its polygon's values.
TEST_F(decimate_crust_ellipsoid, TrianglesInheritTheirPolygonsProperties) {
  const mesh::TriMesh triangles = triangulate(*crust_);
  ASSERT_EQ(triangles.n_faces(), fan_triangles(*crust_));
  ASSERT_EQ(triangles.n_vertices(), crust_->n_vertices());
  OpenMesh::FPropHandleT<int> from, to;
  OpenMesh::FPropHandleT<OpenMesh::Vec3d> from_c, to_c;
  ASSERT_TRUE(crust_->get_property_handle(from, prop::outer_pole));
  ASSERT_TRUE(triangles.get_property_handle(to, prop::outer_pole));
  ASSERT_TRUE(crust_->get_property_handle(from_c, prop::inner_center));
  ASSERT_TRUE(triangles.get_property_handle(to_c, prop::inner_center));
  int t = 0;
  for (const auto f : crust_->faces())
    for (std::size_t k = 0; k + 2 < crust_->valence(f); ++k, ++t) {
      const OpenMesh::FaceHandle tri(t);
      ASSERT_EQ(triangles.property(to, tri), crust_->property(from, f));
      ASSERT_EQ(triangles.property(to_c, tri), crust_->property(from_c, f));
    }
}

TEST_F(decimate_crust_ellipsoid, DecimatedMeshKeepsThePropertiesThroughAFile) {
  const pcl_test::ScratchDir dir;
  mesh::write_mesh(*decimated_, dir.path("d.om"));
  const mesh::PolyMesh back = mesh::read_mesh(dir.path("d.om"));
  EXPECT_EQ(back.n_faces(), decimated_->n_faces());
  for (const char* name : {prop::inner_pole, prop::outer_pole}) {
    OpenMesh::FPropHandleT<int> h;
    EXPECT_TRUE(back.get_property_handle(h, name)) << name;
  }
  for (const char* name : {prop::inner_radius, prop::outer_radius}) {
    OpenMesh::FPropHandleT<double> h;
    EXPECT_TRUE(back.get_property_handle(h, name)) << name;
  }
  for (const char* name : {prop::inner_center, prop::outer_center}) {
    OpenMesh::FPropHandleT<OpenMesh::Vec3d> h;
    EXPECT_TRUE(back.get_property_handle(h, name)) << name;
  }
  for (const char* name : {prop::thickness, prop::lfs}) {
    OpenMesh::VPropHandleT<double> h;
    EXPECT_TRUE(back.get_property_handle(h, name)) << name;
  }
}

TEST(decimate_crust_arguments, BadRatiosAndEmptyMeshesAreErrors) {
  mesh::TriMesh empty;
  for (double ratio : {0.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(check_ratio(ratio), Error) << ratio;
  EXPECT_NO_THROW(check_ratio(1.0));
  EXPECT_THROW(decimate(empty, 0.5), Error);
  EXPECT_THROW(decimate_crust(mesh::PolyMesh(), 0.5), Error);
}

}  // namespace
}  // namespace powercrust::decimate
