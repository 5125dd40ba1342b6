// SPDX-License-Identifier: GPL-3.0-or-later
#include "base64.h"

#include <cstdint>

namespace powercrust::report::internal {

void append_base64(const void* data, std::size_t size, std::string& out) {
  static const char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out.reserve(out.size() + (size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (i == size) return;
  const bool two = i + 2 == size;
  const std::uint32_t v = (bytes[i] << 16) | (two ? bytes[i + 1] << 8 : 0);
  out += kDigits[v >> 18];
  out += kDigits[(v >> 12) & 63];
  out += two ? kDigits[(v >> 6) & 63] : '=';
  out += '=';
}

}  // namespace powercrust::report::internal
