#!/usr/bin/env bash
# Runs a program of the ASan+UBSan+libFuzzer build directory (issue #13, docs/robustness.md) and fails
# on ANY sanitizer report, whatever the program's exit code (reports go to per-run log files).
#   run_sanitized.sh SAN_DIR exe  REL_EXE ARGS...            a test executable of SAN_DIR
#   run_sanitized.sh SAN_DIR cli  RUN_CLI_TESTS.sh FIXTURES  the CLI tests on SAN_DIR/packoracle
#   run_sanitized.sh SAN_DIR fuzz TARGET FUZZ_DIR SECONDS    replay the corpus, then fuzz SECONDS
# Exit 77 (CTest: Skipped) when SAN_DIR has not been built (scripts/setup.d/50-sanitize-fuzz.sh).
set -u
san="$1"; mode="$2"; shift 2
skip() { echo "SKIP: $*"; exit 77; }
[ -f "$san/CMakeCache.txt" ] || skip "no sanitizer build in $san (run scripts/setup.d/50-sanitize-fuzz.sh)"
logs=$(mktemp -d "${TMPDIR:-/tmp}/packoracle-san.XXXXXX")
trap 'rm -rf "$logs"' EXIT
# exitcode 86: a report is never mistaken for one of packoracle's own exit codes (0-4, 70)
export ASAN_OPTIONS="detect_leaks=1:exitcode=86:log_path=$logs/asan:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1${PACKORACLE_ASAN_EXTRA:+:$PACKORACLE_ASAN_EXTRA}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86:log_path=$logs/ubsan"

reports() {  # prints every report and fails if there was one
  local n=0 f
  for f in "$logs"/asan* "$logs"/ubsan*; do
    [ -e "$f" ] || continue
    # a file holding only the symbolizer's "buffer too small" warnings (libFuzzer symbolizing a new
    # function's long C++ name) is not a report; anything else in it is
    grep -qv '^==[0-9]*==WARNING: Symbolizer buffer too small$' "$f" || continue
    n=$((n + 1)); echo "=== sanitizer report: $(basename "$f")"; head -c 20000 "$f"
  done
  [ "$n" -eq 0 ] || { echo "run_sanitized.sh: $n sanitizer report(s)"; return 1; }
}

case "$mode" in
  exe)
    exe="$san/$1"; shift
    [ -x "$exe" ] || skip "$exe not built"
    "$exe" "$@"; rc=$?
    reports || exit 1
    exit "$rc" ;;
  cli)
    [ -x "$san/packoracle" ] || skip "$san/packoracle not built"
    # timing-based CLI cases scale their time limits: sanitized code runs ~5-20x slower
    PACKORACLE_CLI_TIME_SCALE=10 bash "$1" "$san/packoracle" "$2"; rc=$?
    reports || exit 1
    exit "$rc" ;;
  fuzz)
    t="$1"; fz="$2"; secs="$3"
    bin="$san/fuzz/fuzz_$t"
    [ -x "$bin" ] || skip "$bin not built"
    data="${PACKORACLE_DATA:-$fz/../../shared/data}"
    seeds="$san/fuzz-seeds/$t"
    if [ ! -d "$seeds" ]; then
      [ -d "$data" ] || skip "no shared data at $data (set PACKORACLE_DATA) for the seed corpus"
      bash "$fz/make_seeds.sh" "$data" "$fz/../tests/fixtures" "$san/fuzz-seeds" || { echo "make_seeds.sh failed"; exit 1; }
    fi
    dirs=()
    for d in "$fz/corpus/$t" "$fz/regressions/$t" "$seeds"; do [ -d "$d" ] && dirs+=("$d"); done
    # 1. replay: every committed seed, regression input and shared-data seed runs once
    n=$(find "${dirs[@]}" -type f | wc -l)
    echo "fuzz.$t: replaying $n inputs"
    find "${dirs[@]}" -type f -print0 | sort -z | xargs -0 -r -n 100 "$bin" -timeout=120 -rss_limit_mb=4096 >"$logs/replay.out" 2>&1
    rc=$?
    if [ "$rc" -ne 0 ]; then tail -n 60 "$logs/replay.out"; reports; echo "fuzz.$t: replay failed (rc=$rc)"; exit 1; fi
    reports || exit 1
    # 2. fuzz for a fixed time; new inputs go to a scratch corpus in SAN_DIR, crashes to fuzz-artifacts/
    work="$san/fuzz-work/$t"; art="$san/fuzz-artifacts"
    mkdir -p "$work" "$art"
    dict=()
    [ -f "$fz/$t.dict" ] && dict=(-dict="$fz/$t.dict")
    case "$t" in shape_json|layout_*|scene_json) dict=(-dict="$fz/json.dict") ;; mesh_*) dict=(-dict="$fz/mesh.dict") ;; esac
    "$bin" -max_total_time="$secs" -timeout=60 -rss_limit_mb=4096 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="$art/$t-" "$work" "${dirs[@]}" >"$logs/fuzz.out" 2>&1
    rc=$?
    grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$logs/fuzz.out" | sed "s/^/fuzz.$t: /"
    if [ "$rc" -ne 0 ]; then tail -n 80 "$logs/fuzz.out"; reports; echo "fuzz.$t: FAILED (rc=$rc); the input is in $art/"; exit 1; fi
    reports || exit 1
    exit 0 ;;
  *) echo "run_sanitized.sh: unknown mode $mode"; exit 2 ;;
esac
