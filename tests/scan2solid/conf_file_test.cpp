// SPDX-License-Identifier: GPL-3.0-or-later
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "bunny_data.h"
#include "powercrust/scan/conf_file.h"
#include "powercrust/error.h"

namespace powercrust::scan {
namespace {

namespace fs = std::filesystem;

ConfFile parse(const std::string& text) {
  std::istringstream in(text);
  return parse_conf(in, "bun.conf", "scans");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const powercrust::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ConfFile, ReadsBmeshLinesAndSkipsCamera) {
  const ConfFile conf = parse(
      "camera -0.0172 -0.0936 -0.734  -0.0461723 0.970603 -0.235889 0.0124573\n"
      "bmesh a.ply 0 0 0 0 0 0 1\n"
      "\n"
      "bmesh b.ply 0.1 0.2 0.3 0 0.7071068 0 0.7071068\n");
  ASSERT_EQ(conf.scans.size(), 2u);
  EXPECT_TRUE(conf.notes.empty());
  EXPECT_EQ(conf.scans[0].file, "a.ply");
  EXPECT_EQ(conf.scans[0].path, (fs::path("scans") / "a.ply").string());
  EXPECT_EQ(conf.scans[0].line, 2);
  EXPECT_EQ(conf.scans[1].line, 4);
  EXPECT_TRUE(conf.scans[0].pose.isApprox(Pose::Identity()));
  // q = 90 degrees about +y, w last. The file's convention rotates by the
  // conjugate: +x goes to +z (R(q) alone would send it to -z), then + t.
  const Point moved = conf.scans[1].pose * Point(1, 0, 0);
  EXPECT_TRUE(moved.isApprox(Point(0.1, 0.2, 1.3), 1e-6)) << moved.transpose();
}

TEST(ConfFile, BrokenLineNamesItsNumber) {
  EXPECT_EQ(error_of("camera 0 0 0 0 0 0 1\nbmesh a.ply 0 0 0 0 0 0 1\nbmesh b.ply 1 2 3\n"),
            "bun.conf:3: bmesh needs a file and 7 numbers");
  EXPECT_EQ(error_of("bmesh a.ply 0 0 x 0 0 0 1\n"),
            "bun.conf:1: bmesh needs a file and 7 numbers");
  EXPECT_EQ(error_of("bmesh a.ply 0 0 0 0 0 0 1 9\n"),
            "bun.conf:1: bmesh needs a file and 7 numbers");
  EXPECT_EQ(error_of("camera 0 0 0 0 0 0 1\n"), "bun.conf: no bmesh lines");
}

// Found by tests/fuzz/fuzz_conf: from_chars accepts "nan"/"inf", and a zero
// quaternion normalised to nothing and gave the identity.
TEST(ConfFile, NonFiniteOrNonUnitPoseIsAnError) {
  EXPECT_EQ(error_of("bmesh a.ply 0 nan 0 0 0 0 1\n"),
            "bun.conf:1: bmesh has a non-finite number");
  EXPECT_EQ(error_of("bmesh a.ply 0 0 0 0.1 inf 0 0.9\n"),
            "bun.conf:1: bmesh has a non-finite number");
  EXPECT_EQ(error_of("bmesh a.ply 0 0 0 0 0 0 0\n"),
            "bun.conf:1: bmesh quaternion has length 0.000000, not 1");
  EXPECT_EQ(error_of("bmesh a.ply 0 0 0 0 0 0 1\nbmesh b.ply 0 0 0 1e200 0 0 1\n"),
            "bun.conf:2: bmesh quaternion has length inf, not 1");
  // Six-digit rounding of a unit quaternion is accepted (as in bun.conf).
  EXPECT_EQ(parse("bmesh a.ply 0 0 0 0.00548449 -0.294635 -0.0038555 0.955586\n").scans.size(), 1u);
}

TEST(ConfFile, OtherLinesBecomeNotes) {
  const ConfFile conf = parse("bmesh a.ply 0 0 0 0 0 0 1\nmesh zipper.ply\n# a comment\n");
  ASSERT_EQ(conf.scans.size(), 1u);
  ASSERT_EQ(conf.notes.size(), 1u);
  EXPECT_EQ(conf.notes[0], "bun.conf:2: ignored 'mesh' line");
}

TEST(ConfFile, MissingScanNamesFileAndLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("scan2solid_conf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "present.ply") << "ply\n";
  std::ofstream(dir / "two.conf")
      << "bmesh present.ply 0 0 0 0 0 0 1\nbmesh absent.ply 0 0 0 0 0 0 1\n";
  std::string message;
  try {
    read_conf_file((dir / "two.conf").string());
  } catch (const powercrust::Error& e) {
    message = e.what();
  }
  fs::remove_all(dir);
  EXPECT_EQ(message.rfind("two.conf:2: scan file 'absent.ply' not found", 0), 0u) << message;
}

TEST(ConfFile, ShippedBunnyConf) {
  const ConfFile conf = read_conf_file(test::bunny_conf_path());
  ASSERT_EQ(conf.scans.size(), 10u);
  EXPECT_TRUE(conf.notes.empty());
  EXPECT_EQ(conf.scans.front().file, "bun000.ply");
  EXPECT_EQ(conf.scans.back().file, "ear_back.ply");
  EXPECT_EQ(conf.scans.back().line, 11);
}

}  // namespace
}  // namespace powercrust::scan
