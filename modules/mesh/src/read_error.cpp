// SPDX-License-Identifier: GPL-3.0-or-later
#include "read_error.h"

#include <cerrno>
#include <cstring>

#include "powercrust/error.h"

namespace powercrust::mesh::internal {

void fail(const std::string& path, const std::string& reason) {
  throw Error(path + ": " + reason);
}

void fail_at(const std::string& path, std::size_t line, const std::string& reason) {
  throw Error(path + ":" + std::to_string(line) + ": " + reason);
}

std::string system_reason() {
  const int e = errno;
  return e != 0 ? std::strerror(e) : "unknown error";
}

}  // namespace powercrust::mesh::internal
