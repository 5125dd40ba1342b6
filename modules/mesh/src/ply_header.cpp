// SPDX-License-Identifier: GPL-3.0-or-later
#include "ply_header.h"

#include <charconv>
#include <limits>
#include <string_view>

#include "number_parse.h"
#include "read_error.h"

namespace powercrust::mesh::internal {
namespace {

// A header is small; these limits only stop a garbage file that happens to
// start with "ply" from being read whole as header text.
constexpr std::size_t kMaxHeaderLine = 4096;
constexpr std::size_t kMaxHeaderLines = 100000;

bool read_line(std::istream& in, std::string& line) {
  line.clear();
  char c;
  while (in.get(c)) {
    if (c == '\n') return true;
    if (line.size() == kMaxHeaderLine) return false;
    line.push_back(c);
  }
  return !line.empty();
}

bool parse_type(std::string_view name, PlyType& type) {
  static const std::pair<const char*, PlyType> kNames[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},      {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},    {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},  {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},    {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, t] : kNames) {
    if (name == n) {
      type = t;
      return true;
    }
  }
  return false;
}

bool parse_count(std::string_view text, std::uint64_t& count) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, count);
  return ec == std::errc() && ptr == end;
}

// Parses the line's words into the header; returns false at end_header.
class HeaderParser {
 public:
  HeaderParser(PlyHeader& header, const std::string& path) : h_(header), path_(path) {}

  bool line(std::size_t number, const std::vector<std::string_view>& w) {
    number_ = number;
    if (w.empty() || w[0] == "comment") return true;
    if (w[0] == "end_header") return end();
    if (w[0] == "format") return format(w);
    if (w[0] == "obj_info") return obj_info(w);
    if (w[0] == "element") return element(w);
    if (w[0] == "property") return property(w);
    error("unknown header keyword '" + std::string(w[0]) + "'");
  }

 private:
  [[noreturn]] void error(const std::string& reason) const { fail_at(path_, number_, reason); }

  bool end() {
    if (!have_format_) error("end_header before any format line");
    return false;
  }

  bool format(const std::vector<std::string_view>& w) {
    if (w.size() != 3) error("expected 'format TYPE 1.0'");
    if (w[1] == "ascii") h_.format = PlyFormat::Ascii;
    else if (w[1] == "binary_little_endian") h_.format = PlyFormat::BinaryLittleEndian;
    else if (w[1] == "binary_big_endian") h_.format = PlyFormat::BinaryBigEndian;
    else error("unknown PLY format '" + std::string(w[1]) + "'");
    have_format_ = true;
    return true;
  }

  bool obj_info(const std::vector<std::string_view>& w) {
    if (w.size() >= 2) h_.obj_info.emplace_back(w[1], w.size() >= 3 ? w[2] : std::string_view());
    return true;
  }

  bool element(const std::vector<std::string_view>& w) {
    if (w.size() != 3) error("expected 'element NAME COUNT'");
    PlyElement e;
    e.name = w[1];
    e.line = number_;
    if (!parse_count(w[2], e.count)) error("bad element count '" + std::string(w[2]) + "'");
    h_.elements.push_back(std::move(e));
    return true;
  }

  bool property(const std::vector<std::string_view>& w) {
    if (h_.elements.empty()) error("property before any element");
    PlyProperty p;
    if (w.size() == 5 && w[1] == "list") {
      p.is_list = true;
      if (!parse_type(w[2], p.count_type) || !is_integer(p.count_type)) {
        error("bad list length type '" + std::string(w[2]) + "'");
      }
      if (!parse_type(w[3], p.type)) error("unknown property type '" + std::string(w[3]) + "'");
      p.name = w[4];
    } else if (w.size() == 3) {
      if (!parse_type(w[1], p.type)) error("unknown property type '" + std::string(w[1]) + "'");
      p.name = w[2];
    } else {
      error("expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
    }
    h_.elements.back().properties.push_back(std::move(p));
    return true;
  }

  PlyHeader& h_;
  const std::string& path_;
  std::size_t number_ = 0;
  bool have_format_ = false;
};

// The fewest bytes one record can take: binary, the fixed sizes (an empty
// list has its length only); ascii, one character and one separator per
// value.
std::uint64_t min_record_bytes(const PlyElement& e, PlyFormat format) {
  std::uint64_t bytes = 0;
  for (const PlyProperty& p : e.properties) {
    if (format == PlyFormat::Ascii) bytes += 2;
    else bytes += byte_size(p.is_list ? p.count_type : p.type);
  }
  return bytes;
}

}  // namespace

std::size_t byte_size(PlyType type) {
  switch (type) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

bool is_integer(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

bool PlyElement::has_lists() const {
  for (const PlyProperty& p : properties) {
    if (p.is_list) return true;
  }
  return false;
}

int PlyElement::find(const std::string& property) const {
  for (std::size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].name == property) return static_cast<int>(i);
  }
  return -1;
}

long long PlyHeader::obj_info_integer(const std::string& key) const {
  for (const auto& [k, v] : obj_info) {
    if (k != key) continue;
    long long value = 0;
    const char* end = v.data() + v.size();
    const auto [ptr, ec] = std::from_chars(v.data(), end, value);
    return ec == std::errc() && ptr == end ? value : -1;
  }
  return -1;
}

PlyHeader read_ply_header(std::istream& in, const std::string& path) {
  PlyHeader header;
  HeaderParser parser(header, path);
  std::string text;
  std::vector<std::string_view> words;
  for (std::size_t number = 1;; ++number) {
    if (!read_line(in, text)) {
      if (in.eof()) fail(path, number == 1 ? "empty file" : "PLY header has no end_header");
      fail_at(path, number, "header line too long (not a PLY file?)");
    }
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (number == 1) {
      if (text != "ply") fail_at(path, 1, "not a PLY file (the first line is not 'ply')");
      continue;
    }
    if (number > kMaxHeaderLines) fail_at(path, number, "PLY header too long");
    split_tokens(text, words);
    if (!parser.line(number, words)) {
      header.lines = number;
      return header;
    }
  }
}

void check_body_size(const PlyHeader& header, std::uint64_t body_bytes, const std::string& path) {
  // An ascii file may end without the last value's separator.
  std::uint64_t left = body_bytes + (header.format == PlyFormat::Ascii ? 1 : 0);
  for (const PlyElement& e : header.elements) {
    const std::uint64_t each = min_record_bytes(e, header.format);
    if (each == 0) continue;
    // Division, not multiplication: count * each may overflow.
    if (e.count > left / each) {
      fail_at(path, e.line,
              "element '" + e.name + "' declares " + std::to_string(e.count) +
                  " records, more than the file's " + std::to_string(body_bytes) +
                  " bytes of data can hold");
    }
    left -= e.count * each;
  }
}

}  // namespace powercrust::mesh::internal
