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
# Where the solid's one handle is: the bridge in the tube (on the core
# circle, a ball of the tube's radius), the tunnel through the hole (on the
# y axis, a ball as wide as the hole at that height), each seen by scans
# from several sides.
python3 - torus.json <<'PY' || fail "the handle sites are not the torus's tube and hole"
import json, math, sys
sites = json.load(open(sys.argv[1]))["handles"]
kinds = sorted(s["kind"] for s in sites)
assert kinds == ["bridge", "tunnel"] and all(s["loops"] == 1 for s in sites), sites
for s in sites:
    x, y, z = s["center"]
    if s["kind"] == "bridge":
        assert math.hypot(math.hypot(x, z) - 0.06, y) < 0.004, s
        assert abs(s["radius"] - 0.025) < 0.004, s
    else:
        assert math.hypot(x, z) < 0.004 and abs(y) < 0.03, s
        assert abs(s["radius"] - (math.hypot(0.06, y) - 0.025)) < 0.004, s
    assert len(s["scans"]) >= 3, s
    print(s["kind"], "at", [round(c, 4) for c in s["center"]], "radius", round(s["radius"], 4),
          "seen by", len(s["scans"]), "scans")
PY
[ "$failures" -eq 0 ] && echo "unseen set: closed, oriented, genus 1, on the torus, handle in the tube"
exit "$failures"
