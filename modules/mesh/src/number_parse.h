// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Locale-independent number parsing for the text readers.
#include <cstddef>
#include <string_view>
#include <vector>

namespace powercrust::mesh::internal {

// True if the whole token is one number (decimal or exponent notation,
// optional sign, "nan", "inf"); stores it in value. Values beyond double's
// range become +-inf or 0, as strtod would give.
bool parse_double(std::string_view token, double& value);

// Splits a line at spaces, tabs and carriage returns.
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens);

// Counts the numbers at the start of a line, up to the first token that is
// not a number or starts a `#` comment; the first max_values go to values.
std::size_t leading_numbers(std::string_view line, double* values, std::size_t max_values);

}  // namespace powercrust::mesh::internal
