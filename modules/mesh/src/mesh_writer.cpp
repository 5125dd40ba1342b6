// SPDX-License-Identifier: GPL-3.0-or-later
// write_mesh: OpenMesh's writers behind an atomic temporary file; our own
// where coordinates need doubles (double_mesh_writer.h).
#include <OpenMesh/Core/IO/MeshIO.hh>

#include <sys/stat.h>

#include "double_mesh_writer.h"
#include "float_precision.h"
#include "mesh_formats.h"
#include "openmesh_instances.h"
#include "openmesh_messages.h"
#include "path_util.h"
#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"
#include "powercrust/mesh/mesh_io.h"

namespace powercrust::mesh {
namespace {

using internal::MeshFormat;

// Text formats get enough digits for doubles (custom PLY properties); the
// float coordinates then come back exactly too.
constexpr std::streamsize kTextPrecision = 17;

OpenMesh::IO::Options writer_options(MeshFormat format, const WriteOptions& o) {
  OpenMesh::IO::Options opt;
  if (o.binary && (format == MeshFormat::Ply || format == MeshFormat::Stl)) {
    opt += OpenMesh::IO::Options::Binary;
  }
  return opt;
}

// The .om and .ply writers store every persistent property they can (the
// PLY writer ignores Options::Custom, which only its reader uses); without
// properties a copy with all of them transient is written.
void make_transient(PolyMesh& m) {
  const auto clear = [](auto first, auto last) {
    for (auto it = first; it != last; ++it) {
      if (*it) (*it)->set_persistent(false);
    }
  };
  clear(m.vprops_begin(), m.vprops_end());
  clear(m.hprops_begin(), m.hprops_end());
  clear(m.eprops_begin(), m.eprops_end());
  clear(m.fprops_begin(), m.fprops_end());
  clear(m.mprops_begin(), m.mprops_end());
}

// The mesh to hand to OpenMesh: the original, or an adapted copy.
const PolyMesh& prepared(const PolyMesh& mesh, MeshFormat format, const WriteOptions& o,
                         PolyMesh& copy) {
  if (format == MeshFormat::Stl) {
    copy = mesh;
    copy.triangulate();  // STL holds triangles only; the writer skips others
    copy.update_face_normals();
    return copy;
  }
  if ((format == MeshFormat::Om || format == MeshFormat::Ply) && !o.properties) {
    copy = mesh;
    make_transient(copy);
    return copy;
  }
  return mesh;
}

}  // namespace

void check_mesh_output(const std::string& path) {
  if (internal::mesh_format(path) == internal::MeshFormat::Unknown)
    throw Error("cannot write " + path + ": unknown mesh extension " +
                internal::supported_mesh_extensions());
  const std::string folder = internal::folder_of(path);
  struct stat st {};
  if (!folder.empty() && (stat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)))
    throw Error("cannot write " + path + ": no folder " + folder);
}

void write_mesh(const PolyMesh& mesh, const std::string& path, const WriteOptions& options,
                std::string* warning) {
  const MeshFormat format = internal::mesh_format(path);
  if (format == MeshFormat::Unknown) {
    throw Error("cannot write " + path + ": unknown mesh file extension " +
                internal::supported_mesh_extensions());
  }
  if (warning) {
    *warning = internal::stores_float_coordinates(format)
                   ? internal::float_rounding_warning(mesh, path)
                   : std::string();
  }
  PolyMesh copy;
  const PolyMesh& out = prepared(mesh, format, options, copy);
  const bool doubles = internal::needs_double_coordinates(out);
  if (doubles && format == MeshFormat::Stl)
    throw Error("cannot write " + path + ": STL holds float coordinates, which would move this mesh's "
                "vertices (far from the origin for its size) off its shape; write .ply, .obj, .off or .om");
  AtomicFile file(path);
  if (doubles && format != MeshFormat::Om) {
    internal::write_double_mesh(out, format, file.temp_path(), options.binary, options.properties);
  } else {
    internal::OpenMeshMessages messages;
    if (!OpenMesh::IO::write_mesh(out, file.temp_path(), writer_options(format, options),
                                  kTextPrecision)) {
      throw Error("cannot write " + path + ": " + messages.reason("OpenMesh's writer failed"));
    }
  }
  file.commit();
}

}  // namespace powercrust::mesh
