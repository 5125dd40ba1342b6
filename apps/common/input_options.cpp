// SPDX-License-Identifier: GPL-3.0-or-later
#include "input_options.h"

namespace powercrust::app {

void add_input_options(CLI::App& cli, InputOptions& o) {
  cli.add_flag("--skip-nonfinite", o.read.skip_nonfinite,
               "Skip points with NaN/Inf coordinates (counted) instead of failing");
  cli.add_option_function<std::string>(
         "--max-memory",
         [&o](const std::string& text) {
           o.memory.given = parse_size(text, o.memory.bytes);
         },
         "Refuse inputs estimated to need more than SIZE (e.g. 8G, 500M; 0 = no limit; "
         "default: the memory available)")
      ->type_name("SIZE")
      ->check(CLI::Validator(
          [](std::string& text) {
            std::uint64_t bytes;
            return parse_size(text, bytes) ? std::string()
                                           : "'" + text + "' is not a size like 8G, 500M or 0";
          },
          "SIZE"));
}

}  // namespace powercrust::app
