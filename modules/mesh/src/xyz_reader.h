// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <istream>
#include <string>

#include "powercrust/mesh/point_io.h"

namespace powercrust::mesh::internal {

// Text points, one per line: x y z [nx ny nz] [more ignored]. path names
// the file in error messages.
PointCloudData read_xyz(std::istream& in, const std::string& path, const ReadOptions& options);

}  // namespace powercrust::mesh::internal
