#!/usr/bin/env bash
# run_fuzzer.sh HARNESS SEEDS OUT SECONDS: runs one libFuzzer harness for
# SECONDS from the seed folder, keeping the inputs it finds in OUT/corpus
# (seeds are never written to) and any crashing input in OUT/ (crash-*,
# leak-*, timeout-*, oom-*). Exit status non-zero on a crash or sanitizer
# report. The last lines of OUT/log are the run's statistics.
set -euo pipefail
harness="$1" seeds="$2" out="$3" seconds="$4"
mkdir -p "$out/corpus"
dict="$(dirname "$0")/$(basename "$harness" | sed 's/^fuzz_//').dict"
args=(-max_total_time="$seconds" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048
      -max_len=4096 -artifact_prefix="$out/")
[ -f "$dict" ] && args+=(-dict="$dict")
status=0
nice -n 19 "$harness" "${args[@]}" "$out/corpus" "$seeds" >"$out/log" 2>&1 || status=$?
grep -E '^(#[0-9]+.*DONE|Done|stat::number_of_executed_units|stat::peak_rss_mb)' "$out/log" || true
grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9]+[a-zA-Z]*' "$out/log" | tail -n 1 || true
if [ "$status" -ne 0 ]; then
  echo "$(basename "$harness"): FAILED (status $status), see $out/log"
  grep -E 'ERROR|SUMMARY|broken|Test unit written' "$out/log" | head -n 5
fi
exit "$status"
