// SPDX-License-Identifier: GPL-3.0-or-later
// The decimation itself: OpenMesh's DecimaterT, quadric priority, normal
// flips refused.
#include "crust_decimation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include "powercrust/error.h"

namespace powercrust::decimate {
namespace {

using Decimater = OpenMesh::Decimater::DecimaterT<mesh::TriMesh>;
using Quadric = OpenMesh::Decimater::ModQuadricT<mesh::TriMesh>::Handle;
using NormalFlipping = OpenMesh::Decimater::ModNormalFlippingT<mesh::TriMesh>::Handle;

void check_arguments(const mesh::TriMesh& m, double ratio, double max_turn) {
  check_ratio(ratio);
  if (!(max_turn > 0 && max_turn <= 180))
    throw Error("the largest normal turn must be in (0, 180] degrees, got " +
                std::to_string(max_turn));
  if (m.n_faces() == 0) throw Error("the mesh has no faces to decimate");
}

}  // namespace

void check_ratio(double ratio) {
  if (!(ratio > 0 && ratio <= 1))
    throw Error("the ratio must be in (0, 1], got " + std::to_string(ratio));
}

DecimationReport decimate(mesh::TriMesh& m, double ratio, double max_normal_turn_degrees) {
  check_arguments(m, ratio, max_normal_turn_degrees);
  DecimationReport report;
  report.triangles = report.polygons = m.n_faces();
  report.vertices_before = m.n_vertices();
  // Four triangles: the smallest closed surface, a tetrahedron.
  report.target_triangles =
      std::max<std::size_t>(4, std::size_t(std::llround(ratio * double(report.triangles))));

  Decimater decimater(m);
  Quadric quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();  // the face count alone stops it
  NormalFlipping flipping;
  decimater.add(flipping);
  decimater.module(flipping).set_max_normal_deviation(max_normal_turn_degrees);
  if (!decimater.initialize()) throw Error("OpenMesh's decimater could not be set up");
  decimater.decimate_to_faces(0, report.target_triangles);

  m.garbage_collection();
  m.update_normals();
  report.faces = m.n_faces();
  report.vertices = m.n_vertices();
  return report;
}

mesh::PolyMesh decimate_crust(const mesh::PolyMesh& crust, double ratio,
                              DecimationReport* report) {
  check_ratio(ratio);
  mesh::TriMesh triangles = triangulate(crust);
  DecimationReport r = decimate(triangles, ratio);
  r.polygons = crust.n_faces();
  if (report) *report = r;
  return to_poly_mesh(triangles);
}

}  // namespace powercrust::decimate
