// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: the PLY point reader (ascii, binary little and big
// endian, range_grid) on arbitrary bytes, with and without skip_nonfinite.
// It calls the reader read_point_file uses for .ply, on an in-memory stream
// of the input's size, so no file is written.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "ply_reader.h"
#include "powercrust/error.h"
#include "reader_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (const bool skip : {false, true}) {
    std::istringstream in(bytes, std::ios::in | std::ios::binary);
    powercrust::mesh::ReadOptions options;
    options.skip_nonfinite = skip;
    try {
      powercrust::fuzz::check_cloud(
          powercrust::mesh::internal::read_ply(in, size, "fuzz.ply", options));
    } catch (const powercrust::Error& e) {
      powercrust::fuzz::check_message(e.what());
    }
  }
  return 0;
}
