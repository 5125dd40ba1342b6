#!/usr/bin/env bash
# The main job as the README runs it: scan2solid with no arguments on the
# shipped bunny scans must give one closed, oriented solid of genus 0 (the
# bunny has no handle) and its medial axis.
# Takes three runs of about 20 s.
# usage: bunny_solid.sh SCAN2SOLID_BINARY
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
"$bin" --quiet --json bunny.json || { echo "FAIL: scan2solid exited $?"; exit 1; }
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# shellcheck source=solid_checks.sh
source "$here/solid_checks.sh"
for f in out/bunny_solid.ply out/bunny_solid.om out/bunny_mat.ply out/bunny_report.html bunny.json; do
  [ -s "$f" ] || fail "missing $f"
done
expect_solid bunny.json 0
# The range grids' normals face the scanner: they agree with the labeling
# and are used.
grep -q '"normals": {"samples": [1-9][0-9]*, .*"used": true, "flipped": false}' bunny.json ||
  fail "the scans' normals were not used: $(grep '"normals"' bunny.json)"
# The report's summary row (tests/report opens such pages in a browser).
grep -q '\["genus","0","genus"\]' out/bunny_report.html || fail "the report does not show genus 0"
# The 8 handles that single balls make where the scans disagree are what
# label settling and --handles remove (either alone does, measured): with
# neither, the same run must have them (without settling, the normals have
# no say either).
"$bin" --quiet --handles=0 --no-settle-labels -o plain.ply --json plain.json || true
grep -q '"genus": 0,' plain.json && fail "genus 0 even without --handles and settling: the test above proves nothing"
grep -o '"genus": [0-9]*' plain.json
# --sharp drops poles after the labeling (1,423 here) and one of them joins
# two sheets; the handles of the new power diagram go too: still genus 0.
"$bin" --quiet --sharp -o sharp.ply --json sharp.json || fail "scan2solid --sharp exited $?"
expect_solid sharp.json 0
[ "$failures" -eq 0 ] && echo "bunny: closed, oriented, genus 0, one piece"
exit "$failures"
