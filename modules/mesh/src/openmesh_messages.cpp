// SPDX-License-Identifier: GPL-3.0-or-later
#include "openmesh_messages.h"

#include <iostream>

#include <OpenMesh/Core/System/omstream.hh>

namespace powercrust::mesh::internal {

OpenMeshMessages::OpenMeshMessages() {
  log_was_enabled_ = omlog().is_enabled();
  omlog().disable();
  cerr_was_connected_ = omerr().disconnect(std::cerr);
  omerr().connect(captured_);
}

OpenMeshMessages::~OpenMeshMessages() {
  omerr().flush();
  omerr().disconnect(captured_);
  if (cerr_was_connected_) omerr().connect(std::cerr);
  if (log_was_enabled_) omlog().enable();
}

std::string OpenMeshMessages::reason(const std::string& fallback) {
  omerr().flush();
  std::istringstream lines(captured_.str());
  std::string line, last;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last.empty() ? fallback : last;
}

}  // namespace powercrust::mesh::internal
