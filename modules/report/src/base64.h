// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace powercrust::report::internal {

// Standard base64 (RFC 4648, with padding) of `size` bytes, appended to out.
void append_base64(const void* data, std::size_t size, std::string& out);

// The bytes of a vector of numbers as they lie in memory (little-endian on
// every platform we build for, as the page's typed arrays expect).
template <typename T>
std::string base64_of(const std::vector<T>& values) {
  std::string out;
  append_base64(values.data(), values.size() * sizeof(T), out);
  return out;
}

}  // namespace powercrust::report::internal
