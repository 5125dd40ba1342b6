// SPDX-License-Identifier: GPL-3.0-or-later
// AtomicFile and the interrupt cleanup: no partial or stray files.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/point_io.h"
#include "test_support.h"

namespace powercrust::mesh::test {
namespace {

TEST(mesh_atomic_file, TempFileSitsNextToTheTargetWithItsExtension) {
  TempDir tmp;
  const std::string target = tmp.path("out.PLY");
  AtomicFile file(target);
  EXPECT_EQ(file.target(), target);
  const std::string& temp = file.temp_path();
  EXPECT_EQ(temp.rfind(tmp.dir() + "/.out.PLY.tmp", 0), 0u) << temp;
  EXPECT_EQ(temp.substr(temp.size() - 4), ".ply") << temp;
  EXPECT_TRUE(std::ifstream(temp).good());
  EXPECT_FALSE(std::ifstream(target).good());
}

TEST(mesh_atomic_file, UncommittedTempIsRemoved) {
  TempDir tmp;
  {
    AtomicFile file(tmp.path("a.xyz"));
    std::ofstream(file.temp_path()) << "partial";
  }
  EXPECT_TRUE(tmp.entries().empty());
}

TEST(mesh_atomic_file, CommitReplacesTheTarget) {
  TempDir tmp;
  write_bytes(tmp.path("a.xyz"), "old\n");
  {
    AtomicFile file(tmp.path("a.xyz"));
    std::ofstream(file.temp_path()) << "new\n";
    file.commit();
  }
  EXPECT_EQ(read_bytes(tmp.path("a.xyz")), "new\n");
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"a.xyz"});
}

TEST(mesh_atomic_file, MissingFolderThrowsAndLeavesNothing) {
  TempDir tmp;
  const std::string target = tmp.path("nope/out.ply");
  std::string m = error_message([&] { AtomicFile file(target); });
  EXPECT_EQ(m.rfind("cannot write " + target + ": ", 0), 0u) << m;
  m = error_message([&] { write_mesh(crust_mesh(sphere_result()), target); });
  EXPECT_NE(m.find("cannot write"), std::string::npos) << m;
  EXPECT_TRUE(tmp.entries().empty());
}

TEST(mesh_atomic_file, SuccessfulWritesLeaveOnlyTheirTargets) {
  TempDir tmp;
  const PolyMesh m = crust_mesh(sphere_result());
  for (const char* name : {"c.om", "c.ply", "c.off", "c.obj", "c.stl"}) write_mesh(m, tmp.path(name));
  write_point_file(sphere_result().samples, tmp.path("p.xyz"));
  write_point_file(sphere_result().samples, tmp.path("p.ply"));
  EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"c.obj", "c.off", "c.om", "c.ply", "c.stl",
                                                      "p.ply", "p.xyz"}));
}

TEST(mesh_atomic_file, FailedRenameRemovesTheTemp) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.path("taken/inside"));  // a non-empty folder cannot be replaced
  AtomicFile file(tmp.path("taken"));
  EXPECT_FALSE(error_message([&] { file.commit(); }).empty());
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"taken"});
}

// A SIGKILLed writer leaves its temp; the next write of the target removes
// it, but not a live process's temp nor another target's.
TEST(mesh_atomic_file, StaleTempsOfDeadProcessesAreRemovedOnTheNextWrite) {
  TempDir tmp;
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  ASSERT_GT(dead, 0);
  waitpid(dead, nullptr, 0);  // reaped: the pid names no process now
  const std::string stale = ".out.ply.tmp" + std::to_string(dead) + "-1.ply";
  const std::string live = ".out.ply.tmp" + std::to_string(getppid()) + "-1.ply";
  const std::string other = ".other.ply.tmp" + std::to_string(dead) + "-1.ply";
  for (const std::string& name : {stale, live, other}) write_bytes(tmp.path(name), "partial");
  {
    AtomicFile file(tmp.path("out.ply"));
    std::ofstream(file.temp_path()) << "new\n";
    file.commit();
  }
  std::vector<std::string> expected = {live, other, "out.ply"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(tmp.entries(), expected);
}

TEST(mesh_atomic_file, InterruptRemovesLiveTempsAndExits130) {
  TempDir tmp;
  const std::string target = tmp.path("big.ply");
  for (const int sig : {SIGINT, SIGTERM}) {
    EXPECT_EXIT(
        {
          install_interrupt_cleanup();
          AtomicFile file(target);
          std::ofstream(file.temp_path()) << "half written";
          std::raise(sig);
        },
        ::testing::ExitedWithCode(130), "");
    EXPECT_TRUE(tmp.entries().empty()) << "signal " << sig;
  }
}

}  // namespace
}  // namespace powercrust::mesh::test
