#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The HTML report in a real browser: headless Chromium opens it from
# file:// with every network request refused, and
#   1. the page's scripts finish (body[data-ready]) with no console message
#      and no error caught by the page, and the summary shows the genus;
#   2. its 3D canvas is not blank: a sane fraction of non-background pixels;
#   3. toggling layers (#hide=crust&show=axis: the crust off, the medial
#      axis on, the same code path as their checkboxes) changes the picture;
#   4. the powercrust app's --report and --snapshot do the same, and the
#      snapshot shows something in both halves (solid, medial axis);
#      With --reference, the report has the worst-point layer;
#   5. a wrong extension, a missing folder, a missing Chromium or a missing
#      reference is refused before any work, in one line.
#   browser_test.sh REPORT_FIXTURE POWERCRUST WORK_FOLDER
set -euo pipefail
fixture=$1 app=$2 work=$3
stats="$(dirname "$0")/png_stats.py"
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then echo "SKIP: chromium is not installed (scripts/install-deps.sh)"; exit 77; fi
rm -rf "$work" && mkdir -p "$work"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT

fail() { echo "FAIL: $*"; exit 1; }
# browse LOG ARGS... URL: Chromium as write_snapshot runs it, its log in LOG.
browse() {
  local log=$1; shift
  "$chromium" --headless --no-sandbox --disable-gpu --use-gl=angle --use-angle=swiftshader \
    --enable-unsafe-swiftshader --disable-background-networking --disable-component-update \
    --disable-sync --no-first-run --hide-scrollbars --proxy-server=127.0.0.1:9 \
    --user-data-dir="$profile" --window-size=1200,800 --enable-logging=stderr --v=0 "$@" 2>"$log"
}
# Every console message and uncaught exception of the page is logged as
# CONSOLE; the GL driver's performance notes on reading pixels back for
# the screenshot are the browser's, not the page's.
check_console() {
  if grep 'CONSOLE' "$1" | grep -v 'GL Driver Message' | grep -q .; then
    grep 'CONSOLE' "$1" | grep -v 'GL Driver Message' | head -5
    fail "console messages in $1"
  fi
}
check_dom() {  # URL GENUS NAME
  browse "$work/$3.dom.log" --dump-dom "$1" > "$work/$3.dom.html"
  check_console "$work/$3.dom.log"
  grep -q 'data-ready="1"' "$work/$3.dom.html" || fail "$3: the page's scripts did not finish"
  grep -q 'data-errors="0"' "$work/$3.dom.html" || fail "$3: the page caught errors"
  grep -q '<pre id="pc-errors"></pre>' "$work/$3.dom.html" || fail "$3: errors listed"
  local genus
  genus=$(grep -o 'id="pc-genus">[^<]*' "$work/$3.dom.html" | sed 's/.*>//')
  [ "$genus" = "$2" ] || fail "$3: summary shows genus '$genus', expected $2"
  echo "$3: ready, no console message, genus $genus"
}
at_least() { python3 -c "import sys; sys.exit(0 if float('$1') >= float('$2') else 1)"; }

"$fixture" "$work/torus.html" "$work/torus.xyz" "$work/torus_reference.off"
url="file://$work/torus.html"
check_dom "$url" 1 fixture
grep -q '<svg' "$work/fixture.dom.html" || fail "no residual chart"
grep -q 'Worst points to the reference' "$work/fixture.dom.html" || fail "no worst-point layer"

# The canvas is the window left of the 340-pixel panel.
browse "$work/shot.log" --screenshot="$work/torus.png" "$url"
check_console "$work/shot.log"
covered=$(python3 "$stats" coverage "$work/torus.png" 0 0 860 800)
echo "canvas: $covered of the pixels are not background"
at_least "$covered" 0.03 || fail "the canvas is (nearly) blank"
at_least 0.9 "$covered" || fail "the canvas is one colour"

browse "$work/toggled.log" --screenshot="$work/torus_axis.png" "$url#hide=crust&show=axis"
check_console "$work/toggled.log"
changed=$(python3 "$stats" difference "$work/torus.png" "$work/torus_axis.png")
echo "crust off, medial axis on: $changed of the pixels changed"
at_least "$changed" 0.01 || fail "toggling the layers did not change the picture"

"$app" "$work/torus.xyz" -o "$work/torus_solid.ply" --report "$work/app.html" \
  --snapshot "$work/app.png" --reference "$work/torus_reference.off" --quiet
check_dom "file://$work/app.html" 1 app
grep -o 'Worst points to the reference ([^)]*)' "$work/app.dom.html" ||
  fail "--reference: no worst-point layer"
left=$(python3 "$stats" coverage "$work/app.png" 0 50 600 600)
right=$(python3 "$stats" coverage "$work/app.png" 600 50 1200 600)
echo "snapshot: solid half $left, medial axis half $right not background"
at_least "$left" 0.03 || fail "the snapshot's solid half is blank"
# The torus' medial axis is its core circle, a curve one pixel wide.
at_least "$right" 0.002 || fail "the snapshot's medial axis half is blank"
# Refused before any work: exit 1, one line on stderr, no file written.
refuse() {  # NAME ARGS...
  local name=$1 status=0; shift
  "$@" -o "$work/$name.ply" 2>"$work/$name.err" >/dev/null || status=$?
  [ "$status" -eq 1 ] || fail "$name: exit $status, expected 1"
  [ "$(wc -l <"$work/$name.err")" -eq 1 ] || fail "$name: not one line: $(cat "$work/$name.err")"
  [ ! -e "$work/$name.ply" ] || fail "$name: wrote the solid"
  echo "$name: $(cat "$work/$name.err")"
}
refuse wrong_extension "$app" "$work/torus.xyz" --report "$work/report.txt"
refuse no_folder "$app" "$work/torus.xyz" --snapshot "$work/nowhere/s.png"
refuse no_chromium env POWERCRUST_CHROMIUM=/nonexistent/chromium "$app" "$work/torus.xyz" \
  --snapshot "$work/s.png"
refuse no_reference "$app" "$work/torus.xyz" --report "$work/report.html" \
  --reference "$work/missing.off"
[ ! -e "$work/report.html" ] || fail "a refused run wrote the report"
[ ! -e "$work/report.txt" ] && [ ! -e "$work/s.png" ] || fail "a refused run wrote a picture"
echo "PASS"
