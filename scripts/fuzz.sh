#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (clang, ASan + UBSan) into
# build-fuzz/ and runs each reader's harness for SECONDS (default 600, the
# documented longer run; CI runs 20). New inputs and any crash go to
# build-fuzz/fuzz-out/<reader>/; the seed corpus tests/fuzz/corpus is only
# read. Exits non-zero if any harness crashes or reports.
#   scripts/fuzz.sh [SECONDS] [READER...]      readers: xyz ply conf
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
readers=("$@")
[ ${#readers[@]} -gt 0 ] || readers=(xyz ply conf)
scripts/install-deps.sh --clang
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DPOWERCRUST_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
nice -n 10 cmake --build build-fuzz -j"${JOBS:-2}" >/dev/null
failed=0
for r in "${readers[@]}"; do
  echo "== fuzz_$r: ${seconds} s"
  build-fuzz/bin/fuzz_"$r" -runs=0 tests/fuzz/corpus/"$r" >/dev/null 2>&1 ||
    { echo "fuzz_$r: a seed fails"; failed=1; continue; }
  tests/fuzz/run_fuzzer.sh build-fuzz/bin/fuzz_"$r" tests/fuzz/corpus/"$r" \
    build-fuzz/fuzz-out/"$r" "$seconds" || failed=1
done
exit "$failed"
