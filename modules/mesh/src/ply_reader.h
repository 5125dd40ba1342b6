// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <istream>
#include <string>

#include "powercrust/mesh/point_io.h"

namespace powercrust::mesh::internal {

// The vertices (and Stanford range grid) of a PLY file of file_size bytes,
// opened in binary mode. path names the file in error messages.
PointCloudData read_ply(std::istream& in, std::uint64_t file_size, const std::string& path,
                        const ReadOptions& options);

}  // namespace powercrust::mesh::internal
