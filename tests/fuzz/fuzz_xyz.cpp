// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: the text point reader (.xyz/.txt/.pts) on arbitrary
// bytes, with and without skip_nonfinite, from an in-memory stream.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "powercrust/error.h"
#include "reader_checks.h"
#include "xyz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (const bool skip : {false, true}) {
    std::istringstream in(bytes, std::ios::in | std::ios::binary);
    powercrust::mesh::ReadOptions options;
    options.skip_nonfinite = skip;
    try {
      powercrust::fuzz::check_cloud(powercrust::mesh::internal::read_xyz(in, "fuzz.xyz", options));
    } catch (const powercrust::Error& e) {
      powercrust::fuzz::check_message(e.what());
    }
  }
  return 0;
}
