// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What every fuzz harness asserts about a reader, beyond "no crash, no
// sanitizer report": an error is a powercrust::Error with a one-line
// message (any other exception escapes and libFuzzer reports it), and a
// cloud that was read is consistent. A broken property aborts, so libFuzzer
// saves the input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "powercrust/mesh/point_io.h"

namespace powercrust::fuzz {

[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz property broken: %s\n", what);
  std::abort();
}

inline void check_message(const std::string& message) {
  if (message.empty()) broken("empty error message");
  if (message.find('\n') != std::string::npos) broken("error message of more than one line");
}

inline void check_cloud(const mesh::PointCloudData& d) {
  for (const Point& p : d.points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      broken("non-finite point read");
  }
  if (!d.normals.empty() && d.normals.size() != d.points.size()) broken("normal count");
  if (d.grid_width < 0 || d.grid_height < 0) broken("negative grid size");
  if (d.grid.size() != static_cast<std::size_t>(d.grid_width) * static_cast<std::size_t>(d.grid_height))
    broken("grid size is not width x height");
  for (const auto cell : d.grid) {
    if (cell < -1 || (cell >= 0 && static_cast<std::size_t>(cell) >= d.points.size()))
      broken("grid cell names no point");
  }
}

}  // namespace powercrust::fuzz
