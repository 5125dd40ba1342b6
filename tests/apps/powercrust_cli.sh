#!/usr/bin/env bash
# The powercrust app on bad input: a one-line error, a non-zero exit and no
# output file (nor a temporary one); on good input: exit 0 and the files.
set -u
app="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect_failure NAME ARGS...: exit != 0, exactly one stderr line, no outputs.
expect_failure() {
  local name="$1"; shift
  "$app" "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$? lines
  lines=$(wc -l <"$work/stderr")
  local leftovers
  leftovers=$(find "$work/out" -mindepth 1 2>/dev/null | wc -l)
  if [ "$rc" -eq 0 ] || [ "$lines" -ne 1 ] || [ "$leftovers" -ne 0 ]; then
    echo "FAIL $name: exit $rc, $lines stderr lines, $leftovers files left"; cat "$work/stderr"
    failures=$((failures + 1))
  else
    echo "ok   $name: $(cat "$work/stderr")"
  fi
  rm -rf "$work/out"; mkdir -p "$work/out"
}

# A unit sphere, 3000 points, from a fixed-seed generator.
awk 'BEGIN { srand(7); for (i = 0; i < 3000; i++) { z = 2*rand()-1; t = 6.283185307*rand();
     r = sqrt(1-z*z); printf "%.9f %.9f %.9f\n", r*cos(t), r*sin(t), z } }' >"$work/sphere.xyz"
: >"$work/empty.xyz"
{ head -n 10 "$work/sphere.xyz"; echo "0.1 nan 0.3"; tail -n 100 "$work/sphere.xyz"; } >"$work/nan.xyz"
printf 'hello world\nthis is not a point file\n' >"$work/words.xyz"
head -c 3000 /dev/urandom >"$work/garbage.ply"
# The sphere again with Gaussian noise of 0.06 (about a sample spacing).
awk 'BEGIN { srand(8) } { for (k = 1; k <= 3; k++) { u = rand(); if (u < 1e-12) u = 1e-12;
     $k += 0.06 * sqrt(-2 * log(u)) * cos(6.283185307 * rand()) } printf "%.9f %.9f %.9f\n", $1, $2, $3 }' \
  "$work/sphere.xyz" >"$work/noisy.xyz"
mkdir -p "$work/out"

expect_failure missing-file "$work/nope.xyz" -o "$work/out/a.ply"
expect_failure empty-file "$work/empty.xyz" -o "$work/out/a.ply"
expect_failure nan-coordinate "$work/nan.xyz" -o "$work/out/a.ply"
expect_failure not-points "$work/words.xyz" -o "$work/out/a.ply"
expect_failure garbage-ply "$work/garbage.ply" -o "$work/out/a.ply"
expect_failure bad-option "$work/sphere.xyz" -o "$work/out/a.ply" --deep-angle-cos 2
expect_failure unknown-option "$work/sphere.xyz" -o "$work/out/a.ply" --frobnicate
expect_failure unknown-extension "$work/sphere.xyz" -o "$work/out/a.xyzw"
expect_failure too-few-smoothing-neighbours "$work/sphere.xyz" -o "$work/out/a.ply" --smooth 3
expect_failure bad-noise-value "$work/sphere.xyz" -o "$work/out/a.ply" --noise=loud
expect_failure negative-hole-factor "$work/sphere.xyz" -o "$work/out/a.ply" --holes=-1
# An option whose value may be left out, before the input file, takes it
# as its value: the error says so and how to write it.
for option in --holes --handles --noise; do
  expect_failure "$option-before-the-input" "$option" "$work/sphere.xyz" -o "$work/out/a.ply"
  grep -q -- "write $option=VALUE, or put $option after the input file" "$work/stderr" ||
    { echo "FAIL $option before the input: no hint"; failures=$((failures + 1)); }
done
expect_failure negative-outlier-factor "$work/sphere.xyz" -o "$work/out/a.ply" --outliers -1
expect_failure missing-output-dir "$work/sphere.xyz" -o "$work/out/no/such/dir/a.ply"
expect_failure bad-normals-value "$work/sphere.xyz" -o "$work/out/a.ply" --normals sometimes
expect_failure missing-json-dir "$work/sphere.xyz" -o "$work/out/a.ply" --json "$work/out/no/dir/a.json"

if "$app" "$work/sphere.xyz" -o "$work/out/s.ply" --mat "$work/out/m.ply" --quiet 2>"$work/stderr" &&
   [ -s "$work/out/s.ply" ] && [ -s "$work/out/m.ply" ] && [ ! -s "$work/stderr" ] &&
   [ "$(find "$work/out" -mindepth 1 | wc -l)" -eq 2 ]; then
  echo "ok   sphere: solid and medial axis written, quiet"
else
  echo "FAIL sphere"; cat "$work/stderr"; failures=$((failures + 1))
fi
if "$app" "$work/nan.xyz" -o "$work/out/n.off" --skip-nonfinite --quiet 2>"$work/stderr" &&
   [ -s "$work/out/n.off" ]; then
  echo "ok   skip-nonfinite: the NaN line skipped, solid written"
else
  echo "FAIL skip-nonfinite"; cat "$work/stderr"; failures=$((failures + 1))
fi
# --noise alone turns on outlier removal and smoothing, and says what they did.
if "$app" "$work/sphere.xyz" -o "$work/out/noisy.ply" --noise 2>"$work/stderr" &&
   grep -q '^outliers .* samples removed' "$work/stderr" &&
   grep -q '^smoothing .* samples moved' "$work/stderr" &&
   grep -q '^noise test ' "$work/stderr"; then
  echo "ok   noise: outliers, smoothing and the skinnyness test reported"
else
  echo "FAIL noise"; cat "$work/stderr"; failures=$((failures + 1))
fi
# The default, --noise auto: measured, nothing done on the clean sphere,
# smoothing and the test on the noisy one; --noise 0 measures nothing.
if "$app" "$work/sphere.xyz" -o "$work/out/auto.ply" 2>"$work/stderr" &&
   grep -q '^noise estimate .*clean, nothing done' "$work/stderr" &&
   ! grep -q '^noise test ' "$work/stderr" &&
   "$app" "$work/noisy.xyz" -o "$work/out/auto.ply" 2>"$work/stderr" &&
   grep -q '^noise estimate .*the test (lambda 0.2).*smoothing' "$work/stderr" &&
   grep -q '^smoothing .* samples moved' "$work/stderr" &&
   "$app" "$work/noisy.xyz" -o "$work/out/auto.ply" --noise 0 2>"$work/stderr" &&
   ! grep -q '^noise ' "$work/stderr"; then
  echo "ok   noise auto: nothing on clean samples, smoothing on noisy ones; --noise 0: off"
else
  echo "FAIL noise auto"; cat "$work/stderr"; failures=$((failures + 1))
fi
# --sharp on clean samples: the noise test and the same-label pass report,
# nothing is smoothed.
if "$app" "$work/sphere.xyz" -o "$work/out/sharp.ply" --sharp 2>"$work/stderr" &&
   grep -q '^noise test ' "$work/stderr" &&
   grep -q '^sharp corners .* second poles dropped' "$work/stderr" &&
   ! grep -q '^smoothing ' "$work/stderr"; then
  echo "ok   sharp: the noise test and the sharp-corner pass reported, no smoothing"
else
  echo "FAIL sharp"; cat "$work/stderr"; failures=$((failures + 1))
fi
# --json: the summary as numbers that agree with the printed one. A torus
# (tube 0.4 around a circle of radius 1) keeps its one handle: one bridge and
# one tunnel located; the noisy sphere reports the noise handling chosen.
awk 'BEGIN { srand(9); for (i = 0; i < 4000; i++) { u = 6.283185307*rand(); v = 6.283185307*rand();
     printf "%.9f %.9f %.9f\n", (1+0.4*cos(v))*cos(u), (1+0.4*cos(v))*sin(u), 0.4*sin(v) } }' \
  >"$work/torus.xyz"
check_json() {  # check_json NAME JSON STDERR PYTHON-ASSERTIONS
  python3 - "$2" "$3" <<PY
import json, re, sys
d = json.load(open(sys.argv[1]))
printed = open(sys.argv[2]).read()
genus = int(re.search(r"genus (-?[0-9]+), ([0-9]+) component", printed).group(1))
assert d["crust"]["genus"] == genus, (d["crust"]["genus"], genus)
assert d["crust"]["valid"] and d["crust"]["closed_2_manifold"] and d["crust"]["oriented"]
assert d["samples"] <= d["points_read"]
import os
assert all(os.path.getsize(f) > 0 for f in d["outputs"]), d["outputs"]
$4
PY
}
if "$app" "$work/torus.xyz" -o "$work/out/t.ply" --locate-handles --json "$work/out/t.json" \
     2>"$work/stderr" &&
   check_json torus "$work/out/t.json" "$work/stderr" '
assert d["crust"]["genus"] == 1 and d["crust"]["components"] == 1
kinds = sorted(h["kind"] for h in d["handles"])
assert kinds == ["bridge", "tunnel"], kinds
assert all(h["spacings"] > d["options"]["handle_factor"] for h in d["handles"])
assert d["noise"]["measured"] and d["noise"]["lambda"] == 0'; then
  echo "ok   json torus: genus 1, one bridge and one tunnel located, clean"
else
  echo "FAIL json torus"; cat "$work/stderr"; failures=$((failures + 1))
fi
if "$app" "$work/noisy.xyz" -o "$work/out/j.ply" --json "$work/out/j.json" 2>"$work/stderr" &&
   check_json noisy "$work/out/j.json" "$work/stderr" '
n = d["noise"]
assert n["measured"] and n["lambda"] == 0.2 and n["smoothing_neighbors"] > 0, n
assert n["samples_smoothed"] > 0 and d["poles"]["discarded_noise"] > 0, n
assert "handles" not in d'; then
  echo "ok   json noisy: the noise estimate and the smoothing chosen"
else
  echo "FAIL json noisy"; cat "$work/stderr"; failures=$((failures + 1))
fi
# Columns 4-6 are normals: outward ones are used, inward ones flipped,
# --normals off ignores them; a file without normals reports none.
awk '{ print $1, $2, $3, $1, $2, $3 }' "$work/sphere.xyz" >"$work/outward.xyz"
awk '{ print $1, $2, $3, -$1, -$2, -$3 }' "$work/sphere.xyz" >"$work/inward.xyz"
if "$app" "$work/outward.xyz" -o "$work/out/no.ply" 2>"$work/stderr" &&
   grep -q '^normals .* 3000 samples, .*: used$' "$work/stderr" &&
   "$app" "$work/inward.xyz" -o "$work/out/ni.ply" 2>"$work/stderr" &&
   grep -q '^normals .*: used, flipped$' "$work/stderr" &&
   "$app" "$work/outward.xyz" -o "$work/out/nf.ply" --normals off 2>"$work/stderr" &&
   grep -q '^normals .*: ignored$' "$work/stderr" &&
   "$app" "$work/sphere.xyz" -o "$work/out/nn.ply" 2>"$work/stderr" &&
   ! grep -q '^normals ' "$work/stderr"; then
  echo "ok   normals: used, flipped when inward, ignored when off, none without"
else
  echo "FAIL normals"; cat "$work/stderr"; failures=$((failures + 1))
fi
# The app re-executes itself once with glibc's malloc tunables (huge pages,
# a heap that keeps what it frees; allocator_tuning.h): the solid is the
# same byte for byte with that turned off, or beside the user's tunables.
if "$app" "$work/torus.xyz" -o "$work/out/tuned.ply" -q &&
   POWERCRUST_ALLOCATOR_TUNING=0 "$app" "$work/torus.xyz" -o "$work/out/untuned.ply" -q &&
   GLIBC_TUNABLES=glibc.malloc.arena_max=2 "$app" "$work/torus.xyz" -o "$work/out/user.ply" -q &&
   cmp -s "$work/out/tuned.ply" "$work/out/untuned.ply" && cmp -s "$work/out/tuned.ply" "$work/out/user.ply"; then
  echo "ok   allocator tuning: the same solid tuned, untuned and beside the user's tunables"
else
  echo "FAIL allocator tuning"; failures=$((failures + 1))
fi
exit $((failures > 0))
