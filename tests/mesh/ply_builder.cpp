// SPDX-License-Identifier: GPL-3.0-or-later
#include "ply_builder.h"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace powercrust::mesh::test {
namespace {

template <class T>
std::string raw(double v) {
  const T t = static_cast<T>(v);
  std::string bytes(sizeof t, '\0');
  std::memcpy(bytes.data(), &t, sizeof t);
  return bytes;  // host order
}

std::string raw_bytes(const std::string& type, double v) {
  if (type == "char" || type == "int8") return raw<std::int8_t>(v);
  if (type == "uchar" || type == "uint8") return raw<std::uint8_t>(v);
  if (type == "short" || type == "int16") return raw<std::int16_t>(v);
  if (type == "ushort" || type == "uint16") return raw<std::uint16_t>(v);
  if (type == "int" || type == "int32") return raw<std::int32_t>(v);
  if (type == "uint" || type == "uint32") return raw<std::uint32_t>(v);
  if (type == "float" || type == "float32") return raw<float>(v);
  if (type == "double" || type == "float64") return raw<double>(v);
  throw std::invalid_argument("PlyBuilder: unknown type " + type);
}

bool host_little_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

}  // namespace

PlyBuilder& PlyBuilder::header(const std::string& line) {
  header_ += line + "\n";
  return *this;
}

PlyBuilder& PlyBuilder::value(const std::string& type, double v) {
  if (ascii()) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    body_ += (record_open_ ? " " : "") + s.str();
    record_open_ = true;
    return *this;
  }
  std::string bytes = raw_bytes(type, v);
  const bool big = format_ == "binary_big_endian";
  if (big == host_little_endian()) bytes.assign(bytes.rbegin(), bytes.rend());
  body_ += bytes;
  return *this;
}

PlyBuilder& PlyBuilder::end_record() {
  if (ascii()) body_ += "\n";
  record_open_ = false;
  return *this;
}

std::string PlyBuilder::bytes() const {
  return "ply\nformat " + format_ + " 1.0\n" + header_ + "end_header\n" + body_;
}

}  // namespace powercrust::mesh::test
