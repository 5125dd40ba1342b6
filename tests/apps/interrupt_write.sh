#!/usr/bin/env bash
# Killing powercrust while it writes its output leaves no output file:
#  - SIGINT (Ctrl-C) and SIGTERM: the handler removes the temporary file, exit 130;
#    nothing is left at all.
#  - SIGKILL: no handler can run; the target was never created (outputs are
#    renamed into place only when complete), and the temporary file
#    ".NAME.tmpPID-N.EXT" is removed by the next write of the same target.
# "While it writes" is made exact, not timed: the script waits until the
# temporary file has data in it, stops the process (SIGSTOP), checks that the
# target does not exist yet, and only then sends the signal.
# usage: interrupt_write.sh POWERCRUST
set -u
app=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
shopt -s nullglob dotglob

# A 20000-point sphere: its crust takes a while to write as .obj text.
awk 'BEGIN { srand(11); for (i = 0; i < 20000; i++) { z = 2*rand()-1; t = 6.283185307*rand();
     r = sqrt(1-z*z); printf "%.9f %.9f %.9f\n", r*cos(t), r*sin(t), z } }' >sphere.xyz

# stop_mid_write: starts the app and stops it while out/solid.obj's
# temporary file is being written; sets pid. Returns 1 if the write
# finished before the stop (the caller then tries again).
stop_mid_write() {
  rm -rf out && mkdir out
  "$app" sphere.xyz -o out/solid.obj --mat out/mat.obj -q 2>stderr.txt &
  pid=$!
  local temps=()
  while kill -0 "$pid" 2>/dev/null; do
    temps=(out/.solid.obj.tmp*)
    [ ${#temps[@]} -eq 1 ] && [ -s "${temps[0]}" ] && break
  done
  kill -STOP "$pid" 2>/dev/null
  if [ -e out/solid.obj ] || [ ${#temps[@]} -ne 1 ]; then
    kill -CONT "$pid" 2>/dev/null; wait "$pid"
    return 1
  fi
  temp="${temps[0]}"
  return 0
}

# try SIGNAL: up to 5 runs until one is stopped mid-write; then the signal.
try() {
  local sig="$1" attempt
  for attempt in 1 2 3 4 5; do
    if stop_mid_write; then
      kill -"$sig" "$pid"; kill -CONT "$pid" 2>/dev/null
      wait "$pid" 2>/dev/null
      rc=$?
      return 0
    fi
  done
  fail "$sig: never caught the write in progress"
  return 1
}

for sig in INT TERM; do
  if try "$sig"; then
    left=(out/*)
    [ "$rc" -eq 130 ] || fail "SIG$sig: exit $rc, expected 130"
    [ ${#left[@]} -eq 0 ] || fail "SIG$sig: left ${left[*]}"
    [ "$failures" -eq 0 ] && echo "ok   SIG$sig mid-write: exit 130, no output, no temporary file"
  fi
done

if try KILL; then
  left=(out/*)
  [ "$rc" -eq 137 ] || fail "SIGKILL: exit $rc, expected 137"
  [ ! -e out/solid.obj ] && [ ! -e out/mat.obj ] || fail "SIGKILL: an output exists"
  [ ${#left[@]} -eq 1 ] && [ "${left[0]}" = "$temp" ] || fail "SIGKILL: left ${left[*]}, expected $temp"
  case "$(basename "$temp")" in
    .solid.obj.tmp[0-9]*-[0-9]*.obj) ;;
    *) fail "SIGKILL: temporary file not named .NAME.tmpPID-N.EXT: $temp" ;;
  esac
  # The next run writing the same target removes the dead process's temp.
  "$app" sphere.xyz -o out/solid.obj -q 2>stderr.txt || fail "rerun: $(cat stderr.txt)"
  left=(out/*)
  [ ${#left[@]} -eq 1 ] && [ "${left[0]}" = out/solid.obj ] || fail "rerun left ${left[*]}"
  [ "$failures" -eq 0 ] && echo "ok   SIGKILL mid-write: exit 137, no output; its temporary file removed by the next run"
fi
exit $((failures > 0))
