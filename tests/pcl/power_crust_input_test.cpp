// SPDX-License-Identifier: GPL-3.0-or-later
// What pcl::PowerCrust takes from its input: only the indexed points, only
// the finite ones; and input that bounds no solid gives an empty mesh and a
// PCL_ERROR, never an exception.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>
#include <random>

#include <pcl/surface/power_crust.h>

#include "powercrust/error.h"

#include "pcl_test_clouds.h"

namespace powercrust::pcl_test {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

const std::vector<Point>& sphere() {
  static const std::vector<Point> points = sphere_points(1000);
  return points;
}

// Points scattered 5 to 10 units from the origin: far from the sphere.
std::vector<Point> junk(std::size_t n) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), r(5, 10);
  std::vector<Point> out;
  while (out.size() < n) {
    const Point d(u(rng), u(rng), u(rng));
    if (d.norm() > 0.1) out.push_back(d.normalized() * r(rng));
  }
  return out;
}

// The crust of a cloud as a comparable summary.
// points: the input points taken; samples: those the crust used (without
// the outliers that the default noise handling removes).
struct Outcome {
  std::size_t points = 0, samples = 0, vertices = 0, faces = 0;
  bool operator==(const Outcome& o) const {
    return points == o.points && samples == o.samples && vertices == o.vertices &&
           faces == o.faces;
  }
};

Outcome outcome(const pcl::PowerCrust<pcl::PointXYZ>& pc, const pcl::PolygonMesh& mesh) {
  EXPECT_NE(pc.getResult(), nullptr) << pc.getLastError();
  if (!pc.getResult()) return {};
  EXPECT_TRUE(topology(mesh).closed_oriented_manifold());
  const Result& r = *pc.getResult();
  return {r.stats.input_points, r.samples.size(), r.crust.vertices.size(), r.crust.faces.size()};
}

Outcome reconstruct(Cloud::ConstPtr cloud, pcl::IndicesPtr indices = nullptr) {
  pcl::PowerCrust<pcl::PointXYZ> pc;
  pc.setInputCloud(cloud);
  if (indices) pc.setIndices(indices);
  pcl::PolygonMesh mesh;
  pc.reconstruct(mesh);
  return outcome(pc, mesh);
}

TEST(pcl_power_crust_input, IndicesSelectTheSphereAmongJunk) {
  std::vector<Point> points = sphere();
  const std::vector<Point> far = junk(40);
  points.insert(points.end(), far.begin(), far.end());
  const auto cloud = make_cloud_ptr<pcl::PointXYZ>(points);
  pcl::IndicesPtr indices(new pcl::Indices);
  for (std::size_t i = 0; i < sphere().size(); ++i) indices->push_back(int(i));

  const Outcome alone = reconstruct(make_cloud_ptr<pcl::PointXYZ>(sphere()));
  EXPECT_EQ(alone.samples, sphere().size());
  EXPECT_EQ(reconstruct(cloud, indices), alone);
  const Outcome all = reconstruct(cloud);
  EXPECT_EQ(all.points, points.size()) << "without indices all points count";
  EXPECT_EQ(all.samples, sphere().size()) << "the junk is far from every surface: outliers";
}

TEST(pcl_power_crust_input, NoiseAutoOffTakesTheCloudAsItIs) {
  std::vector<Point> points = sphere();
  const std::vector<Point> far = junk(40);
  points.insert(points.end(), far.begin(), far.end());
  pcl::PowerCrust<pcl::PointXYZ> pc;
  EXPECT_TRUE(pc.getNoiseAuto());
  pc.setNoiseAuto(false);
  pc.setInputCloud(make_cloud_ptr<pcl::PointXYZ>(points));
  pcl::PolygonMesh mesh;
  pc.reconstruct(mesh);
  ASSERT_NE(pc.getResult(), nullptr) << pc.getLastError();
  EXPECT_FALSE(pc.getResult()->noise.measured);
  EXPECT_EQ(pc.getResult()->samples.size(), points.size());
}

TEST(pcl_power_crust_input, IndicesSelectingHalfTheSphere) {
  const auto cloud = make_cloud_ptr<pcl::PointXYZ>(sphere());
  pcl::IndicesPtr indices(new pcl::Indices);
  std::vector<Point> upper;
  for (std::size_t i = 0; i < sphere().size(); ++i) {
    if (sphere()[i].z() <= 0) continue;
    indices->push_back(int(i));
    upper.push_back(sphere()[i]);
  }
  const Outcome half = reconstruct(cloud, indices);
  EXPECT_EQ(half.points, indices->size());
  EXPECT_EQ(half, reconstruct(make_cloud_ptr<pcl::PointXYZ>(upper)));
}

TEST(pcl_power_crust_input, NaNPointsOfANonDenseCloudAreSkipped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Cloud::Ptr cloud(new Cloud(make_cloud<pcl::PointXYZ>(sphere())));
  Cloud::Ptr holey(new Cloud);
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    holey->push_back((*cloud)[i]);
    if (i % 7 == 0) holey->push_back(pcl::PointXYZ(nan, nan, nan));
    if (i % 11 == 0) holey->push_back(pcl::PointXYZ(1, nan, 0));
  }
  holey->is_dense = false;
  EXPECT_EQ(reconstruct(holey), reconstruct(cloud));
}

// A point type with normals hands them to the library, indexed and
// filtered like the points: on the sphere, outward normals are checked and
// used, and setNormalUse(Off) ignores them; PointXYZ has none.
TEST(pcl_power_crust_input, PointNormalCloudsGiveTheirNormals) {
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
  for (const Point& p : sphere()) {
    pcl::PointNormal q;
    q.getVector3fMap() = p.cast<float>();
    q.getNormalVector3fMap() = p.normalized().cast<float>();
    cloud->push_back(q);
  }
  pcl::PowerCrust<pcl::PointNormal> pc;
  EXPECT_EQ(pc.getNormalUse(), Options::NormalUse::Auto);
  pc.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  pc.reconstruct(mesh);
  ASSERT_NE(pc.getResult(), nullptr) << pc.getLastError();
  EXPECT_EQ(pc.getResult()->normals.samples, sphere().size());
  EXPECT_TRUE(pc.getResult()->normals.used);
  EXPECT_TRUE(topology(mesh).closed_oriented_manifold());
  pc.setNormalUse(Options::NormalUse::Off);
  pc.reconstruct(mesh);
  ASSERT_NE(pc.getResult(), nullptr) << pc.getLastError();
  EXPECT_FALSE(pc.getResult()->normals.used);
  pcl::PowerCrust<pcl::PointXYZ> plain;
  plain.setInputCloud(make_cloud_ptr<pcl::PointXYZ>(sphere()));
  plain.reconstruct(mesh);
  ASSERT_NE(plain.getResult(), nullptr) << plain.getLastError();
  EXPECT_EQ(plain.getResult()->normals.samples, 0u);
}

// A progress callback that throws Cancelled stops the run: nothing comes
// out, getLastError() says so, and the next run (no callback) works.
TEST(pcl_power_crust_input, ProgressCallbackCancels) {
  pcl::PowerCrust<pcl::PointXYZ> pc;
  pc.setInputCloud(make_cloud_ptr<pcl::PointXYZ>(sphere()));
  std::vector<Phase> seen;
  pc.setProgressCallback([&](Phase phase, double) {
    seen.push_back(phase);
    if (phase == Phase::PowerDiagram) throw Cancelled();
  });
  pcl::PolygonMesh mesh;
  pc.reconstruct(mesh);
  EXPECT_TRUE(mesh.polygons.empty());
  EXPECT_EQ(pc.getLastError(), "cancelled");
  EXPECT_EQ(seen.back(), Phase::PowerDiagram);
  EXPECT_EQ(pc.getResult(), nullptr);
  pc.setProgressCallback({});
  pc.reconstruct(mesh);
  EXPECT_FALSE(mesh.polygons.empty());
}

// Input that bounds no solid. Every overload must come back with nothing,
// an explanation in getLastError() and on PCL's error stream.
enum class BadInput { NoCloud, Empty, ThreePoints, Coplanar, AllNaN, IndexOutside };

struct BadCase {
  BadInput input;
  const char* name;
};

// Names the case in test listings (ctest shows the parameter).
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

void set_bad_input(pcl::PowerCrust<pcl::PointXYZ>& pc, BadInput input) {
  Cloud::Ptr cloud(new Cloud);
  switch (input) {
    case BadInput::NoCloud:
      pc.setInputCloud(nullptr);
      return;
    case BadInput::Empty:
      break;
    case BadInput::ThreePoints:
      *cloud = make_cloud<pcl::PointXYZ>({Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)});
      break;
    case BadInput::Coplanar:
      for (int i = 0; i < 100; ++i) cloud->push_back(pcl::PointXYZ(i % 10, i / 10, 2));
      break;
    case BadInput::AllNaN: {
      const float nan = std::numeric_limits<float>::quiet_NaN();
      for (int i = 0; i < 10; ++i) cloud->push_back(pcl::PointXYZ(nan, float(i), 0));
      cloud->is_dense = false;
      break;
    }
    case BadInput::IndexOutside: {
      *cloud = make_cloud<pcl::PointXYZ>(sphere());
      pcl::IndicesPtr indices(new pcl::Indices{0, 1, 2, 3, int(cloud->size()) + 5});
      pc.setInputCloud(cloud);
      pc.setIndices(indices);
      return;
    }
  }
  pc.setInputCloud(cloud);
}

class pcl_power_crust_bad_input : public ::testing::TestWithParam<BadCase> {
 protected:
  // good_ succeeds once first, so that a stale result would show.
  void SetUp() override {
    good_.setInputCloud(make_cloud_ptr<pcl::PointXYZ>(sphere_points(200)));
    pcl::PolygonMesh mesh;
    good_.reconstruct(mesh);
    ASSERT_NE(good_.getResult(), nullptr);
    set_bad_input(good_, GetParam().input);
    set_bad_input(pc_, GetParam().input);
  }

  // Runs f, which must not throw, and checks the error was reported.
  template <class F>
  void expect_reported(pcl::PowerCrust<pcl::PointXYZ>& pc, F f) {
    ::testing::internal::CaptureStderr();
    EXPECT_NO_THROW(f());
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(printed.find("[pcl::PowerCrust::reconstruct]"), std::string::npos) << printed;
    EXPECT_FALSE(pc.getLastError().empty());
    EXPECT_NE(printed.find(pc.getLastError()), std::string::npos) << printed;
    EXPECT_EQ(pc.getResult(), nullptr);
  }

  pcl::PowerCrust<pcl::PointXYZ> pc_, good_;
};

TEST_P(pcl_power_crust_bad_input, PolygonMeshIsEmpty) {
  for (auto* pc : {&pc_, &good_}) {
    pcl::PolygonMesh mesh;
    mesh.polygons.resize(3);
    expect_reported(*pc, [&] { pc->reconstruct(mesh); });
    EXPECT_TRUE(mesh.polygons.empty());
    EXPECT_TRUE(mesh.cloud.data.empty());
    EXPECT_TRUE(mesh.cloud.fields.empty());
    EXPECT_EQ(std::size_t(mesh.cloud.width) * mesh.cloud.height, 0u);
    pcl::PolygonMesh axis;
    pc->getMedialAxis(axis);
    EXPECT_TRUE(axis.polygons.empty());
  }
}

TEST_P(pcl_power_crust_bad_input, PointsAndPolygonsAreEmpty) {
  Cloud points;
  points.resize(4);
  std::vector<pcl::Vertices> polygons(2);
  expect_reported(pc_, [&] { pc_.reconstruct(points, polygons); });
  EXPECT_TRUE(points.empty());
  EXPECT_TRUE(polygons.empty());
}

TEST_P(pcl_power_crust_bad_input, PolyMeshIsEmpty) {
  mesh::PolyMesh mesh;
  mesh.add_vertex(mesh::PolyMesh::Point(0, 0, 0));
  bool ok = true;
  expect_reported(good_, [&] { ok = good_.reconstruct(mesh); });
  EXPECT_FALSE(ok);
  EXPECT_EQ(mesh.n_vertices(), 0u);
  EXPECT_EQ(mesh.n_faces(), 0u);
  pcl::PointCloud<pcl::PointXYZI> poles;
  good_.getPoles(poles);
  EXPECT_TRUE(poles.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, pcl_power_crust_bad_input,
    ::testing::Values(BadCase{BadInput::NoCloud, "NoCloud"}, BadCase{BadInput::Empty, "Empty"},
                      BadCase{BadInput::ThreePoints, "ThreePoints"},
                      BadCase{BadInput::Coplanar, "Coplanar"}, BadCase{BadInput::AllNaN, "AllNaN"},
                      BadCase{BadInput::IndexOutside, "IndexOutside"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace powercrust::pcl_test
