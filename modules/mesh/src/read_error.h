// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one-line messages of the point readers: "path: reason" or, where a
// text line is to blame, "path:line: reason".
#include <cstddef>
#include <string>

namespace powercrust::mesh::internal {

[[noreturn]] void fail(const std::string& path, const std::string& reason);
[[noreturn]] void fail_at(const std::string& path, std::size_t line, const std::string& reason);

// The reason the last failed system call gave (strerror(errno)).
std::string system_reason();

}  // namespace powercrust::mesh::internal
