// SPDX-License-Identifier: GPL-3.0-or-later
// apps/common/memory_limit: --max-memory sizes and the up-front refusal.
#include <gtest/gtest.h>

#include <string>

#include "memory_limit.h"
#include "powercrust/error.h"

namespace powercrust::app {
namespace {

std::uint64_t size_of(const std::string& text) {
  std::uint64_t bytes = 12345;
  EXPECT_TRUE(parse_size(text, bytes)) << text;
  return bytes;
}

TEST(app_memory_limit, SizesArePowersOf1024) {
  EXPECT_EQ(size_of("0"), 0u);
  EXPECT_EQ(size_of("4096"), 4096u);
  EXPECT_EQ(size_of("1K"), 1024u);
  EXPECT_EQ(size_of("500M"), 500u << 20);
  EXPECT_EQ(size_of("8G"), 8ull << 30);
  EXPECT_EQ(size_of("8gb"), 8ull << 30);
  EXPECT_EQ(size_of("8GiB"), 8ull << 30);
  EXPECT_EQ(size_of("1.5G"), 3ull << 29);
  EXPECT_EQ(size_of("2T"), 2ull << 40);
}

TEST(app_memory_limit, OtherTextIsNotASize) {
  for (const char* text : {"", "G", "lots", "12X", "-1", "1 G", "1KK", "nan", "1e30T"}) {
    std::uint64_t bytes = 0;
    EXPECT_FALSE(parse_size(text, bytes)) << text;
  }
}

TEST(app_memory_limit, RefusesWithTheEstimateInOneLine) {
  MemoryLimit limit;
  limit.given = true;
  limit.bytes = 1024;
  std::string message;
  try {
    check_memory(1000, limit);
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_EQ(message,
            "1000 points need about 2.0 MiB (2.0 KiB per point), more than 1.0 KiB "
            "(--max-memory); --max-memory SIZE sets the limit, 0 for none");
  limit.bytes = 1000 * kPeakBytesPerPoint;  // exactly enough
  EXPECT_NO_THROW(check_memory(1000, limit));
  limit.bytes = 0;  // no limit
  EXPECT_NO_THROW(check_memory(1000000000, limit));
}

TEST(app_memory_limit, DefaultLimitIsTheAvailableMemory) {
  std::string source;
  const std::uint64_t room = available_memory(source);
  EXPECT_GT(room, 0u);
  EXPECT_FALSE(source.empty());
  EXPECT_NO_THROW(check_memory(100, MemoryLimit{}));  // 200 KB fit anywhere a test runs
  // A billion points (2 TB) fit nowhere this test runs.
  EXPECT_THROW(check_memory(1000000000, MemoryLimit{}), Error);
}

}  // namespace
}  // namespace powercrust::app
