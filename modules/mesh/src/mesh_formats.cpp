// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_formats.h"

#include "path_util.h"

namespace powercrust::mesh::internal {

MeshFormat mesh_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".om") return MeshFormat::Om;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".stl") return MeshFormat::Stl;
  return MeshFormat::Unknown;
}

const char* supported_mesh_extensions() { return "(supported: .om .ply .off .obj .stl)"; }

bool stores_float_coordinates(MeshFormat format) {
  return format != MeshFormat::Om && format != MeshFormat::Unknown;
}

}  // namespace powercrust::mesh::internal
