// SPDX-License-Identifier: GPL-3.0-or-later
// The decimate_crust program as a process: files in and out, and its errors
// (one line on stderr, exit status 1).
#include <gtest/gtest.h>

#include "powercrust/mesh/mesh_io.h"
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/mesh/surface_report.h"
#include "powercrust/reconstruct.h"
#include "process_support.h"
#include "shapes.h"

namespace powercrust::pcl_test {
namespace {

const std::string kDecimate = DECIMATE_CRUST_EXECUTABLE;

class decimate_crust_cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const mesh::PolyMesh crust = mesh::crust_mesh(reconstruct(test::sphere().sample(2000, test::Density::Uniform, 3)));
    for (const auto f : crust.faces()) triangles_ += crust.valence(f) - 2;
    mesh::write_mesh(crust, dir_.path("crust.om"));
  }
  ScratchDir dir_;
  std::size_t triangles_ = 0;
};

TEST_F(decimate_crust_cli, WritesTheDecimatedMesh) {
  const CommandResult r =
      run_command(kDecimate, {dir_.path("crust.om"), "-o", dir_.path("small.ply"), "--ratio", "0.5"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("closed oriented manifold"), std::string::npos) << r.output;
  const mesh::PolyMesh small = mesh::read_mesh(dir_.path("small.ply"));
  EXPECT_TRUE(mesh::check_mesh(small).closed_oriented_manifold());
  EXPECT_LE(small.n_faces(), (triangles_ + 1) / 2);
  EXPECT_GE(small.n_faces() + 2, triangles_ / 2);
}

TEST_F(decimate_crust_cli, QuietPrintsNothingAndTheDefaultRatioIsAQuarter) {
  const CommandResult r =
      run_command(kDecimate, {dir_.path("crust.om"), "-o", dir_.path("small.om"), "--quiet"});
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "");
  const mesh::PolyMesh small = mesh::read_mesh(dir_.path("small.om"));
  EXPECT_LE(small.n_faces(), (triangles_ + 3) / 4);
  EXPECT_GE(small.n_faces() + 3, triangles_ / 4);
}

TEST_F(decimate_crust_cli, ErrorsAreOneLineAndExitStatusOne) {
  mesh::PolyMesh no_faces;
  no_faces.add_vertex(mesh::PolyMesh::Point(0, 0, 0));
  mesh::write_mesh(no_faces, dir_.path("empty.off"));
  const std::string in = dir_.path("crust.om"), out = dir_.path("out.om");
  const std::vector<std::vector<std::string>> cases = {
      {},
      {in},
      {dir_.path("missing.om"), "-o", out},
      {in, "-o", dir_.path("out.xyz")},
      {in, "-o", dir_.path("no/folder/out.om")},
      {in, "-o", out, "--ratio", "0"},
      {in, "-o", out, "--ratio", "1.5"},
      {in, "-o", out, "--ratio", "many"},
      {dir_.path("empty.off"), "-o", out},
  };
  for (const auto& args : cases) {
    const CommandResult r = run_command(kDecimate, args);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_EQ(r.output.rfind("decimate_crust: ", 0), 0u) << r.output;
  }
  EXPECT_FALSE(file_exists(out));
}

}  // namespace
}  // namespace powercrust::pcl_test
