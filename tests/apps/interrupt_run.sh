#!/usr/bin/env bash
# Ctrl-C (SIGINT) while the library runs cancels the run: the progress
# callback throws powercrust::Cancelled at the library's next check, the
# app prints one line "powercrust: interrupted", exits 130 and writes
# nothing. The signal is sent once stderr shows that the Delaunay phase is
# done (a 200k sphere has seconds of work left then), not after a delay.
# usage: interrupt_run.sh POWERCRUST
set -u
app=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
shopt -s nullglob dotglob

awk 'BEGIN { srand(5); for (i = 0; i < 200000; i++) { z = 2*rand()-1; t = 6.283185307*rand();
     r = sqrt(1-z*z); printf "%.9f %.9f %.9f\n", r*cos(t), r*sin(t), z } }' >sphere.xyz
mkdir out
"$app" sphere.xyz -o out/solid.ply --mat out/mat.ply 2>stderr.txt &
pid=$!
until grep -q "Delaunay triangulation *done" stderr.txt || ! kill -0 "$pid" 2>/dev/null; do :; done
kill -INT "$pid"
wait "$pid"
rc=$?
left=(out/*)
last=$(tail -n 1 stderr.txt)
[ "$rc" -eq 130 ] || fail "exit $rc, expected 130 (stderr: $last)"
[ "$last" = "powercrust: interrupted" ] || fail "last line '$last', expected 'powercrust: interrupted'"
[ "$(grep -c interrupted stderr.txt)" -eq 1 ] || fail "'interrupted' not said exactly once"
[ ${#left[@]} -eq 0 ] || fail "left ${left[*]}"
[ "$failures" -eq 0 ] && echo "ok   SIGINT in the library run: one line, exit 130, no output"
exit $((failures > 0))
