// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// OpenMesh reports through its global streams omlog and omerr (by default
// to std::cerr). The library must not print, and a failed read or write
// should say why: while an OpenMeshMessages object lives, omlog is silenced
// and omerr writes into a string. (omerr's own targets are left alone:
// OpenMesh's disconnect leaks the target it removes, so omerr's stream
// buffer is swapped instead.) The streams are process-wide, so calls using
// this from several threads at once would mix their messages.
#include <sstream>
#include <string>

namespace powercrust::mesh::internal {

class OpenMeshMessages {
 public:
  OpenMeshMessages();
  ~OpenMeshMessages();
  OpenMeshMessages(const OpenMeshMessages&) = delete;
  OpenMeshMessages& operator=(const OpenMeshMessages&) = delete;

  // The last error line OpenMesh gave, or fallback if it gave none.
  std::string reason(const std::string& fallback);

 private:
  std::stringbuf captured_;
  std::streambuf* omerr_buffer_ = nullptr;  // restored on destruction
  bool log_was_enabled_ = false;
};

}  // namespace powercrust::mesh::internal
