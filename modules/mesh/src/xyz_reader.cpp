// SPDX-License-Identifier: GPL-3.0-or-later
#include "xyz_reader.h"

#include <string_view>

#include "number_parse.h"
#include "point_collector.h"
#include "read_error.h"

namespace powercrust::mesh::internal {
namespace {

bool skippable(std::string_view line) {
  const auto first = line.find_first_not_of(" \t\r\f\v");
  return first == std::string_view::npos || line[first] == '#';
}

}  // namespace

PointCloudData read_xyz(std::istream& in, const std::string& path, const ReadOptions& options) {
  PointCloudData out;
  std::string line;
  std::size_t line_number = 0;
  // Decided by the first point line: 3 (points) or 6 (points and normals).
  std::size_t columns = 0;
  while (std::getline(in, line)) {
    ++line_number;
    // Editors on Windows may start a UTF-8 text file with a byte-order mark.
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (skippable(line)) continue;
    double v[6];
    const std::size_t n = leading_numbers(line, v, 6);
    if (columns == 0 && n >= 3) columns = n >= 6 ? 6 : 3;
    const std::size_t needed = columns == 0 ? 3 : columns;
    if (n < needed) {
      fail_at(path, line_number,
              "expected " + std::to_string(needed) + " numbers, got " + std::to_string(n));
    }
    if (add_point(out, options, v, columns == 6 ? v + 3 : nullptr) == Added::NonFinite) {
      fail_at(path, line_number, "non-finite coordinate (NaN or infinity)");
    }
  }
  if (in.bad()) fail(path, "read error: " + system_reason());
  return out;
}

}  // namespace powercrust::mesh::internal
