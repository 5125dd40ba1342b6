// SPDX-License-Identifier: GPL-3.0-or-later
#include "memory_limit.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <limits>

#include "powercrust/error.h"

namespace powercrust::app {
namespace {

constexpr std::uint64_t kUnknown = std::numeric_limits<std::uint64_t>::max();

// "MemAvailable:   123456 kB" -> bytes.
std::uint64_t meminfo_available() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  std::uint64_t kib = 0;
  while (in >> key >> kib) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kib * 1024;
  }
  return kUnknown;
}

std::uint64_t cgroup_room() {
  std::uint64_t max = 0, current = 0;
  std::ifstream limit("/sys/fs/cgroup/memory.max"), usage("/sys/fs/cgroup/memory.current");
  if (!(limit >> max) || !(usage >> current)) return kUnknown;  // "max" or no cgroup v2
  return max > current ? max - current : 0;
}

}  // namespace

bool parse_size(const std::string& text, std::uint64_t& bytes) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  double value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin || !(value >= 0)) return false;
  std::string unit(ptr, end);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();
  if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();
  static const char kUnits[] = "BKMGT";
  double scale = 1;
  if (!unit.empty()) {
    if (unit.size() != 1) return false;
    const std::string units(kUnits);
    const auto k = units.find(unit[0]);
    if (k == std::string::npos) return false;
    for (std::size_t i = 0; i < k; ++i) scale *= 1024;
  }
  const double b = value * scale;
  if (!(b < 1.8e19)) return false;
  bytes = static_cast<std::uint64_t>(b);
  return true;
}

std::string format_size(std::uint64_t bytes) {
  static const char* const kNames[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  double v = static_cast<double>(bytes);
  int k = 0;
  while (v >= 1024 && k < 5) v /= 1024, ++k;
  char text[32];
  std::snprintf(text, sizeof text, k == 0 ? "%.0f %s" : "%.1f %s", v, kNames[k]);
  return text;
}

std::uint64_t available_memory(std::string& source) {
  std::uint64_t room = meminfo_available();
  source = "MemAvailable";
  if (room == kUnknown) {
    const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    room = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * page : kUnknown;
    source = "free memory";
  }
  const std::uint64_t cgroup = cgroup_room();
  if (cgroup < room) room = cgroup, source = "the cgroup memory limit";
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY &&
      static_cast<std::uint64_t>(as.rlim_cur) < room) {
    room = as.rlim_cur, source = "the address-space limit (ulimit -v)";
  }
  return room;
}

void check_memory(std::size_t points, const MemoryLimit& limit) {
  if (limit.given && limit.bytes == 0) return;
  std::string source = "--max-memory";
  const std::uint64_t room = limit.given ? limit.bytes : available_memory(source);
  if (room == kUnknown) return;
  const std::uint64_t need = static_cast<std::uint64_t>(points) * kPeakBytesPerPoint;
  if (need <= room) return;
  throw Error(std::to_string(points) + " points need about " + format_size(need) + " (" +
              format_size(kPeakBytesPerPoint) + " per point), more than " + format_size(room) +
              " (" + source + "); --max-memory SIZE sets the limit, 0 for none");
}

}  // namespace powercrust::app
