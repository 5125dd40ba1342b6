// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small path helpers shared by the readers and writers.
#include <string>

namespace powercrust::mesh::internal {

// The extension of the file name, lower-case, with its dot (".ply"), or ""
// if the name has none.
std::string lower_extension(const std::string& path);

// The folder part of path ("" for a bare file name) and the file name part.
std::string folder_of(const std::string& path);
std::string file_name_of(const std::string& path);

}  // namespace powercrust::mesh::internal
