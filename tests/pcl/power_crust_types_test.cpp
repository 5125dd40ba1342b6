// SPDX-License-Identifier: GPL-3.0-or-later
// pcl::PowerCrust for every point type the library instantiates: a closed
// polygon surface from a sampled sphere, through both reconstruct overloads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <pcl/surface/power_crust.h>

#include "pcl_test_clouds.h"

namespace powercrust::pcl_test {
namespace {

// The test's type list is made from the library's own list, so a type added
// there is tested here without anyone remembering to.
template <class First, class... Rest>
struct DropFirst {
  using type = ::testing::Types<Rest...>;
};
#define POWERCRUST_TEST_TYPE(T) , T
using PointTypes = DropFirst<void POWERCRUST_PCL_POINT_TYPES(POWERCRUST_TEST_TYPE)>::type;
#undef POWERCRUST_TEST_TYPE

template <class PointT>
class pcl_power_crust_types : public ::testing::Test {
 protected:
  static const std::vector<Point>& samples() {
    static const std::vector<Point> points = sphere_points(1200);
    return points;
  }
};
TYPED_TEST_SUITE(pcl_power_crust_types, PointTypes);

TYPED_TEST(pcl_power_crust_types, PolygonMeshIsAClosedSphereOfPolygons) {
  pcl::PowerCrust<TypeParam> pc;
  pc.setInputCloud(make_cloud_ptr<TypeParam>(this->samples()));
  pcl::PolygonMesh mesh;
  pc.reconstruct(mesh);
  ASSERT_TRUE(pc.getLastError().empty()) << pc.getLastError();
  ASSERT_NE(pc.getResult(), nullptr);
  const Crust& crust = pc.getResult()->crust;

  ASSERT_EQ(mesh.polygons.size(), crust.faces.size());
  const SurfaceTopology t = topology(mesh);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.genus(), 0);
  EXPECT_EQ(t.components, 1u);
  // Power crust faces are the convex polygons of the power diagram.
  EXPECT_GT(polygons_above_triangles(mesh), mesh.polygons.size() / 2);

  // The cloud is the crust's vertices (float), not the input points.
  const std::vector<Point> points = mesh_points(mesh);
  ASSERT_EQ(points.size(), crust.vertices.size());
  for (std::size_t v = 0; v < points.size(); ++v)
    ASSERT_LT((points[v] - crust.vertices[v]).norm(), 1e-6) << "vertex " << v;
}

TYPED_TEST(pcl_power_crust_types, PointsAndPolygonsAreTheSameCrust) {
  pcl::PowerCrust<TypeParam> pc;
  pc.setInputCloud(make_cloud_ptr<TypeParam>(this->samples()));
  pcl::PointCloud<TypeParam> points;
  std::vector<pcl::Vertices> polygons;
  pc.reconstruct(points, polygons);
  ASSERT_NE(pc.getResult(), nullptr) << pc.getLastError();
  const Crust& crust = pc.getResult()->crust;

  ASSERT_EQ(points.size(), crust.vertices.size());
  ASSERT_EQ(polygons.size(), crust.faces.size());
  for (std::size_t f = 0; f < polygons.size(); ++f)
    ASSERT_TRUE(std::equal(polygons[f].vertices.begin(), polygons[f].vertices.end(),
                           crust.faces.begin(f), crust.faces.end(f)));
  for (std::size_t v = 0; v < points.size(); ++v)
    ASSERT_LT(std::abs(points[v].x - crust.vertices[v].x()), 1e-6);
}

}  // namespace
}  // namespace powercrust::pcl_test
