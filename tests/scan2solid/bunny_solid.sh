#!/usr/bin/env bash
# The main job as the README runs it: scan2solid with no arguments on the
# shipped bunny scans must give one closed, oriented solid of genus 0 (the
# bunny has no handle) and its medial axis.
# Takes two runs of about 20 s.
# usage: bunny_solid.sh SCAN2SOLID_BINARY
set -uo pipefail
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
"$bin" --quiet --json bunny.json || { echo "FAIL: scan2solid exited $?"; exit 1; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
for f in out/bunny_solid.ply out/bunny_solid.om out/bunny_mat.ply bunny.json; do
  [ -s "$f" ] || fail "missing $f"
done
crust=$(grep -o '"crust": {[^}]*}' bunny.json)
echo "$crust"
grep -q '"closed_2_manifold": true' <<<"$crust" || fail "crust not a closed 2-manifold"
grep -q '"oriented": true' <<<"$crust" || fail "crust not oriented"
grep -q '"genus": 0,' <<<"$crust" || fail "genus is not 0"
grep -q '"components": 1}' <<<"$crust" || fail "not one component"
# The 8 handles that single balls make where the scans disagree are what
# --handles removes: without it the same run must have them.
"$bin" --quiet --handles=0 -o plain.ply --json plain.json || true
grep -q '"genus": 0,' plain.json && fail "genus 0 even without --handles: the test above proves nothing"
grep -o '"genus": [0-9]*' plain.json
[ "$failures" -eq 0 ] && echo "bunny: closed, oriented, genus 0, one piece"
exit "$failures"
