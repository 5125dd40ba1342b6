// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Pieces of JSON text: the report page's data block and the apps' --json
// summaries. The block sits inside a <script> element, so '<', '>' and '&'
// are escaped too (valid JSON still): no text can close the element.
#include <string>

namespace powercrust::report {

// A JSON string literal, quotes included.
std::string json_string(const std::string& text);

// A JSON number; NaN and infinities (which JSON lacks) as null.
std::string json_number(double value);

}  // namespace powercrust::report
