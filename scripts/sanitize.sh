#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer (POWERCRUST_SANITIZE, gcc,
# -O1) build of a reduced test set into build-asan/: the core and mesh
# GoogleTest suites and the powercrust CLI test. Every report is fatal
# (-fno-sanitize-recover=all, halt_on_error), so a report fails the run.
#   scripts/sanitize.sh          (CI runs it after scripts/test.sh)
# SANITIZE_FILTER: the core_tests --gtest_filter (default: all but seven
# of the eight Shapes/ cases, the Noise/ cases, the two SharpCorners edge cases
# and the noisy-vs-clean simplification, minutes under ASan).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build-asan -DPOWERCRUST_SANITIZE=ON -DPOWERCRUST_BUILD_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=all" >/dev/null
cmake --build build-asan -j"${JOBS:-2}" --target core_tests core_cancel_tests powercrust_mesh_tests powercrust >/dev/null
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Under ASan each shape of Shapes/ takes 30-60 s: the uniform sphere stays.
slow="*nonuniform:*ellipsoid_uniform:*torus_uniform:*bumpy_uniform:Noise/*:SharpCorners.*Edges*:Simplification.NoisyAndClean*"
filter="${SANITIZE_FILTER:--$slow}"
status=0
run() { echo "== $*"; "$@" || { echo "FAILED under ASan/UBSan: $*"; status=1; }; }
run build-asan/bin/powercrust_mesh_tests --gtest_brief=1
run build-asan/bin/core_tests --gtest_brief=1 --gtest_filter="$filter"
run build-asan/bin/core_cancel_tests --gtest_brief=1  # a cancel in every phase leaks nothing
run tests/apps/powercrust_cli.sh build-asan/bin/powercrust
exit "$status"
