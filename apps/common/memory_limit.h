// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Refusing an input too large for memory before the reconstruction starts,
// instead of being killed by the system halfway: points x bytes per point
// against the memory available (or --max-memory).
#include <cstddef>
#include <cstdint>
#include <string>

namespace powercrust::app {

// Peak memory of a run per input point, measured with pole thinning on
// (build/bin/powercrust_bench, README "Benchmark": reconstruction plus the
// OpenMesh meshes 1.24-1.6 KB per point on ellipsoids and bumpy spheres of
// 100k-10M points, 2.2-2.6 KB on tori; the powercrust app on 300k points:
// 1.1 KB ellipsoid, 2.35 KB torus). An estimate between the two, not a
// bound: shapes with many tubes need more.
constexpr std::uint64_t kPeakBytesPerPoint = 2048;  // 2 KB

struct MemoryLimit {
  bool given = false;       // --max-memory was given
  std::uint64_t bytes = 0;  // its value; 0 = no limit
};

// "8G", "500M", "1K", "4096" (bytes); K/M/G/T are powers of 1024, an
// optional trailing "B" or "iB" is accepted. Returns false on anything else.
bool parse_size(const std::string& text, std::uint64_t& bytes);

// "1.5 GiB", "512 B": for messages.
std::string format_size(std::uint64_t bytes);

// What this process may still allocate: MemAvailable of /proc/meminfo
// (sysconf's free pages if there is none), lowered by a cgroup v2 limit and
// RLIMIT_AS. `source` names where the value came from, for messages.
std::uint64_t available_memory(std::string& source);

// Throws powercrust::Error, one line with the estimate, if `points` need
// more than the limit (or, without --max-memory, than available_memory()).
void check_memory(std::size_t points, const MemoryLimit& limit);

}  // namespace powercrust::app
