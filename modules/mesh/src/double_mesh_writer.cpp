// SPDX-License-Identifier: GPL-3.0-or-later
#include "double_mesh_writer.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "powercrust/error.h"

namespace powercrust::mesh::internal {
namespace {

// Buffered output: one large write per megabyte.
class Output {
 public:
  explicit Output(const std::string& path) : file_(path, std::ios::binary) {
    if (!file_) throw Error("cannot open " + path + " for writing");
  }
  ~Output() = default;

  void text(std::string_view s) {
    buffer_.append(s);
    if (buffer_.size() > (1u << 20)) flush();
  }
  template <class T>
  void binary(T value) {  // little endian, as the machines this builds on are
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    text(std::string_view(bytes, sizeof(T)));
  }
  void number(double value) {
    char s[32];
    text(std::string_view(s, std::snprintf(s, sizeof s, "%.17g", value)));
  }
  void integer(long long value) {
    char s[24];
    text(std::string_view(s, std::snprintf(s, sizeof s, "%lld", value)));
  }
  void finish(const std::string& path) {
    flush();
    file_.close();
    if (!file_) throw Error("cannot write " + path + ": write failed (disk full?)");
  }

 private:
  void flush() {
    file_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }
  std::ofstream file_;
  std::string buffer_;
};

// A persistent scalar property as PLY stores it: its type's PLY name and
// how to write element i of it.
struct ScalarProperty {
  std::string name;
  const char* ply_type;
  std::function<void(Output&, std::size_t, bool binary)> write;
};

template <class T>
bool add_if(const OpenMesh::BaseProperty* p, const char* ply_type, std::vector<ScalarProperty>& out) {
  const auto* typed = dynamic_cast<const OpenMesh::PropertyT<T>*>(p);
  if (!typed) return false;
  out.push_back({p->name(), ply_type, [typed](Output& o, std::size_t i, bool binary) {
                   const T value = (*typed)[i];
                   if (binary) o.binary(value);
                   else if constexpr (std::is_floating_point_v<T>) o.number(value);
                   else o.integer(static_cast<long long>(value));
                 }});
  return true;
}

// OpenMesh's own properties ("v:points", "f:normals", ...) are not the
// user's; the others go out as the PLY writer writes them: persistent and
// of a scalar type.
template <class Iterator>
std::vector<ScalarProperty> scalar_properties(Iterator first, Iterator last) {
  std::vector<ScalarProperty> out;
  for (auto it = first; it != last; ++it) {
    const OpenMesh::BaseProperty* p = *it;
    if (!p || !p->persistent()) continue;
    const std::string& name = p->name();
    if (name.size() >= 2 && name[1] == ':') continue;
    if (!name.empty() && name[0] == '<') continue;
    add_if<int>(p, "int", out) || add_if<unsigned int>(p, "uint", out) || add_if<float>(p, "float", out) ||
        add_if<double>(p, "double", out) || add_if<short>(p, "short", out) ||
        add_if<unsigned short>(p, "ushort", out) || add_if<signed char>(p, "char", out) ||
        add_if<unsigned char>(p, "uchar", out);
  }
  return out;
}

void write_ply(const PolyMesh& m, Output& o, bool binary, bool properties) {
  std::vector<ScalarProperty> vertex_props, face_props;
  if (properties) {
    vertex_props = scalar_properties(m.vprops_begin(), m.vprops_end());
    face_props = scalar_properties(m.fprops_begin(), m.fprops_end());
  }
  std::size_t widest = 0;
  for (const auto f : m.all_faces()) widest = std::max<std::size_t>(widest, m.valence(f));
  const bool small = widest <= 255;
  o.text(std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") + " 1.0\n");
  o.text("element vertex " + std::to_string(m.n_vertices()) + "\n");
  o.text("property double x\nproperty double y\nproperty double z\n");
  for (const auto& p : vertex_props) o.text(std::string("property ") + p.ply_type + " " + p.name + "\n");
  o.text("element face " + std::to_string(m.n_faces()) + "\n");
  o.text(small ? "property list uchar int vertex_indices\n" : "property list uint int vertex_indices\n");
  for (const auto& p : face_props) o.text(std::string("property ") + p.ply_type + " " + p.name + "\n");
  o.text("end_header\n");
  for (const auto v : m.all_vertices()) {
    const OpenMesh::Vec3d& x = m.point(v);
    for (int k = 0; k < 3; ++k) binary ? o.binary(x[k]) : (o.text(k ? " " : ""), o.number(x[k]));
    for (const auto& p : vertex_props) (binary ? void() : o.text(" ")), p.write(o, v.idx(), binary);
    if (!binary) o.text("\n");
  }
  for (const auto f : m.all_faces()) {
    const auto n = m.valence(f);
    if (binary) small ? o.binary(static_cast<std::uint8_t>(n)) : o.binary(static_cast<std::uint32_t>(n));
    else o.integer(n);
    for (const auto v : m.fv_range(f)) binary ? o.binary(static_cast<std::int32_t>(v.idx())) : (o.text(" "), o.integer(v.idx()));
    for (const auto& p : face_props) (binary ? void() : o.text(" ")), p.write(o, f.idx(), binary);
    if (!binary) o.text("\n");
  }
}

void write_point(Output& o, const OpenMesh::Vec3d& x) {
  for (int k = 0; k < 3; ++k) o.text(k ? " " : ""), o.number(x[k]);
}

void write_obj(const PolyMesh& m, Output& o) {
  o.text("# " + std::to_string(m.n_vertices()) + " vertices, " + std::to_string(m.n_faces()) + " faces\n");
  for (const auto v : m.all_vertices()) o.text("v "), write_point(o, m.point(v)), o.text("\n");
  for (const auto f : m.all_faces()) {
    o.text("f");
    for (const auto v : m.fv_range(f)) o.text(" "), o.integer(v.idx() + 1);
    o.text("\n");
  }
}

void write_off(const PolyMesh& m, Output& o) {
  o.text("OFF\n" + std::to_string(m.n_vertices()) + " " + std::to_string(m.n_faces()) + " 0\n");
  for (const auto v : m.all_vertices()) write_point(o, m.point(v)), o.text("\n");
  for (const auto f : m.all_faces()) {
    o.integer(m.valence(f));
    for (const auto v : m.fv_range(f)) o.text(" "), o.integer(v.idx());
    o.text("\n");
  }
}

}  // namespace

void write_double_mesh(const PolyMesh& mesh, MeshFormat format, const std::string& path, bool binary,
                       bool properties) {
  Output out(path);
  if (format == MeshFormat::Ply) write_ply(mesh, out, binary, properties);
  else if (format == MeshFormat::Obj) write_obj(mesh, out);
  else if (format == MeshFormat::Off) write_off(mesh, out);
  else throw Error("cannot write " + path + ": no double-coordinate writer for this format");
  out.finish(path);
}

}  // namespace powercrust::mesh::internal
