// SPDX-License-Identifier: GPL-3.0-or-later
// read_mesh: OpenMesh's readers, properties made persistent again, and
// coordinates far from the origin read again in double.
#include <filesystem>
#include <system_error>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include "double_coordinates_reader.h"
#include "mesh_formats.h"
#include "path_util.h"
#include "openmesh_instances.h"
#include "openmesh_messages.h"
#include "powercrust/error.h"
#include "powercrust/mesh/mesh_io.h"

namespace powercrust::mesh {
namespace {

using internal::MeshFormat;

[[noreturn]] void cannot_read(const std::string& path, const std::string& reason) {
  throw Error("cannot read " + path + ": " + reason);
}

void check_readable(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) cannot_read(path, "No such file or directory");
  if (std::filesystem::is_directory(status)) cannot_read(path, "is a directory");
}

// Readers create the properties they find, not always persistent; a mesh
// read and written again should keep them, so ours are made persistent.
void persist_known_properties(PolyMesh& m) {
  for (const char* name : {property::thickness, property::lfs, property::radius, property::pole}) {
    if (auto* p = m._get_vprop(name)) p->set_persistent(true);
  }
  for (const char* name : {property::inner_pole, property::outer_pole, property::inner_radius,
                           property::outer_radius, property::inner_center, property::outer_center}) {
    if (auto* p = m._get_fprop(name)) p->set_persistent(true);
  }
  if (auto* p = m._get_mprop(property::lone_edges)) p->set_persistent(true);
}

}  // namespace

PolyMesh read_mesh(const std::string& path) {
  const MeshFormat format = internal::mesh_format(path);
  if (format == MeshFormat::Unknown) {
    cannot_read(path, std::string("unknown mesh file extension ") + internal::supported_mesh_extensions());
  }
  check_readable(path);
  PolyMesh mesh;
  OpenMesh::IO::Options options;
  if (format == MeshFormat::Ply) options += OpenMesh::IO::Options::Custom;
  {
    internal::OpenMeshMessages messages;
    if (!OpenMesh::IO::read_mesh(mesh, path, options)) {
      cannot_read(path, messages.reason("OpenMesh's reader refused it (not a valid " +
                                        internal::lower_extension(path) + " file?)"));
    }
  }
  internal::reread_double_coordinates(mesh, format, path);
  persist_known_properties(mesh);
  mesh.update_normals();
  return mesh;
}

}  // namespace powercrust::mesh
