// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Writes PLY files value by value in any of the three formats, so that the
// tests can produce the same content as ascii, little- and big-endian.
#include <string>

namespace powercrust::mesh::test {

class PlyBuilder {
 public:
  // format: "ascii", "binary_little_endian" or "binary_big_endian".
  explicit PlyBuilder(std::string format) : format_(std::move(format)) {}

  // A header line after "format ..." (element, property, comment, obj_info).
  PlyBuilder& header(const std::string& line);
  // One value of a PLY scalar type ("uchar", "float", "double", ...).
  PlyBuilder& value(const std::string& type, double v);
  // Ends a record (a newline in ascii, nothing in binary).
  PlyBuilder& end_record();

  std::string bytes() const;

 private:
  bool ascii() const { return format_ == "ascii"; }
  std::string format_;
  std::string header_;
  std::string body_;
  bool record_open_ = false;
};

}  // namespace powercrust::mesh::test
