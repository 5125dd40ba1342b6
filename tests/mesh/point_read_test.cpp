// SPDX-License-Identifier: GPL-3.0-or-later
// Reading well-formed point files: PLY in all three formats with the
// features real scans have, and .xyz text.
#include <gtest/gtest.h>

#include <cmath>

#include "ply_builder.h"
#include "powercrust/mesh/point_io.h"
#include "test_support.h"

namespace powercrust::mesh::test {
namespace {

struct Vertex {
  double x, y, z, nx, ny, nz;
};
// Values every type in the file holds exactly (y and normals are float).
const Vertex kVertices[4] = {{0.1, 1.25, 3, 0, 0, 1},
                             {-2.5, 0.75, -7, 1, 0, 0},
                             {1e-3, -0.5, 0, 0, -1, 0},
                             {12345.678, 2.0, 9, 0.5, 0.5, 0.5}};
// A 3 x 2 range grid; -1 is a pixel that saw nothing.
const int kGrid[6] = {-1, 0, 1, -1, 3, 2};

// A scan-like PLY: mixed coordinate types, unknown vertex properties, a
// face element with lists, the Stanford range grid, and an element using
// every scalar type and a list with a 4-byte length.
std::string scan_ply(const std::string& format, double nan_in_vertex = -1) {
  PlyBuilder b(format);
  b.header("comment made by point_read_test")
      .header("obj_info num_cols 3")
      .header("obj_info num_rows 2")
      .header("element vertex 4")
      .header("property double x")
      .header("property float y")
      .header("property int z")
      .header("property uchar quality")
      .header("property float nx")
      .header("property float ny")
      .header("property float nz")
      .header("property ushort confidence")
      .header("element face 2")
      .header("property list uchar int vertex_indices")
      .header("property int material")
      .header("element range_grid 6")
      .header("property list uchar int vertex_indices")
      .header("element extra 2")
      .header("property char a")
      .header("property uchar b")
      .header("property short c")
      .header("property ushort d")
      .header("property int e")
      .header("property uint f")
      .header("property float g")
      .header("property double h")
      .header("property list uint double items");
  for (int i = 0; i < 4; ++i) {
    const Vertex& v = kVertices[i];
    b.value("double", i == nan_in_vertex ? NAN : v.x).value("float", v.y).value("int", v.z);
    b.value("uchar", 200).value("float", v.nx).value("float", v.ny).value("float", v.nz);
    b.value("ushort", 60000).end_record();
  }
  b.value("uchar", 3).value("int", 0).value("int", 1).value("int", 2).value("int", 7).end_record();
  b.value("uchar", 4).value("int", 0).value("int", 1).value("int", 2).value("int", 3);
  b.value("int", -1).end_record();
  for (int cell : kGrid) {
    if (cell < 0) b.value("uchar", 0).end_record();
    else b.value("uchar", 1).value("int", cell).end_record();
  }
  for (int r = 0; r < 2; ++r) {
    b.value("char", -5).value("uchar", 250).value("short", -30000).value("ushort", 65000);
    b.value("int", -2000000000).value("uint", 4000000000.0).value("float", 1.5).value("double", 2.5);
    b.value("uint", 3).value("double", 1).value("double", 2).value("double", 3).end_record();
  }
  return b.bytes();
}

void expect_scan(const PointCloudData& d) {
  ASSERT_EQ(d.points.size(), 4u);
  ASSERT_EQ(d.normals.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Vertex& v = kVertices[i];
    EXPECT_EQ(d.points[i], Point(v.x, v.y, v.z)) << "vertex " << i;
    EXPECT_EQ(d.normals[i], Point(v.nx, v.ny, v.nz)) << "vertex " << i;
  }
  EXPECT_EQ(d.grid_width, 3);
  EXPECT_EQ(d.grid_height, 2);
  EXPECT_EQ(d.grid, std::vector<std::int32_t>(kGrid, kGrid + 6));
  EXPECT_EQ(d.skipped_nonfinite, 0u);
}

class mesh_point_read_ply : public ::testing::TestWithParam<const char*> {};

TEST_P(mesh_point_read_ply, ReadsVerticesNormalsAndGridSkippingTheRest) {
  TempDir tmp;
  const std::string path = tmp.path("scan.ply");
  write_bytes(path, scan_ply(GetParam()));
  expect_scan(read_point_file(path));
}

TEST_P(mesh_point_read_ply, SkippedNonFiniteVertexLeavesAHoleInTheGrid) {
  TempDir tmp;
  const std::string path = tmp.path("scan.ply");
  write_bytes(path, scan_ply(GetParam(), /*nan_in_vertex=*/1));
  const std::string message = error_message([&] { read_point_file(path); });
  EXPECT_NE(message.find("scan.ply"), std::string::npos) << message;
  EXPECT_NE(message.find("non-finite"), std::string::npos) << message;

  const PointCloudData d = read_point_file(path, ReadOptions{true});
  ASSERT_EQ(d.points.size(), 3u);
  EXPECT_EQ(d.skipped_nonfinite, 1u);
  EXPECT_EQ(d.points[1], Point(kVertices[2].x, kVertices[2].y, kVertices[2].z));
  // File vertices 0 1 2 3 are now points 0 - 1 2: the grid follows.
  EXPECT_EQ(d.grid, (std::vector<std::int32_t>{-1, 0, -1, -1, 2, 1}));
}

INSTANTIATE_TEST_SUITE_P(Formats, mesh_point_read_ply,
                         ::testing::Values("ascii", "binary_little_endian", "binary_big_endian"));

TEST(mesh_point_read, PlyWithoutObjInfoHasNoGrid) {
  std::string bytes = scan_ply("ascii");
  bytes.erase(bytes.find("obj_info num_cols 3\n"), std::string("obj_info num_cols 3\n").size());
  TempDir tmp;
  write_bytes(tmp.path("a.ply"), bytes);
  const PointCloudData d = read_point_file(tmp.path("a.ply"));
  EXPECT_EQ(d.points.size(), 4u);
  EXPECT_TRUE(d.grid.empty());
  EXPECT_EQ(d.grid_width, 0);
}

TEST(mesh_point_read, PlyHeaderWithCrLfAndUpperCaseExtension) {
  PlyBuilder b("binary_little_endian");
  b.header("element vertex 1").header("property float x").header("property float y");
  b.header("property float z").value("float", 1).value("float", 2).value("float", 3);
  std::string bytes = b.bytes();
  for (std::size_t at = bytes.find('\n'); at < bytes.find("end_header"); at = bytes.find('\n', at + 2)) {
    bytes.insert(at, "\r");
  }
  bytes.insert(bytes.find('\n', bytes.find("end_header")), "\r");
  TempDir tmp;
  write_bytes(tmp.path("ONE.PLY"), bytes);
  const PointCloudData d = read_point_file(tmp.path("ONE.PLY"));
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_EQ(d.points[0], Point(1, 2, 3));
}

TEST(mesh_point_read, XyzWithCommentsBlankLinesAndNormals) {
  TempDir tmp;
  const std::string path = tmp.path("cloud.xyz");
  write_bytes(path,
              "# exported by hand\n"
              "\n"
              "1 2 3 0 0 1 255 128 0\n"
              "   -4.5\t5e-1 +6 1 0 0   # trailing comment\n"
              "\r\n"
              "7 8 9 0 1 0\r\n");
  const PointCloudData d = read_point_file(path);
  ASSERT_EQ(d.points.size(), 3u);
  ASSERT_EQ(d.normals.size(), 3u);
  EXPECT_EQ(d.points[1], Point(-4.5, 0.5, 6));
  EXPECT_EQ(d.normals[1], Point(1, 0, 0));
  EXPECT_EQ(d.points[2], Point(7, 8, 9));
  EXPECT_EQ(d.normals[2], Point(0, 1, 0));
  EXPECT_TRUE(d.grid.empty());
}

TEST(mesh_point_read, XyzAfterAByteOrderMark) {
  TempDir tmp;
  write_bytes(tmp.path("bom.xyz"), "\xEF\xBB\xBF" "1 2 3\n");
  const PointCloudData d = read_point_file(tmp.path("bom.xyz"));
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_EQ(d.points[0], Point(1, 2, 3));
}

TEST(mesh_point_read, XyzFourthAndFifthColumnsAreIgnored) {
  TempDir tmp;
  const std::string path = tmp.path("cloud.txt");
  write_bytes(path, "1 2 3 0.5\n4 5 6 0.25 9\n7 8 9\n");
  const PointCloudData d = read_point_file(path);
  ASSERT_EQ(d.points.size(), 3u);
  EXPECT_TRUE(d.normals.empty());
  EXPECT_EQ(d.points[1], Point(4, 5, 6));
}

TEST(mesh_point_read, XyzSkipsNonFiniteWhenAsked) {
  TempDir tmp;
  const std::string path = tmp.path("holes.pts");
  write_bytes(path, "1 2 3\nnan 0 0\n0 inf 0\n4 5 6\n");
  const PointCloudData d = read_point_file(path, ReadOptions{true});
  ASSERT_EQ(d.points.size(), 2u);
  EXPECT_EQ(d.skipped_nonfinite, 2u);
  EXPECT_EQ(d.points[1], Point(4, 5, 6));
}

}  // namespace
}  // namespace powercrust::mesh::test
