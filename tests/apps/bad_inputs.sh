#!/usr/bin/env bash
# Every bad input we could think of, through the real apps. Each case must
# end in exit code != 0 with exactly one line on stderr (or, where the
# input is valid but degenerate, exit 0 and a closed solid: the apps exit 0
# only for a closed oriented 2-manifold), and leave no output and no
# temporary file. Writes the results as a markdown table to TABLE
# (docs/bad_inputs.md is a copy of it).
# usage: bad_inputs.sh POWERCRUST SCAN2SOLID TABLE
set -u
powercrust=$(realpath "$1") scan2solid=$(realpath "$2") table=$(realpath -m "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
mkdir in out
failures=0
rows=()

# run EXPECT NAME APP ARGS...: EXPECT is "error" or "solid-or-error".
run() {
  local expect="$1" name="$2" app="$3"; shift 3
  local before after rc lines message outcome ok=1
  before=$(find . -path ./out -prune -o -print | sort)
  "$app" "$@" >stdout.txt 2>stderr.txt
  rc=$?
  lines=$(wc -l <stderr.txt)
  message=$(head -n 1 stderr.txt)
  rm -f stdout.txt
  after=$(find . -path ./out -prune -o -path ./stderr.txt -prune -o -print | sort)
  local left
  left=$(find out -mindepth 1 | wc -l)
  if [ "$rc" -ne 0 ]; then
    outcome="exit $rc"
    [ "$lines" -eq 1 ] || ok=0
    [ "$left" -eq 0 ] || ok=0
  elif [ "$expect" = solid-or-error ]; then
    outcome="exit 0, closed solid"
    [ "$lines" -eq 0 ] || ok=0
    [ "$left" -eq 1 ] && [ -s "$(find out -mindepth 1)" ] || ok=0
    message="(a closed solid of $(grep -c '^f ' out/*.obj 2>/dev/null || echo '?') faces)"
  else
    outcome="exit 0"
    ok=0
  fi
  # Nothing may appear next to the inputs either (a temporary file, say).
  [ "$before" = "$after" ] || ok=0
  if [ "$ok" -eq 1 ]; then
    echo "ok   $name: $outcome: $message"
  else
    echo "FAIL $name: $outcome, $lines stderr lines, $left files in out/"; cat stderr.txt
    diff <(echo "$before") <(echo "$after")
    failures=$((failures + 1))
  fi
  local tool shown=()
  tool=$(basename "$app")
  for a in "$@"; do shown+=("${a#"$work"/}"); done
  message=${message//|/\\|}
  rows+=("| $name | \`$tool ${shown[*]}\` | $outcome | ${message} |")
  rm -rf out stderr.txt; mkdir out
}

# --- inputs --------------------------------------------------------------
sphere() {  # sphere N FILE: N points on the unit sphere, fixed seed
  awk -v n="$1" 'BEGIN { srand(7); for (i = 0; i < n; i++) { z = 2*rand()-1; t = 6.283185307*rand();
       r = sqrt(1-z*z); printf "%.9f %.9f %.9f\n", r*cos(t), r*sin(t), z } }' >"$2"
}
sphere 400 in/sphere.xyz
: >in/empty.xyz
: >in/empty.ply
printf '# only a comment\n\n   \n' >in/comments.xyz
printf 'hello world\nthis is not a point file\n' >in/words.xyz
{ head -n 10 in/sphere.xyz; echo "0.1 nan 0.3"; tail -n 50 in/sphere.xyz; } >in/nan.xyz
{ head -n 10 in/sphere.xyz; echo "0.1 0.2 inf"; tail -n 50 in/sphere.xyz; } >in/inf.xyz
{ head -n 10 in/sphere.xyz; echo "0.1 0.2 1e999"; } >in/overflow.xyz
{ head -n 10 in/sphere.xyz; echo "0.1 0.2"; } >in/two_columns.xyz
printf 'nan nan nan\ninf 0 0\n' >in/all_nan.xyz
random_bytes() {  # random_bytes N SEED: N bytes, the same on every run
  LC_ALL=C awk -v n="$1" -v seed="$2" 'BEGIN { srand(seed); for (i = 0; i < n; i++) printf "%c", int(rand() * 256) }'
}
random_bytes 3000 1 >in/random.ply
random_bytes 3000 2 >in/random.xyz
printf '1 2 3\n' >in/one.xyz
printf '0 0 0\n1 0 0\n0 1 0\n' >in/three.xyz
printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n' >in/four.xyz
awk 'BEGIN { for (i = 0; i < 20; i++) for (j = 0; j < 20; j++) print i, j, 0 }' >in/coplanar.xyz
awk 'BEGIN { for (i = 0; i < 100; i++) print i, 2*i, 3*i }' >in/collinear.xyz
awk 'BEGIN { for (i = 0; i < 100; i++) print "0.5 0.25 0.125" }' >in/duplicates.xyz
ply_header() {  # ply_header FORMAT COUNT [EXTRA PROPERTY LINES]
  printf 'ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\n%bend_header\n' "$1" "$2" "${3:-}"
}
{ ply_header binary_little_endian 400; head -c 1000 /dev/zero; } >in/truncated_le.ply
{ ply_header binary_big_endian 400; head -c 4799 /dev/zero; } >in/truncated_be.ply
{ ply_header ascii 500; cat in/sphere.xyz; } >in/count_too_big.ply
{ ply_header ascii 100; cat in/sphere.xyz; } >in/count_too_small.ply
{ ply_header binary_little_endian 4000000000; head -c 100 /dev/zero; } >in/huge_count.ply
{ ply_header ascii 0; } >in/zero_vertices.ply
{ ply_header ascii 400 'property float128 w\n'; cat in/sphere.xyz; } >in/unknown_type.ply
{ ply_header ascii 400 'property float confidence\n'; awk '{ print $0, 1 }' in/sphere.xyz; } >in/extra_property.ply
printf 'ply\nformat binary_middle_endian 1.0\nelement vertex 1\nproperty float x\nend_header\n' >in/unknown_format.ply
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float y\nproperty float z\nend_header\n0 0\n1 1\n2 2\n' >in/no_x.ply
{ printf 'ply\nformat ascii 1.0\nelement vertex 400\nproperty float x\nproperty float y\nproperty float z\n'; cat in/sphere.xyz; } >in/no_end_header.ply
{ printf 'ply\nformat ascii 1.0\nelement vertex 400\nproperty list uchar float x\nproperty float y\nproperty float z\nend_header\n'; awk '{ print 1, $0 }' in/sphere.xyz; } >in/list_x.ply
printf 'ply\nformat ascii 1.0\nobj_info num_cols 2\nobj_info num_rows 2\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nelement range_grid 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 7\n0\n0\n0\n' >in/grid_bad_index.ply
cp in/sphere.xyz in/sphere.abc
mkdir in/folder.xyz

# --- powercrust -----------------------------------------------------------
P="$powercrust"
o=(-o out/solid.obj -q)
run error "missing file" "$P" in/nope.xyz "${o[@]}"
run error "missing input folder" "$P" in/no/such/dir/a.xyz "${o[@]}"
run error "input is a folder" "$P" in/folder.xyz "${o[@]}"
run error "unknown input extension" "$P" in/sphere.abc "${o[@]}"
run error "empty .xyz" "$P" in/empty.xyz "${o[@]}"
run error "empty .ply" "$P" in/empty.ply "${o[@]}"
run error "only comments" "$P" in/comments.xyz "${o[@]}"
run error "words" "$P" in/words.xyz "${o[@]}"
run error "NaN coordinate" "$P" in/nan.xyz "${o[@]}"
run error "Inf coordinate" "$P" in/inf.xyz "${o[@]}"
run error "overflowing number (1e999)" "$P" in/overflow.xyz "${o[@]}"
run error "two columns" "$P" in/two_columns.xyz "${o[@]}"
run error "every point NaN/Inf, skipped" "$P" in/all_nan.xyz "${o[@]}" --skip-nonfinite
run error "random bytes (.ply)" "$P" in/random.ply "${o[@]}"
run error "random bytes (.xyz)" "$P" in/random.xyz "${o[@]}"
run error "truncated binary ply (LE)" "$P" in/truncated_le.ply "${o[@]}"
run error "truncated binary ply (BE)" "$P" in/truncated_be.ply "${o[@]}"
run error "vertex count > lines" "$P" in/count_too_big.ply "${o[@]}"
run error "vertex count < lines" "$P" in/count_too_small.ply "${o[@]}"
run error "huge declared count" "$P" in/huge_count.ply "${o[@]}"
run error "zero vertices" "$P" in/zero_vertices.ply "${o[@]}"
run error "unknown property type" "$P" in/unknown_type.ply "${o[@]}"
run error "unknown format" "$P" in/unknown_format.ply "${o[@]}"
run error "no x property" "$P" in/no_x.ply "${o[@]}"
run error "x is a list" "$P" in/list_x.ply "${o[@]}"
run error "no end_header" "$P" in/no_end_header.ply "${o[@]}"
run error "range_grid index out of range" "$P" in/grid_bad_index.ply "${o[@]}"
run solid-or-error "unknown extra property (ignored)" "$P" in/extra_property.ply "${o[@]}"
run error "1 point" "$P" in/one.xyz "${o[@]}"
run error "3 points" "$P" in/three.xyz "${o[@]}"
run solid-or-error "4 points (tetrahedron)" "$P" in/four.xyz "${o[@]}"
run error "all coplanar" "$P" in/coplanar.xyz "${o[@]}"
run error "all collinear" "$P" in/collinear.xyz "${o[@]}"
run error "all duplicates" "$P" in/duplicates.xyz "${o[@]}"
run error "unknown output extension" "$P" in/sphere.xyz -o out/solid.xyzw -q
run error "missing output folder" "$P" in/sphere.xyz -o out/no/dir/solid.ply -q
run error "output is a folder" "$P" in/sphere.xyz -o in/folder.xyz/ -q
run error "no -o" "$P" in/sphere.xyz -q
run error "no input" "$P" "${o[@]}"
run error "unknown option" "$P" in/sphere.xyz "${o[@]}" --frobnicate
run error "option out of range" "$P" in/sphere.xyz "${o[@]}" --deep-angle-cos 2
run error "option not a number" "$P" in/sphere.xyz "${o[@]}" --offset abc
run error "--max-memory 1K" "$P" in/sphere.xyz "${o[@]}" --max-memory 1K
run error "--max-memory not a size" "$P" in/sphere.xyz "${o[@]}" --max-memory lots

# --- scan2solid -----------------------------------------------------------
S="$scan2solid"
cp in/sphere.xyz in/scan.xyz
printf 'bmesh scan.xyz 0 0 0 0 0 0 1\nbmesh gone.ply 0 0 0 0 0 0 1\n' >in/missing_scan.conf
printf 'camera 0 0 0 0 0 0 1\n# nothing else\n' >in/no_bmesh.conf
printf 'bmesh scan.xyz 1 2 3\n' >in/short_bmesh.conf
printf 'bmesh scan.xyz 0 nan 0 0 0 0 1\n' >in/nan_pose.conf
printf 'bmesh scan.xyz 0 0 0 0 0 0 0\n' >in/zero_quaternion.conf
printf 'bmesh random.xyz 0 0 0 0 0 0 1\n' >in/garbage_scan.conf
random_bytes 2000 3 >in/random.conf
: >in/empty.conf
o=(-o out/solid.obj -q)
run error "conf: missing file" "$S" in/nope.conf "${o[@]}"
run error "conf: empty" "$S" in/empty.conf "${o[@]}"
run error "conf: random bytes" "$S" in/random.conf "${o[@]}"
run error "conf: no bmesh line" "$S" in/no_bmesh.conf "${o[@]}"
run error "conf: short bmesh line" "$S" in/short_bmesh.conf "${o[@]}"
run error "conf: NaN in pose" "$S" in/nan_pose.conf "${o[@]}"
run error "conf: zero quaternion" "$S" in/zero_quaternion.conf "${o[@]}"
run error "conf: missing scan" "$S" in/missing_scan.conf "${o[@]}"
run error "conf: scan is random bytes" "$S" in/garbage_scan.conf "${o[@]}"
run error "conf and point files mixed" "$S" in/missing_scan.conf in/scan.xyz "${o[@]}"
run error "point file: NaN" "$S" in/nan.xyz "${o[@]}"
run error "point file: 3 points" "$S" in/three.xyz "${o[@]}"
run error "point file: all coplanar" "$S" in/coplanar.xyz "${o[@]}"
run error "unknown output extension" "$S" in/scan.xyz -o out/solid.abc -q
run error "missing output folder" "$S" in/scan.xyz -o out/no/dir/solid.ply -q
run error "unknown option" "$S" in/scan.xyz "${o[@]}" --frobnicate
run error "bad option value" "$S" in/scan.xyz "${o[@]}" --global sideways
run error "--max-memory 1K" "$S" in/scan.xyz "${o[@]}" --max-memory 1K

{
  echo "# Bad inputs and what the apps do"
  echo
  echo "Generated by \`tests/apps/bad_inputs.sh\` (ctest \`bad_inputs\`; see the README, section"
  echo "Reliability). Every case: exit code != 0 with this one line on stderr, or (marked) a"
  echo "closed solid; no other output file and no temporary file left. \`in/\` holds the inputs the"
  echo "script writes; scratch paths are shown relative to its temporary folder."
  echo
  echo "| input | command | result | message (stderr) |"
  echo "|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} >"$table"
echo "table: $table (${#rows[@]} cases, $failures failed)"
exit $((failures > 0))
