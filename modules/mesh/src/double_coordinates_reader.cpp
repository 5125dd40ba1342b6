// SPDX-License-Identifier: GPL-3.0-or-later
#include "double_coordinates_reader.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "float_precision.h"
#include "ply_header.h"
#include "ply_values.h"

namespace powercrust::mesh::internal {
namespace {

// The first three numbers of a line, or false.
bool three_numbers(const char* s, OpenMesh::Vec3d& x) {
  for (int k = 0; k < 3; ++k) {
    char* end = nullptr;
    x[k] = std::strtod(s, &end);
    if (end == s) return false;
    s = end;
  }
  return true;
}

std::vector<OpenMesh::Vec3d> obj_vertices(std::istream& in) {
  std::vector<OpenMesh::Vec3d> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    OpenMesh::Vec3d x;
    if (!three_numbers(line.c_str() + 1, x)) return {};
    out.push_back(x);
  }
  return out;
}

// Plain "OFF" only (no colour or normal variants): the counts, then one
// vertex per line; '#' starts a comment.
std::vector<OpenMesh::Vec3d> off_vertices(std::istream& in) {
  std::string line;
  const auto next = [&] {
    while (std::getline(in, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos && line[line.find_first_not_of(" \t\r")] != '#')
        return true;
    return false;
  };
  if (!next() || line.rfind("OFF", 0) != 0 || line.find_first_not_of(" \t\r", 3) != std::string::npos) return {};
  if (!next()) return {};
  std::istringstream counts(line);
  std::size_t n = 0;
  if (!(counts >> n)) return {};
  std::vector<OpenMesh::Vec3d> out;
  for (std::size_t i = 0; i < n; ++i) {
    OpenMesh::Vec3d x;
    if (!next() || !three_numbers(line.c_str(), x)) return {};
    out.push_back(x);
  }
  return out;
}

std::vector<OpenMesh::Vec3d> ply_vertices(std::istream& in, const std::string& path) {
  const PlyHeader header = read_ply_header(in, path);
  const auto values = make_value_reader(in, header, path);
  for (const PlyElement& e : header.elements) {
    const int xyz[3] = {e.find("x"), e.find("y"), e.find("z")};
    const bool vertices = e.name == "vertex" && xyz[0] >= 0 && xyz[1] >= 0 && xyz[2] >= 0;
    std::vector<OpenMesh::Vec3d> out;
    for (std::uint64_t r = 0; r < e.count; ++r) {
      values->begin_record(e, r);
      OpenMesh::Vec3d x(0, 0, 0);
      for (int p = 0; p < static_cast<int>(e.properties.size()); ++p) {
        const PlyProperty& property = e.properties[p];
        const int k = p == xyz[0] ? 0 : p == xyz[1] ? 1 : p == xyz[2] ? 2 : -1;
        if (vertices && k >= 0 && !property.is_list) x[k] = values->value(property.type);
        else values->skip(property);
      }
      values->end_record();
      if (vertices) out.push_back(x);
    }
    if (vertices) return out;
  }
  return {};
}

}  // namespace

void reread_double_coordinates(PolyMesh& mesh, MeshFormat format, const std::string& path) {
  if (!float_step_too_coarse(mesh)) return;
  std::ifstream in(path, std::ios::binary);
  std::vector<OpenMesh::Vec3d> points;
  if (format == MeshFormat::Ply) points = ply_vertices(in, path);
  else if (format == MeshFormat::Obj) points = obj_vertices(in);
  else if (format == MeshFormat::Off) points = off_vertices(in);
  if (points.empty() || points.size() > mesh.n_vertices()) return;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const OpenMesh::VertexHandle v(static_cast<int>(i));
    // Only where OpenMesh read the same vertex, rounded to float (a text
    // reader's rounding may differ by one step).
    const OpenMesh::Vec3d& read = mesh.point(v);
    for (int k = 0; k < 3; ++k) {
      const float mine = static_cast<float>(points[i][k]), theirs = static_cast<float>(read[k]);
      if (mine != theirs && std::nextafter(mine, theirs) != theirs) return;
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) mesh.set_point(OpenMesh::VertexHandle(static_cast<int>(i)), points[i]);
}

}  // namespace powercrust::mesh::internal
