// SPDX-License-Identifier: GPL-3.0-or-later
// pcl::PowerCrust's other outputs: the OpenMesh crust with its documented
// properties, the medial axis, the poles; and its parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <pcl/surface/power_crust.h>

#include "pcl_test_clouds.h"
#include "powercrust/mesh/property_names.h"
#include "powercrust/mesh/surface_report.h"

namespace powercrust::pcl_test {
namespace {

namespace prop = mesh::property;
using PowerCrustXYZ = pcl::PowerCrust<pcl::PointXYZ>;

// One reconstruction of a sampled unit sphere for the whole suite.
class pcl_power_crust_outputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pc_ = new PowerCrustXYZ;
    pc_->setInputCloud(make_cloud_ptr<pcl::PointXYZ>(sphere_points(1500)));
    mesh_ = new mesh::PolyMesh;
    ok_ = pc_->reconstruct(*mesh_);
  }
  static void TearDownTestSuite() {
    delete pc_;
    delete mesh_;
  }
  void SetUp() override { ASSERT_TRUE(ok_) << pc_->getLastError(); }

  static const Result& result() { return *pc_->getResult(); }

  template <class Handle>
  static Handle property(const char* name) {
    Handle h;
    EXPECT_TRUE(mesh_->get_property_handle(h, name)) << name << " missing or of another type";
    if (h.is_valid()) {
      EXPECT_TRUE(mesh_->property(h).persistent()) << name;
    }
    return h;
  }

  static PowerCrustXYZ* pc_;
  static mesh::PolyMesh* mesh_;
  static bool ok_;
};
PowerCrustXYZ* pcl_power_crust_outputs::pc_ = nullptr;
mesh::PolyMesh* pcl_power_crust_outputs::mesh_ = nullptr;
bool pcl_power_crust_outputs::ok_ = false;

TEST_F(pcl_power_crust_outputs, PolyMeshIsTheClosedCrust) {
  EXPECT_EQ(mesh_->n_faces(), result().crust.faces.size());
  EXPECT_EQ(mesh_->n_vertices(), result().crust.vertices.size());
  const SurfaceTopology t = mesh::check_mesh(*mesh_);
  EXPECT_TRUE(t.closed_oriented_manifold());
  EXPECT_EQ(t.genus(), 0);
  EXPECT_TRUE(pc_->getLastError().empty());
}

// poly_mesh.h: face inner_pole, outer_pole, inner/outer radius and centre.
TEST_F(pcl_power_crust_outputs, PolyMeshFacesNameTheirPolarBalls) {
  const auto inner = property<OpenMesh::FPropHandleT<int>>(prop::inner_pole);
  const auto outer = property<OpenMesh::FPropHandleT<int>>(prop::outer_pole);
  const auto inner_r = property<OpenMesh::FPropHandleT<double>>(prop::inner_radius);
  const auto outer_r = property<OpenMesh::FPropHandleT<double>>(prop::outer_radius);
  const auto inner_c = property<OpenMesh::FPropHandleT<OpenMesh::Vec3d>>(prop::inner_center);
  const auto outer_c = property<OpenMesh::FPropHandleT<OpenMesh::Vec3d>>(prop::outer_center);
  ASSERT_FALSE(HasFailure());
  const auto& poles = result().poles;
  for (const auto f : mesh_->faces()) {
    const int i = mesh_->property(inner, f), o = mesh_->property(outer, f);
    ASSERT_TRUE(i >= 0 && std::size_t(i) < poles.size() && o >= 0 && std::size_t(o) < poles.size());
    ASSERT_EQ(poles[i].label, PoleLabel::Inner);
    ASSERT_EQ(poles[o].label, PoleLabel::Outer);
    ASSERT_EQ(mesh_->property(inner_r, f), poles[i].radius);
    ASSERT_EQ(mesh_->property(outer_r, f), poles[o].radius);
    const OpenMesh::Vec3d c = mesh_->property(inner_c, f), d = mesh_->property(outer_c, f);
    ASSERT_EQ(Point(c[0], c[1], c[2]), poles[i].center);
    ASSERT_EQ(Point(d[0], d[1], d[2]), poles[o].center);
  }
}

// Vertex thickness (to the nearest inner pole) and lfs (to any pole): on
// the unit sphere the inner poles sit near the centre, so both are near 1.
TEST_F(pcl_power_crust_outputs, PolyMeshVerticesEstimateThicknessAndFeatureSize) {
  const auto thickness = property<OpenMesh::VPropHandleT<double>>(prop::thickness);
  const auto lfs = property<OpenMesh::VPropHandleT<double>>(prop::lfs);
  ASSERT_FALSE(HasFailure());
  for (const auto v : mesh_->vertices()) {
    const double t = mesh_->property(thickness, v), l = mesh_->property(lfs, v);
    ASSERT_GT(l, 0.5);
    ASSERT_LE(l, t + 1e-12) << "lfs looks at more poles than thickness";
    ASSERT_LT(t, 1.1);
  }
}

TEST_F(pcl_power_crust_outputs, PolesOfASphere) {
  pcl::PointCloud<pcl::PointXYZI> poles;
  std::vector<PoleLabel> labels;
  pc_->getPoles(poles, &labels);
  ASSERT_EQ(poles.size(), result().poles.size());
  ASSERT_EQ(labels.size(), poles.size());
  std::vector<double> inner_offsets;
  for (std::size_t p = 0; p < poles.size(); ++p) {
    const Point c(poles[p].x, poles[p].y, poles[p].z);
    EXPECT_NEAR(poles[p].intensity, result().poles[p].radius, 1e-6 * result().poles[p].radius);
    EXPECT_EQ(labels[p], result().poles[p].label);
    if (labels[p] == PoleLabel::Inner) {
      inner_offsets.push_back(c.norm());
      // A polar ball is empty of samples, so it stays inside the sphere.
      EXPECT_LT(c.norm() + poles[p].intensity, 1.02);
    } else if (labels[p] == PoleLabel::Outer) {
      EXPECT_GT(c.norm(), 1.0);
    }
  }
  ASSERT_FALSE(inner_offsets.empty());
  std::sort(inner_offsets.begin(), inner_offsets.end());
  EXPECT_LT(inner_offsets[inner_offsets.size() / 2], 0.2) << "inner poles gather at the centre";
  EXPECT_LT(inner_offsets.back(), 0.6);
}

TEST_F(pcl_power_crust_outputs, MedialAxisOfASphereIsNearItsCentre) {
  pcl::PolygonMesh axis;
  pc_->getMedialAxis(axis);
  mesh::PolyMesh axis_mesh;
  pc_->getMedialAxis(axis_mesh);
  const auto& shape = result().power_shape;
  ASSERT_EQ(axis.polygons.size(), shape.triangles.size());
  pcl::PointCloud<pcl::PointXYZI> vertices;
  pcl::fromPCLPointCloud2(axis.cloud, vertices);
  ASSERT_EQ(vertices.size(), shape.vertex_pole.size());
  ASSERT_GT(vertices.size(), 0u);
  for (const auto& v : vertices) {
    EXPECT_LT(Point(v.x, v.y, v.z).norm(), 0.6);
    EXPECT_GT(v.intensity, 0.4f) << "radius of the ball at a medial-axis vertex";
  }
  for (const auto& t : axis.polygons) ASSERT_EQ(t.vertices.size(), 3u);

  // The OpenMesh version: the same triangles; vertices beyond the power
  // shape's are copies made where the medial axis is not a manifold.
  EXPECT_EQ(axis_mesh.n_faces(), shape.triangles.size());
  EXPECT_GE(axis_mesh.n_vertices(), shape.vertex_pole.size());
  OpenMesh::VPropHandleT<double> radius;
  ASSERT_TRUE(axis_mesh.get_property_handle(radius, prop::radius));
  for (std::size_t v = 0; v < vertices.size(); ++v)
    ASSERT_NEAR(axis_mesh.property(radius, OpenMesh::VertexHandle(int(v))), vertices[v].intensity,
                1e-6);
}

TEST(pcl_power_crust_outputs_before, NothingBeforeAReconstruction) {
  const PowerCrustXYZ pc;
  EXPECT_EQ(pc.getResult(), nullptr);
  EXPECT_TRUE(pc.getLastError().empty());
  pcl::PolygonMesh axis;
  pc.getMedialAxis(axis);
  EXPECT_TRUE(axis.polygons.empty());
  pcl::PointCloud<pcl::PointXYZI> poles;
  pc.getPoles(poles);
  EXPECT_TRUE(poles.empty());
}

TEST(pcl_power_crust_parameters, SettersAndGettersRoundTrip) {
  PowerCrustXYZ pc;
  EXPECT_NEAR(pc.getDeepIntersectionCosine(), 0.4, 1e-15) << "the paper's default";
  pc.setDeepIntersectionAngle(std::acos(-0.4));
  EXPECT_NEAR(pc.getDeepIntersectionCosine(), 0.4, 1e-12);
  EXPECT_NEAR(pc.getDeepIntersectionAngle(), std::acos(-0.4), 1e-12);
  pc.setDeepIntersectionCosine(0.25);
  EXPECT_NEAR(pc.getDeepIntersectionAngle(), std::acos(-0.25), 1e-12);
  EXPECT_EQ(pc.getOptions().deep_intersection_cos, 0.25);
  pc.setBoxScale(7);
  EXPECT_EQ(pc.getBoxScale(), 7);
  pc.setWeldTolerance(1e-6);
  EXPECT_EQ(pc.getWeldTolerance(), 1e-6);
  pc.setPoleThinning(0);
  EXPECT_EQ(pc.getOptions().pole_thinning, 0.0);
  EXPECT_EQ(pc.getPoleThinning(), 0.0);
  pc.setNumberOfThreads(3);
  EXPECT_EQ(pc.getNumberOfThreads(), 3u);
  EXPECT_EQ(pc.getOptions().threads, 3u);

  pc.setSharpCorners(true);
  pc.setHoleFactor(4);
  pc.setHoleIntersectionCosine(-0.7);
  pc.setOffset(-0.05);
  pc.setSimplification(0.1, 0.02);
  pc.setHandleFactor(2);
  EXPECT_TRUE(pc.getLabelSettling());
  pc.setLabelSettling(false);
  EXPECT_FALSE(pc.getLabelSettling() || pc.getOptions().settle_labels);
  pc.setNoiseHandling(0.3);
  EXPECT_EQ(pc.getNoiseLambda(), 0.3);
  EXPECT_GT(pc.getSmoothingNeighbors(), 0u);
  pc.setOutlierFactor(4);
  pc.setSmoothing(48, 3);
  pc.setNoiseLambda(0.2);
  const Options& set = pc.getOptions();
  EXPECT_EQ(set.outlier_factor, 4.0);
  EXPECT_EQ(pc.getOutlierFactor(), 4.0);
  EXPECT_EQ(set.smoothing_neighbors, 48u);
  EXPECT_EQ(set.smoothing_rounds, 3u);
  EXPECT_EQ(pc.getSmoothingNeighbors() + pc.getSmoothingRounds(), 51u);
  EXPECT_EQ(set.noise_lambda, 0.2);
  EXPECT_TRUE(set.sharp_corners && pc.getSharpCorners());
  EXPECT_EQ(set.hole_factor, 4.0);
  EXPECT_EQ(set.hole_intersection_cos, -0.7);
  EXPECT_EQ(set.offset, -0.05);
  EXPECT_EQ(set.simplify_epsilon, 0.1);
  EXPECT_EQ(set.simplify_delta, 0.02);
  EXPECT_EQ(set.handle_factor, 2.0);
  EXPECT_EQ(pc.getNoiseLambda() + pc.getHoleFactor() + pc.getHoleIntersectionCosine() +
                pc.getOffset() + pc.getSimplificationEpsilon() + pc.getSimplificationDelta() +
                pc.getHandleFactor(),
            0.2 + 4 - 0.7 - 0.05 + 0.1 + 0.02 + 2);

  Options o;
  o.noise_lambda = 0.1;
  o.box_scale = 4;
  pc.setOptions(o);
  EXPECT_EQ(pc.getOptions().noise_lambda, 0.1);
  EXPECT_EQ(pc.getBoxScale(), 4);
}

TEST(pcl_power_crust_parameters, OptionsReachTheAlgorithm) {
  PowerCrustXYZ pc;
  pc.setInputCloud(make_cloud_ptr<pcl::PointXYZ>(sphere_points(300)));
  pc.setBoxScale(0.5);  // out of range: must be > 1
  pcl::PolygonMesh mesh;
  ::testing::internal::CaptureStderr();
  pc.reconstruct(mesh);
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_NE(pc.getLastError().find("box_scale"), std::string::npos) << pc.getLastError();
  EXPECT_NE(printed.find("box_scale"), std::string::npos);

  pc.setBoxScale(5);
  pc.setNumberOfThreads(1);
  pc.reconstruct(mesh);
  EXPECT_FALSE(mesh.polygons.empty());
  EXPECT_TRUE(pc.getLastError().empty());

  // An inward offset reaches the core: the crust shrinks to radius ~0.9.
  pc.setOffset(-0.1);
  pcl::PolygonMesh inner;
  pc.reconstruct(inner);
  ASSERT_FALSE(inner.polygons.empty()) << pc.getLastError();
  const Result& r = *pc.getResult();
  double mean = 0;
  for (const Point& v : r.crust.vertices) mean += v.norm() / double(r.crust.vertices.size());
  EXPECT_NEAR(mean, 0.9, 0.02);

  // Outlier removal reaches the core: a point far outside the sphere goes.
  auto with_outlier = sphere_points(300);
  with_outlier.emplace_back(5.0, 5.0, 5.0);
  pc.setOffset(0);
  pc.setInputCloud(make_cloud_ptr<pcl::PointXYZ>(with_outlier));
  pc.setOutlierFactor(4);
  pc.reconstruct(inner);
  ASSERT_FALSE(inner.polygons.empty()) << pc.getLastError();
  EXPECT_EQ(pc.getResult()->stats.outliers_removed, 1u);
  EXPECT_EQ(pc.getResult()->input_to_sample.back(), kNoSample);

  // Locating handles reaches the core: a torus's bridge and tunnel, only when asked.
  std::vector<Point> torus;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0, 6.283185307179586);
  for (int i = 0; i < 3000; ++i) {
    const double u = angle(rng), v = angle(rng);
    torus.emplace_back((1 + 0.4 * std::cos(v)) * std::cos(u), (1 + 0.4 * std::cos(v)) * std::sin(u),
                       0.4 * std::sin(v));
  }
  pc.setOutlierFactor(0);
  pc.setInputCloud(make_cloud_ptr<pcl::PointXYZ>(torus));
  EXPECT_FALSE(pc.getLocateHandles());
  pc.reconstruct(inner);
  ASSERT_FALSE(inner.polygons.empty()) << pc.getLastError();
  EXPECT_TRUE(pc.getResult()->handles.empty());
  pc.setLocateHandles(true);
  pc.reconstruct(inner);
  ASSERT_FALSE(inner.polygons.empty()) << pc.getLastError();
  ASSERT_EQ(pc.getResult()->handles.size(), 2u);
  EXPECT_NE(pc.getResult()->handles[0].kind, pc.getResult()->handles[1].kind);
}

}  // namespace
}  // namespace powercrust::pcl_test
