#!/bin/bash
# Long libFuzzer campaigns toward the 10^7 executions per target of issue #13 (docs/robustness.md).
# Usage, from the checkout root after building build-san:  fuzz/campaign.sh TARGET...
# One target at a time, niced; corpora in ${FUZZ_CORPUS:-/tmp/fuzzcorp}/<target>, logs and
# artifacts in ${FUZZ_LOGS:-/tmp/fuzzlogs}; stops at 10^7 executions or FUZZ_MAX seconds (3000).
# Prints one line per target with the executions (libFuzzer's final stats).
set -u
corpus=${FUZZ_CORPUS:-/tmp/fuzzcorp} logs=${FUZZ_LOGS:-/tmp/fuzzlogs}
for t in "$@"; do
  mkdir -p "$corpus/$t" "$logs"
  dict=()
  case $t in shape_json|layout_*|scene_json) dict=(-dict=fuzz/json.dict) ;; mesh_*) dict=(-dict=fuzz/mesh.dict) ;; esac
  seeds=()
  [ -d "build-san/fuzz-seeds/$t" ] && seeds+=("build-san/fuzz-seeds/$t")
  [ -d "fuzz/corpus/$t" ] && seeds+=("fuzz/corpus/$t")
  start=$(date +%s)
  # -timeout=300: on a loaded machine a niced process can stall for tens of seconds (docs/robustness.md)
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    nice -n 19 "build-san/fuzz/fuzz_$t" -runs=10000000 -max_total_time="${FUZZ_MAX:-3000}" -timeout=300 \
    -rss_limit_mb=3000 -print_final_stats=1 -artifact_prefix="$logs/$t-" "${dict[@]}" "$corpus/$t" "${seeds[@]}" \
    > "$logs/$t.log" 2>&1
  rc=$?
  echo "$t rc=$rc seconds=$(( $(date +%s) - start )) $(grep -E 'stat::number_of_executed_units' "$logs/$t.log")"
done
