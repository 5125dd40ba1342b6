// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The PLY header: format, elements and their properties, obj_info lines.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <utility>
#include <vector>

namespace powercrust::mesh::internal {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat : std::uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };

std::size_t byte_size(PlyType type);
bool is_integer(PlyType type);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // of the value, or of each list item
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;  // of a list's length
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t line = 0;  // header line declaring the element

  bool has_lists() const;
  // The property's position, or -1.
  int find(const std::string& property) const;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::vector<std::pair<std::string, std::string>> obj_info;  // first word, second word
  std::size_t lines = 0;  // header lines, end_header included

  // The integer value of "obj_info KEY VALUE", or -1 if absent or invalid.
  long long obj_info_integer(const std::string& key) const;
};

// Reads the header; the stream is left at the first byte of the body.
// Throws powercrust::Error "path:line: reason" on anything malformed.
PlyHeader read_ply_header(std::istream& in, const std::string& path);

// Throws unless the body (body_bytes long) can hold the declared records at
// their smallest size: counts are checked before anything is allocated.
void check_body_size(const PlyHeader& header, std::uint64_t body_bytes, const std::string& path);

}  // namespace powercrust::mesh::internal
