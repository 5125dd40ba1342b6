// SPDX-License-Identifier: GPL-3.0-or-later
// The scan module's readers (.pcd ascii/binary, .xyz) on written files,
// including malformed ones; the .conf writer read back; the pose tree.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "powercrust/error.h"
#include "powercrust/scan/conf_file.h"
#include "powercrust/scan/pose_difference.h"
#include "powercrust/scan/pose_graph.h"
#include "powercrust/scan/scan.h"

namespace powercrust::scan {
namespace {

namespace fs = std::filesystem;

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("scan_readers_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
  fs::path dir_;
};

std::string pcd_header(const std::string& data, int points, const std::string& fields = "x y z") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
         std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(points) + "\nDATA " + data + "\n";
}

std::string message_of(const std::string& path) {
  try {
    read_scan_points(path);
  } catch (const powercrust::Error& e) {
    return e.what();
  }
  return "";
}

TEST_F(Files, AsciiPcd) {
  const auto path = write("a.pcd", pcd_header("ascii", 3) + "1 2 3\n4 5 6\nnan nan nan\n");
  const auto points = read_scan_points(path);
  ASSERT_EQ(points.size(), 2u);  // the NaN point is an empty cell, dropped
  EXPECT_DOUBLE_EQ(points[1].y(), 5.0);
}

TEST_F(Files, BinaryPcd) {
  const float xyz[6] = {0.5f, -1.25f, 2.0f, 3.0f, 4.0f, -5.5f};
  const auto path =
      write("b.pcd", pcd_header("binary", 2) + std::string(reinterpret_cast<const char*>(xyz), sizeof xyz));
  const auto points = read_scan_points(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].y(), -1.25);
  EXPECT_DOUBLE_EQ(points[1].z(), -5.5);
}

TEST_F(Files, MalformedPcdIsAnErrorNamingTheFile) {
  const auto garbage = write("g.pcd", "this is not a point cloud\n\x01\x02");
  EXPECT_NE(message_of(garbage).find("g.pcd"), std::string::npos);
  const float xyz[2] = {1, 2};  // 2 of the 6 floats the header promises
  const auto truncated =
      write("t.pcd", pcd_header("binary", 2) + std::string(reinterpret_cast<const char*>(xyz), sizeof xyz));
  EXPECT_NE(message_of(truncated).find("t.pcd"), std::string::npos);
  const auto no_xyz = write("n.pcd", pcd_header("ascii", 1, "a b c") + "1 2 3\n");
  EXPECT_NE(message_of(no_xyz).find("n.pcd"), std::string::npos);
  const auto empty = write("e.pcd", pcd_header("ascii", 0));
  EXPECT_NE(message_of(empty).find("e.pcd"), std::string::npos);
  EXPECT_NE(message_of((dir_ / "missing.pcd").string()).find("no such file"), std::string::npos);
}

TEST_F(Files, Xyz) {
  const auto path = write("s.xyz", "# a scan\n1 2 3\n\n4 5 6 0 0 1  # normal ignored\n");
  const auto points = read_scan_points(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[1].x(), 4.0);
}

TEST_F(Files, MalformedXyzNamesTheLine) {
  EXPECT_NE(message_of(write("m.xyz", "1 2 3\n4 five 6\n")).find("m.xyz:2:"), std::string::npos);
  EXPECT_NE(message_of(write("s.xyz", "1 2\n")).find("s.xyz:1:"), std::string::npos);
  EXPECT_NE(message_of(write("n.xyz", "1 nan 3\n")).find("n.xyz:1:"), std::string::npos);
  EXPECT_NE(message_of(write("c.xyz", "# nothing\n")).find("no points"), std::string::npos);
  EXPECT_NE(message_of(write("u.abc", "1 2 3\n")).find("unknown scan format"), std::string::npos);
}

TEST(ConfWriter, ReadsBackToTheSamePoses) {
  std::vector<Pose> poses;
  for (int i = 0; i < 4; ++i) {
    Pose p = Pose::Identity();
    p.rotate(Eigen::AngleAxisd(0.9 * i + 0.1, Eigen::Vector3d(1, -i, 2).normalized()));
    p.pretranslate(Eigen::Vector3d(0.01 * i, -0.002, 0.03));
    poses.push_back(p);
  }
  std::istringstream text(conf_text({"a.ply", "b.ply", "c.ply", "d.ply"}, poses));
  const ConfFile conf = parse_conf(text, "w.conf", "/data");
  ASSERT_EQ(conf.scans.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT(rotation_degrees(conf.scans[i].pose, poses[i]), 1e-5);
    EXPECT_LT((conf.scans[i].pose.translation() - poses[i].translation()).norm(), 1e-8);
  }
  EXPECT_EQ(conf.scans[2].path, "/data/c.ply");
}

TEST(PoseTree, BestOverlapsPlaceTheScans) {
  Pose a = Pose::Identity(), b = Pose::Identity();
  a.pretranslate(Eigen::Vector3d(1, 0, 0));
  b.pretranslate(Eigen::Vector3d(0, 2, 0));
  // 1 -> 0 by a (overlap 0.9); 2 -> 1 by b (0.8); a worse, inconsistent 2 -> 0 (0.2).
  const std::vector<PairEdge> edges = {{1, 0, a, 0.9, 0}, {2, 1, b, 0.8, 0}, {2, 0, Pose::Identity(), 0.2, 0}};
  const PoseTree tree = spanning_pose_tree(4, edges, 0);
  EXPECT_TRUE(tree.placed[0] && tree.placed[1] && tree.placed[2]);
  EXPECT_FALSE(tree.placed[3]);  // no edge reaches it
  EXPECT_EQ(tree.parent[2], 1u);
  EXPECT_TRUE(tree.poses[2].translation().isApprox(Eigen::Vector3d(1, 2, 0)));
}

}  // namespace
}  // namespace powercrust::scan
