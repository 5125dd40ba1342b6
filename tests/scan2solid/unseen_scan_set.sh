#!/usr/bin/env bash
# scan2solid on a Stanford-style set it has not seen: 15 range scans of a
# torus at three elevations, with a camera and a mesh line in the .conf to
# ignore and poses in the Stanford convention. The result must be one
# closed, oriented solid of genus 1 whose vertices lie on the torus.
# usage: unseen_scan_set.sh SCAN2SOLID_BINARY VIRTUAL_SCANS_BINARY
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
scans=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
mkdir set && "$scans" set || { echo "FAIL: could not write the scan set"; exit 1; }
"$bin" set/torus.conf -o torus.off --mat torus_mat.ply --json torus.json 2>log.txt ||
  { cat log.txt; echo "FAIL: scan2solid exited $?"; exit 1; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# shellcheck source=solid_checks.sh
source "$here/solid_checks.sh"
[ "$(grep -c '"name":' torus.json)" -eq 15 ] || fail "not all 15 scans in the summary"
grep -q "ignored 'mesh' line" log.txt || fail "the mesh line was not noted"
expect_solid torus.json 1
read -r largest mean < <("$scans" --check torus.off)
echo "vertex distance to the torus: largest $largest m, mean $mean m (diagonal 0.245 m)"
# 1% and 0.1% of the diagonal.
awk -v d="$largest" 'BEGIN { exit !(d < 0.00245) }' || fail "a vertex is more than 1% of the diagonal off"
awk -v d="$mean" 'BEGIN { exit !(d < 0.000245) }' || fail "mean distance above 0.1% of the diagonal"
[ "$failures" -eq 0 ] && echo "unseen set: closed, oriented, genus 1, on the torus"
exit "$failures"
