// SPDX-License-Identifier: GPL-3.0-or-later
#include "number_parse.h"

#include <charconv>
#include <cstdlib>
#include <string>

namespace powercrust::mesh::internal {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

bool parse_double(std::string_view token, double& value) {
  if (token.empty()) return false;
  // from_chars is locale-independent but rejects a leading '+'.
  if (token.front() == '+') {
    token.remove_prefix(1);
    if (token.empty() || token.front() == '-' || token.front() == '+') return false;
  }
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ptr != end) return false;
  if (ec == std::errc::result_out_of_range) {
    // Rare (1e400, 1e-400): strtod gives the saturated value.
    value = std::strtod(std::string(token).c_str(), nullptr);
    return true;
  }
  return ec == std::errc();
}

void split_tokens(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

std::size_t leading_numbers(std::string_view line, double* values, std::size_t max_values) {
  std::size_t count = 0, i = 0;
  while (true) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    const std::string_view token = line.substr(start, i - start);
    double v = 0;
    if (token.empty() || token.front() == '#' || !parse_double(token, v)) return count;
    if (count < max_values) values[count] = v;
    ++count;
  }
}

}  // namespace powercrust::mesh::internal
