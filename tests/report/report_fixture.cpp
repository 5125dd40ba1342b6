// SPDX-License-Identifier: GPL-3.0-or-later
// report_fixture OUT.html POINTS.xyz REFERENCE.off: reconstructs a
// 6000-sample torus (genus 1) through the library, writes its HTML report
// the way a pcl::PowerCrust user would (write_html_report on the Result),
// with a made-up residual chart and worst-point layer so that every part of
// the page is drawn, and writes the samples and the torus' fine reference
// mesh for the app's own --report --reference run.
#include <cstdio>
#include <fstream>

#include "powercrust/reconstruct.h"
#include "powercrust/report/html_report.h"
#include "shapes.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: report_fixture OUT.html POINTS.xyz REFERENCE.off\n");
    return 1;
  }
  const auto points = powercrust::test::torus().sample(6000, powercrust::test::Density::Uniform, 5);
  const powercrust::Result result = powercrust::reconstruct(points, powercrust::Options{}, {});
  powercrust::report::ReportContent content;
  content.title = "report_fixture: torus, 6000 samples";
  content.scan_residuals = {{"scan_a", 0.4, 0.1}, {"scan_b", 0.3, 0.12}};
  content.residual_unit = "mm";
  for (std::size_t i = 0; i < result.crust.vertices.size(); i += 500)
    content.worst_points.push_back({result.crust.vertices[i], 0.01});
  powercrust::report::write_html_report(result, content, argv[1]);
  std::ofstream xyz(argv[2]);
  for (const auto& p : points) xyz << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  const powercrust::test::TriangleMesh reference = powercrust::test::torus().reference();
  std::ofstream off(argv[3]);
  off << "OFF\n" << reference.vertices.size() << ' ' << reference.triangles.size() << " 0\n";
  for (const auto& v : reference.vertices) off << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : reference.triangles) off << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return xyz && off ? 0 : 1;
}
