// SPDX-License-Identifier: GPL-3.0-or-later
#include "openmesh_messages.h"

#include <OpenMesh/Core/System/omstream.hh>

namespace powercrust::mesh::internal {

OpenMeshMessages::OpenMeshMessages() {
  log_was_enabled_ = omlog().is_enabled();
  omlog().disable();
  omerr().flush();
  omerr_buffer_ = omerr().rdbuf(&captured_);
}

OpenMeshMessages::~OpenMeshMessages() {
  omerr().rdbuf(omerr_buffer_);
  if (log_was_enabled_) omlog().enable();
}

std::string OpenMeshMessages::reason(const std::string& fallback) {
  std::istringstream lines(captured_.str());
  std::string line, last;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last.empty() ? fallback : last;
}

}  // namespace powercrust::mesh::internal
