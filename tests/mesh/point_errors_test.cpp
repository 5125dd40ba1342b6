// SPDX-License-Identifier: GPL-3.0-or-later
// Malformed point files: each must give a powercrust::Error with a one-line
// message that names the file (and, for text, the line).
#include <gtest/gtest.h>

#include <filesystem>

#include "ply_builder.h"
#include "powercrust/mesh/point_io.h"
#include "test_support.h"

namespace powercrust::mesh::test {
namespace {

// Reads path and returns the error message, checked to be one line that
// names the file.
std::string read_error(const std::string& path, const std::string& name, ReadOptions options = {}) {
  const std::string message = error_message([&] { read_point_file(path, options); });
  EXPECT_NE(message.find(name), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

std::string triangle_ply(const std::string& format, int declared = 3, int written = 3) {
  PlyBuilder b(format);
  b.header("element vertex " + std::to_string(declared));
  b.header("property float x").header("property float y").header("property float z");
  for (int i = 0; i < written; ++i) {
    b.value("float", 1000.25 + i).value("float", 2 * i).value("float", 1).end_record();
  }
  return b.bytes();
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(mesh_point_errors, MissingFile) {
  TempDir tmp;
  const std::string m = read_error(tmp.path("nothere.ply"), "nothere.ply");
  EXPECT_CONTAINS(m, "No such file");
}

TEST(mesh_point_errors, UnknownExtension) {
  TempDir tmp;
  write_bytes(tmp.path("cloud.abc"), "1 2 3\n");
  const std::string m = read_error(tmp.path("cloud.abc"), "cloud.abc");
  EXPECT_CONTAINS(m, ".xyz");
  EXPECT_CONTAINS(m, ".ply");
}

TEST(mesh_point_errors, EmptyFiles) {
  TempDir tmp;
  for (const char* name : {"empty.xyz", "empty.ply", "comments.xyz"}) {
    write_bytes(tmp.path(name), std::string(name) == "comments.xyz" ? "# only\n\n# comments\n" : "");
    read_error(tmp.path(name), name);
  }
  EXPECT_CONTAINS(read_error(tmp.path("comments.xyz"), "comments.xyz"), "no points");
}

TEST(mesh_point_errors, PlyWithZeroVertices) {
  TempDir tmp;
  write_bytes(tmp.path("zero.ply"), triangle_ply("binary_little_endian", 0, 0));
  EXPECT_CONTAINS(read_error(tmp.path("zero.ply"), "zero.ply"), "no points");
}

TEST(mesh_point_errors, XyzTooFewNumbersNamesTheLine) {
  TempDir tmp;
  write_bytes(tmp.path("short.xyz"), "# header\n1 2 3\n4 5\n");
  read_error(tmp.path("short.xyz"), "short.xyz:3: expected 3 numbers, got 2");
}

TEST(mesh_point_errors, XyzNormalsMissingOnALaterLine) {
  TempDir tmp;
  write_bytes(tmp.path("n.xyz"), "1 2 3 0 0 1\n4 5 6\n");
  EXPECT_CONTAINS(read_error(tmp.path("n.xyz"), "n.xyz:2:"), "expected 6 numbers, got 3");
}

TEST(mesh_point_errors, XyzNanLineNamesTheLine) {
  TempDir tmp;
  write_bytes(tmp.path("nan.xyz"), "1 2 3\n\n0 nan 1\n");
  EXPECT_CONTAINS(read_error(tmp.path("nan.xyz"), "nan.xyz:3:"), "non-finite");
}

TEST(mesh_point_errors, XyzAllPointsNonFinite) {
  TempDir tmp;
  write_bytes(tmp.path("allnan.xyz"), "nan 2 3\n1 inf 1\n");
  EXPECT_CONTAINS(read_error(tmp.path("allnan.xyz"), "allnan.xyz", ReadOptions{true}), "no points");
}

TEST(mesh_point_errors, TruncatedBinaryPly) {
  TempDir tmp;
  for (const char* format : {"binary_little_endian", "binary_big_endian"}) {
    std::string bytes = triangle_ply(format);
    bytes.resize(bytes.size() - 5);
    write_bytes(tmp.path("cut.ply"), bytes);
    read_error(tmp.path("cut.ply"), "cut.ply");
    // Cut inside a list, where the header's minimum sizes still fit.
    PlyBuilder b(format);
    b.header("element vertex 1").header("property float x").header("property float y");
    b.header("property float z").header("element face 1");
    b.header("property list uchar int vertex_indices");
    b.value("float", 0).value("float", 0).value("float", 0);
    b.value("uchar", 3).value("int", 0).value("int", 0).value("int", 0);
    bytes = b.bytes();
    bytes.resize(bytes.size() - 4);
    write_bytes(tmp.path("cut.ply"), bytes);
    EXPECT_CONTAINS(read_error(tmp.path("cut.ply"), "cut.ply"), "face 1 of 1: unexpected end of file");
  }
}

TEST(mesh_point_errors, DeclaredVertexCountTooLarge) {
  TempDir tmp;
  write_bytes(tmp.path("more.ply"), triangle_ply("ascii", 5, 4));
  EXPECT_CONTAINS(read_error(tmp.path("more.ply"), "more.ply:12:"), "unexpected end of file");
  write_bytes(tmp.path("moreb.ply"), triangle_ply("binary_little_endian", 4, 3));
  read_error(tmp.path("moreb.ply"), "moreb.ply");
}

TEST(mesh_point_errors, DeclaredVertexCountTooSmall) {
  TempDir tmp;
  write_bytes(tmp.path("less.ply"), triangle_ply("ascii", 2, 3));
  EXPECT_CONTAINS(read_error(tmp.path("less.ply"), "less.ply:10:"), "after the last element");
  write_bytes(tmp.path("lessb.ply"), triangle_ply("binary_big_endian", 2, 3));
  EXPECT_CONTAINS(read_error(tmp.path("lessb.ply"), "lessb.ply"), "after the last element");
}

TEST(mesh_point_errors, HugeDeclaredCountInATinyFile) {
  TempDir tmp;
  for (const char* format : {"ascii", "binary_little_endian"}) {
    write_bytes(tmp.path("huge.ply"), triangle_ply(format, 3, 3).replace(
                                          triangle_ply(format).find("vertex 3"), 8, "vertex 4000000000"));
    EXPECT_CONTAINS(read_error(tmp.path("huge.ply"), "huge.ply:3:"), "4000000000");
  }
  // A later element's count counts too, even with list properties.
  PlyBuilder b("binary_little_endian");
  b.header("element vertex 1").header("property float x").header("property float y");
  b.header("property float z").header("element face 18446744073709551615");
  b.header("property list uchar int vertex_indices");
  b.value("float", 0).value("float", 0).value("float", 0);
  write_bytes(tmp.path("faces.ply"), b.bytes());
  EXPECT_CONTAINS(read_error(tmp.path("faces.ply"), "faces.ply:7:"), "18446744073709551615");
}

TEST(mesh_point_errors, GarbageHeaders) {
  TempDir tmp;
  const std::pair<const char*, const char*> cases[] = {
      {"\x89PNG\r\n\x1a\n garbage", "garbage.ply:1:"},
      {"ply\nformat ascii 1.0\nelemnt vertex 3\nend_header\n", "garbage.ply:3: unknown header keyword"},
      {"ply\nformat ascii 2.0 extra\nend_header\n", "garbage.ply:2:"},
      {"ply\nformat utf8 1.0\nend_header\n", "garbage.ply:2: unknown PLY format"},
      {"ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "garbage.ply:3: bad element count"},
      {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "garbage.ply:3: property before"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n", "garbage.ply:4:"},
      {"ply\nformat ascii 1.0\nelement v 1\nproperty list float int x\nend_header\n", "garbage.ply:4:"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "no end_header"},
      {"ply\nelement vertex 1\nend_header\n", "garbage.ply:3: end_header before any format"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
       "garbage.ply:3: vertex element has no 'z'"},
  };
  for (const auto& [bytes, expected] : cases) {
    write_bytes(tmp.path("garbage.ply"), bytes);
    EXPECT_CONTAINS(read_error(tmp.path("garbage.ply"), "garbage.ply"), expected);
  }
  // A header that never ends and has no line breaks.
  write_bytes(tmp.path("garbage.ply"), "ply\n" + std::string(100000, 'x'));
  read_error(tmp.path("garbage.ply"), "garbage.ply:2:");
}

TEST(mesh_point_errors, AsciiPlyBadValues) {
  TempDir tmp;
  std::string bytes = triangle_ply("ascii");
  write_bytes(tmp.path("v.ply"), bytes.substr(0, bytes.rfind("1002.25 4 1")) + "1002.25 four 1\n");
  EXPECT_CONTAINS(read_error(tmp.path("v.ply"), "v.ply:10:"), "'four' is not a number");
  write_bytes(tmp.path("v.ply"), bytes.substr(0, bytes.rfind("1002.25 4 1")) + "1002.25 4\n");
  EXPECT_CONTAINS(read_error(tmp.path("v.ply"), "v.ply:10:"), "expected 3 numbers, got 2");
  write_bytes(tmp.path("v.ply"), bytes.substr(0, bytes.rfind("1002.25 4 1")) + "1002.25 4 1 5\n");
  EXPECT_CONTAINS(read_error(tmp.path("v.ply"), "v.ply:10:"), "expected 3 numbers, got 4");
  write_bytes(tmp.path("v.ply"), bytes.substr(0, bytes.rfind("1002.25 4 1")) + "1002.25 inf 1\n");
  EXPECT_CONTAINS(read_error(tmp.path("v.ply"), "v.ply:10:"), "non-finite");
}

TEST(mesh_point_errors, RangeGridInconsistent) {
  TempDir tmp;
  PlyBuilder b("ascii");
  b.header("obj_info num_cols 2").header("obj_info num_rows 2");
  b.header("element vertex 1").header("property float x").header("property float y");
  b.header("property float z").header("element range_grid 3");
  b.header("property list uchar int vertex_indices");
  b.value("float", 0).value("float", 0).value("float", 0).end_record();
  for (int i = 0; i < 3; ++i) b.value("uchar", 0).end_record();
  write_bytes(tmp.path("grid.ply"), b.bytes());
  EXPECT_CONTAINS(read_error(tmp.path("grid.ply"), "grid.ply:9:"), "range_grid");

  PlyBuilder c("binary_little_endian");
  c.header("obj_info num_cols 1").header("obj_info num_rows 1");
  c.header("element vertex 1").header("property float x").header("property float y");
  c.header("property float z").header("element range_grid 1");
  c.header("property list uchar int vertex_indices");
  c.value("float", 0).value("float", 0).value("float", 0).value("uchar", 1).value("int", 5);
  write_bytes(tmp.path("grid.ply"), c.bytes());
  EXPECT_CONTAINS(read_error(tmp.path("grid.ply"), "grid.ply"), "is not a vertex");
}

TEST(mesh_point_errors, DirectoryInsteadOfFile) {
  TempDir tmp;
  std::filesystem::create_directory(tmp.path("folder.xyz"));
  read_error(tmp.path("folder.xyz"), "folder.xyz");
}

}  // namespace
}  // namespace powercrust::mesh::test
