// SPDX-License-Identifier: GPL-3.0-or-later
// examples/pcl_chain run as a process on clouds written here: a sphere with
// noise and far outliers, as PCD, as PLY, as a Stanford range scan (which
// PCL 1.13 reads as an organized cloud with NaN pixels), and as PLY with
// double coordinates, which PCL cannot give as PointXYZ (the fallback).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <ostream>
#include <random>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "pcl_test_clouds.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/point_io.h"
#include "powercrust/mesh/property_names.h"
#include "powercrust/mesh/surface_report.h"
#include "process_support.h"

namespace powercrust::pcl_test {
namespace {

const std::string kChain = PCL_CHAIN_EXECUTABLE;

// 2500 points on the unit sphere, jittered by 0.1% of the radius, then 40
// isolated points 1.4 to 2.5 from the centre, which only the statistical
// outlier removal keeps out of the crust.
const std::vector<Point>& noisy_sphere() {
  static const std::vector<Point> points = [] {
    std::vector<Point> out = sphere_points(2500, 5);
    std::mt19937 rng(17);
    std::normal_distribution<double> jitter(0, 0.001);
    for (Point& p : out) p += Point(jitter(rng), jitter(rng), jitter(rng));
    std::uniform_real_distribution<double> radius(1.4, 2.5);
    for (const Point& d : sphere_points(40, 23)) out.push_back(d * radius(rng));
    return out;
  }();
  return points;
}

// A Stanford range scan's layout: obj_info num_cols/num_rows and a
// range_grid element, one list per pixel naming the vertex it saw.
void write_range_grid_ply(const std::vector<Point>& points, const std::string& path) {
  const std::size_t cols = 64, rows = (points.size() + cols - 1) / cols + 1;
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nobj_info num_cols " << cols << "\nobj_info num_rows " << rows
      << "\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement range_grid "
      << cols * rows << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Point& p : points) out << float(p.x()) << ' ' << float(p.y()) << ' ' << float(p.z()) << '\n';
  for (std::size_t i = 0; i < cols * rows; ++i)
    out << (i < points.size() ? "1 " + std::to_string(i) : std::string("0")) << '\n';
}

struct InputCase {
  const char* name;
  const char* file;
  const char* reader;  // the reader pcl_chain must report
};

// Names the case in test listings (ctest shows the parameter).
void PrintTo(const InputCase& c, std::ostream* os) { *os << c.name; }

class pcl_chain : public ::testing::TestWithParam<InputCase> {
 protected:
  std::string write_input() const {
    const std::string path = dir_.path(GetParam().file);
    const auto cloud = make_cloud<pcl::PointXYZ>(noisy_sphere());
    const std::string name = GetParam().name;
    if (name == "Pcd") pcl::io::savePCDFileBinary(path, cloud);
    if (name == "PclPly") pcl::io::savePLYFileBinary(path, cloud);
    if (name == "RangeGridPly") write_range_grid_ply(noisy_sphere(), path);
    if (name == "DoublePly") mesh::write_point_file(noisy_sphere(), path);
    return path;
  }

  ScratchDir dir_;
};

void expect_closed_sphere(const mesh::PolyMesh& m, const std::string& what) {
  const SurfaceTopology t = mesh::check_mesh(m);
  EXPECT_TRUE(t.closed_oriented_manifold()) << what;
  EXPECT_EQ(t.components, 1u) << what;
  EXPECT_EQ(t.genus(), 0) << what;
  double extent = 0;
  for (const auto v : m.vertices()) extent = std::max(extent, m.point(v).norm());
  EXPECT_LT(extent, 1.1) << what << ": an outlier reached the crust";
}

TEST_P(pcl_chain, WritesAClosedSolidWithoutTheOutliers) {
  const std::string input = write_input(), stem = dir_.path("solid");
  const CommandResult r = run_command(kChain, {input, "-o", stem});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(GetParam().reader), std::string::npos) << r.output;

  const mesh::PolyMesh om = mesh::read_mesh(stem + ".om");
  const mesh::PolyMesh ply = mesh::read_mesh(stem + ".ply");
  expect_closed_sphere(om, ".om");
  expect_closed_sphere(ply, ".ply");
  EXPECT_EQ(om.n_faces(), ply.n_faces());
  OpenMesh::FPropHandleT<int> inner;
  EXPECT_TRUE(om.get_property_handle(inner, mesh::property::inner_pole));
}

INSTANTIATE_TEST_SUITE_P(
    Inputs, pcl_chain,
    ::testing::Values(InputCase{"Pcd", "cloud.pcd", "pcl::io::loadPCDFile"},
                      InputCase{"PclPly", "cloud.ply", "pcl::io::loadPLYFile"},
                      InputCase{"RangeGridPly", "scan.ply", "pcl::io::loadPLYFile"},
                      InputCase{"DoublePly", "double.ply", "powercrust::mesh::read_point_file"}),
    [](const ::testing::TestParamInfo<InputCase>& info) { return std::string(info.param.name); });

TEST(pcl_chain_errors, OneLineAndExitStatusOne) {
  const ScratchDir dir;
  const std::vector<std::vector<std::string>> cases = {
      {},
      {dir.path("missing.pcd"), "-o", dir.path("out")},
      {dir.path("missing.ply"), "-o", dir.path("out")},
      {dir.path("x.pcd"), "-o", dir.path("no/such/folder/out")},
  };
  for (const auto& args : cases) {
    const CommandResult r = run_command(kChain, args);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_EQ(r.output.rfind("pcl_chain: ", 0), 0u) << r.output;
  }
}

TEST(pcl_chain_errors, TooFewPointsIsReportedByPowerCrust) {
  const ScratchDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud = make_cloud<pcl::PointXYZ>(
      {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 0), Point(2, 0, 0)});
  pcl::io::savePCDFileASCII(dir.path("flat.pcd"), cloud);
  const CommandResult r = run_command(kChain, {dir.path("flat.pcd"), "-o", dir.path("out"),
                                               "--mean-k", "2", "--quiet"});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("[pcl::PowerCrust::reconstruct]"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(dir.path("out.om")));
}

}  // namespace
}  // namespace powercrust::pcl_test
