// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading the values of a PLY body one at a time, the same way for ascii
// and binary bodies, with error messages that say where the reader is.
#include <cstdint>
#include <istream>
#include <memory>
#include <string>

#include "ply_header.h"

namespace powercrust::mesh::internal {

class PlyValueReader {
 public:
  virtual ~PlyValueReader() = default;

  // Starts record `index` (0-based) of element e.
  virtual void begin_record(const PlyElement& e, std::uint64_t index) = 0;
  virtual double value(PlyType type) = 0;
  // A list's length: a non-negative integer.
  virtual std::uint64_t list_length(PlyType type) = 0;
  // Checks that the record had no values left over.
  virtual void end_record() = 0;
  // Checks that nothing but whitespace follows the last element.
  virtual void finish() = 0;

  // Throws powercrust::Error naming the current line or record.
  [[noreturn]] virtual void fail_here(const std::string& reason) const = 0;

  // Reads and discards the rest of a property: a scalar or a whole list.
  void skip(const PlyProperty& p);
};

std::unique_ptr<PlyValueReader> make_value_reader(std::istream& in, const PlyHeader& header,
                                                  const std::string& path);

}  // namespace powercrust::mesh::internal
