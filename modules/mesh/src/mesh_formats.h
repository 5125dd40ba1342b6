// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The mesh file formats write_mesh and read_mesh know, by extension.
#include <string>

namespace powercrust::mesh::internal {

enum class MeshFormat { Om, Ply, Off, Obj, Stl, Unknown };

MeshFormat mesh_format(const std::string& path);
// "(supported: .om .ply .off .obj .stl)", for error messages.
const char* supported_mesh_extensions();
// OpenMesh's writers for these formats round coordinates to float.
bool stores_float_coordinates(MeshFormat format);

}  // namespace powercrust::mesh::internal
