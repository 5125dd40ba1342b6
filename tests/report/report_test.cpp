// SPDX-License-Identifier: GPL-3.0-or-later
// The report writer's parts that need no browser: encoding, page-only
// thinning, markers, and the page itself (slots filled, data present).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base64.h"
#include "page_markers.h"
#include "page_mesh.h"
#include "powercrust/reconstruct.h"
#include "powercrust/report/html_report.h"
#include "powercrust/report/json_text.h"
#include "shapes.h"
#include "vertex_clustering.h"

namespace pr = powercrust::report;
namespace pri = powercrust::report::internal;

TEST(ReportBase64, MatchesRfc4648Vectors) {
  const std::string inputs[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
  const std::string expected[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=", "Zm9vYmFy"};
  for (int i = 0; i < 7; ++i) {
    std::string out;
    pri::append_base64(inputs[i].data(), inputs[i].size(), out);
    EXPECT_EQ(out, expected[i]);
  }
}

TEST(ReportJsonText, CannotCloseTheScriptElement) {
  const std::string s = pr::json_string("a\"b</script><x>&\n");
  EXPECT_EQ(s.find('<'), std::string::npos);
  EXPECT_EQ(s, "\"a\\\"b\\u003c/script\\u003e\\u003cx\\u003e\\u0026\\u000a\"");
  EXPECT_EQ(pr::json_number(std::nan("")), "null");
  EXPECT_EQ(pr::json_number(0.25), "0.25");
}

// An n x n grid of unit squares, two triangles each, value = x.
pri::PageMesh grid(int n) {
  pri::PageMesh m;
  m.values.resize(1);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      m.positions.insert(m.positions.end(), {float(x), float(y), 0.f});
      m.values[0].push_back(float(x));
    }
  const auto at = [n](int x, int y) { return std::uint32_t(y * (n + 1) + x); };
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      m.triangles.insert(m.triangles.end(), {at(x, y), at(x + 1, y), at(x + 1, y + 1)});
      m.triangles.insert(m.triangles.end(), {at(x, y), at(x + 1, y + 1), at(x, y + 1)});
      m.edges.insert(m.edges.end(), {at(x, y), at(x + 1, y)});
    }
  return m;
}

TEST(ReportVertexClustering, MeetsTheBudgetWithoutCollapsing) {
  pri::PageMesh m = grid(200);  // 80,000 triangles
  ASSERT_TRUE(pri::cluster_vertices(m, 5000));
  EXPECT_LE(m.triangle_count(), 5000u);
  EXPECT_GT(m.triangle_count(), 2500u);  // within a factor two of the budget
  ASSERT_EQ(m.values[0].size(), m.vertex_count());
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    // A cluster's value is the mean x of its vertices, so its own x.
    EXPECT_NEAR(m.values[0][v], m.positions[3 * v], 1e-3);
  }
  for (std::size_t e = 0; e < m.edges.size(); e += 2) EXPECT_NE(m.edges[e], m.edges[e + 1]);
}

TEST(ReportVertexClustering, LeavesSmallMeshesAlone) {
  pri::PageMesh m = grid(10);
  EXPECT_FALSE(pri::cluster_vertices(m, 200));
  EXPECT_EQ(m.triangle_count(), 200u);
}

TEST(ReportPageMarkers, OneLayerPerRepairKindAtThePoleCentres) {
  powercrust::Result r;
  r.poles.resize(3);
  r.poles[0].center = {1, 2, 3};
  r.poles[1].center = {4, 5, 6};
  r.poles[2].center = {7, 8, 9};
  using K = powercrust::Repair::Kind;
  r.repairs = {{K::TunnelFilled, 0}, {K::BridgeCut, 1}, {K::TunnelFilled, 2}};
  const auto layers = pri::repair_markers(r, 1);
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].id, "tunnel");
  EXPECT_EQ(layers[0].count, 2u);
  EXPECT_EQ(layers[0].positions, (std::vector<float>{1, 2, 3}));  // limit 1 per kind
  EXPECT_EQ(layers[1].id, "bridge");
  EXPECT_EQ(layers[1].positions, (std::vector<float>{4, 5, 6}));
}

TEST(ReportPageMarkers, KeptHandlesAreALayerPerKindAtTheirThinnestBalls) {
  powercrust::Result r;
  using K = powercrust::HandleSite::Kind;
  r.handles.resize(3);
  r.handles[0].kind = K::Bridge;
  r.handles[0].center = {1, 2, 3};
  r.handles[1].kind = K::Bridge;
  r.handles[1].center = {4, 5, 6};
  r.handles[2].kind = K::Tunnel;
  r.handles[2].center = {7, 8, 9};
  const auto layers = pri::handle_markers(r, 1);
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].id, "kept-bridge");
  EXPECT_EQ(layers[0].count, 2u);
  EXPECT_EQ(layers[0].positions, (std::vector<float>{1, 2, 3}));  // limit 1 per kind
  EXPECT_EQ(layers[1].id, "kept-tunnel");
  EXPECT_EQ(layers[1].positions, (std::vector<float>{7, 8, 9}));
  EXPECT_TRUE(pri::handle_markers(powercrust::Result{}, 10).empty());
}

TEST(ReportPageMarkers, HolesAreTheBoundaryEdges) {
  powercrust::mesh::PolyMesh m;
  const auto a = m.add_vertex({0, 0, 0}), b = m.add_vertex({1, 0, 0}), c = m.add_vertex({1, 1, 0}),
             d = m.add_vertex({0, 1, 0});
  m.add_face(a, b, c);
  m.add_face(a, c, d);
  std::size_t edges = 0;
  const auto segments = pri::boundary_segments(m, edges);
  EXPECT_EQ(edges, 4u);  // the square's sides; the diagonal has two faces
  EXPECT_EQ(segments.size(), 4u * 6u);
}

TEST(ReportHtmlPage, TorusPageIsCompleteAndShowsGenusOne) {
  const auto points = powercrust::test::torus().sample(3000, powercrust::test::Density::Uniform, 3);
  const powercrust::Result result = powercrust::reconstruct(points, {}, {});
  const auto folder = std::filesystem::temp_directory_path() / "powercrust_report_test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "torus.html").string();
  pr::write_html_report(result, pr::ReportContent{}, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.find("@PC_"), std::string::npos);     // every slot filled
  EXPECT_NE(page.find("var THREE="), std::string::npos);  // three.js inlined
  EXPECT_NE(page.find("[\"genus\",\"1\",\"genus\"]"), std::string::npos);
  std::size_t scripts = 0;
  for (std::size_t at = page.find("</script>"); at != std::string::npos; at = page.find("</script>", at + 1))
    ++scripts;
  EXPECT_EQ(scripts, 4u);  // the template's four: no data closes one early
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 1);  // no temp left
  std::filesystem::remove_all(folder);
}

