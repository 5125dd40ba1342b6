// SPDX-License-Identifier: GPL-3.0-or-later
#include "ply_values.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

#include "number_parse.h"
#include "read_error.h"

namespace powercrust::mesh::internal {
namespace {

bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

template <class T>
double load(const unsigned char* bytes) {
  T v;
  std::memcpy(&v, bytes, sizeof v);
  return static_cast<double>(v);
}

double decode(PlyType type, const unsigned char* b) {
  switch (type) {
    case PlyType::Int8: return load<std::int8_t>(b);
    case PlyType::UInt8: return load<std::uint8_t>(b);
    case PlyType::Int16: return load<std::int16_t>(b);
    case PlyType::UInt16: return load<std::uint16_t>(b);
    case PlyType::Int32: return load<std::int32_t>(b);
    case PlyType::UInt32: return load<std::uint32_t>(b);
    case PlyType::Float32: return load<float>(b);
    case PlyType::Float64: return load<double>(b);
  }
  return 0;
}

std::string record_name(const PlyElement* e, std::uint64_t index) {
  if (!e) return "after the last element";
  return e->name + " " + std::to_string(index + 1) + " of " + std::to_string(e->count);
}

class BinaryReader final : public PlyValueReader {
 public:
  BinaryReader(std::istream& in, bool big_endian, const std::string& path)
      : in_(in), swap_(big_endian == host_is_little_endian()), path_(path) {}

  void begin_record(const PlyElement& e, std::uint64_t index) override {
    element_ = &e;
    index_ = index;
  }

  double value(PlyType type) override {
    const std::size_t n = byte_size(type);
    unsigned char b[8];
    if (!in_.read(reinterpret_cast<char*>(b), static_cast<std::streamsize>(n))) {
      fail_here("unexpected end of file (truncated, or wrong counts in the header)");
    }
    if (swap_) std::reverse(b, b + n);
    return decode(type, b);
  }

  std::uint64_t list_length(PlyType type) override {
    const double n = value(type);
    if (n < 0) fail_here("negative list length");
    return static_cast<std::uint64_t>(n);
  }

  void end_record() override {}

  void finish() override {
    element_ = nullptr;
    // A trailing newline is common and harmless; real data is not.
    char c;
    while (in_.get(c)) {
      if (c != '\n' && c != '\r' && c != ' ' && c != '\t') {
        fail_here("data after the last element (wrong counts in the header?)");
      }
    }
  }

  [[noreturn]] void fail_here(const std::string& reason) const override {
    fail(path_, record_name(element_, index_) + ": " + reason);
  }

 private:
  std::istream& in_;
  bool swap_;
  const std::string& path_;
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

class AsciiReader final : public PlyValueReader {
 public:
  AsciiReader(std::istream& in, std::size_t header_lines, const std::string& path)
      : in_(in), line_number_(header_lines), path_(path) {}

  void begin_record(const PlyElement& e, std::uint64_t index) override {
    element_ = &e;
    index_ = index;
    if (!next_data_line()) {
      fail_at(path_, line_number_ + 1,
              "unexpected end of file: expected " + record_name(element_, index_) +
                  " (truncated, or wrong counts in the header)");
    }
    next_ = 0;
  }

  double value(PlyType) override {
    if (next_ == tokens_.size()) mismatch();
    double v = 0;
    if (!parse_double(tokens_[next_], v)) {
      fail_here("'" + std::string(tokens_[next_]) + "' is not a number");
    }
    ++next_;
    return v;
  }

  std::uint64_t list_length(PlyType type) override {
    const double n = value(type);
    if (!(n >= 0) || n != std::floor(n) || n > 4294967295.0) fail_here("bad list length");
    return static_cast<std::uint64_t>(n);
  }

  void end_record() override {
    if (next_ != tokens_.size()) mismatch();
  }

  void finish() override {
    element_ = nullptr;
    if (next_data_line()) fail_here("data after the last element (wrong counts in the header?)");
  }

  [[noreturn]] void fail_here(const std::string& reason) const override {
    fail_at(path_, line_number_, reason + " (" + record_name(element_, index_) + ")");
  }

 private:
  // Reads lines up to the next one with values; false at end of file.
  bool next_data_line() {
    while (std::getline(in_, line_)) {
      ++line_number_;
      split_tokens(line_, tokens_);
      if (!tokens_.empty()) return true;
    }
    if (in_.bad()) fail(path_, "read error: " + system_reason());
    tokens_.clear();
    return false;
  }

  // A record with too few or too many values. For records without lists
  // the expected number is known and said.
  [[noreturn]] void mismatch() const {
    const std::string got = std::to_string(tokens_.size());
    if (!element_->has_lists()) {
      fail_here("expected " + std::to_string(element_->properties.size()) + " numbers, got " + got);
    }
    fail_here(next_ == tokens_.size() ? "too few numbers (" + got + ")"
                                      : "too many numbers (" + got + ")");
  }

  std::istream& in_;
  std::size_t line_number_;
  const std::string& path_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  std::size_t next_ = 0;
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
};

}  // namespace

void PlyValueReader::skip(const PlyProperty& p) {
  if (!p.is_list) {
    value(p.type);
    return;
  }
  const std::uint64_t n = list_length(p.count_type);
  for (std::uint64_t i = 0; i < n; ++i) value(p.type);
}

std::unique_ptr<PlyValueReader> make_value_reader(std::istream& in, const PlyHeader& header,
                                                  const std::string& path) {
  if (header.format == PlyFormat::Ascii) {
    return std::make_unique<AsciiReader>(in, header.lines, path);
  }
  return std::make_unique<BinaryReader>(in, header.format == PlyFormat::BinaryBigEndian, path);
}

}  // namespace powercrust::mesh::internal
