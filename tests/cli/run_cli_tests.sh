#!/usr/bin/env bash
# CLI contract tests: exit codes and exact output documents. Usage: run_cli_tests.sh BINARY FIXTURES
# Each tests/cli/*.case.sh file is sourced and calls `expect_exit CODE -- ARGS...` and
# `expect_output_contains TEXT`. PACKORACLE_CLI_CASES="nest settle" runs only those case files (the
# sanitized run registers one CTest test per case file so they run in parallel; cmake/post/fuzz.cmake).
set -u
BIN="$1"; FIX="$2"; HERE="$(cd "$(dirname "$0")" && pwd)"
passed=0; failed=0; OUT=""; ERR=""; RC=0
run() { OUT=$("$BIN" "$@" 2>/tmp/packoracle_cli_err.$$); RC=$?; ERR=$(cat /tmp/packoracle_cli_err.$$); }
check() {  # check NAME CONDITION-EXIT-STATUS
  if [ "$2" -eq 0 ]; then passed=$((passed+1)); else failed=$((failed+1)); echo "FAIL: $1"; echo "  rc=$RC"; echo "  stdout: ${OUT:0:2000}"; echo "  stderr: ${ERR:0:500}"; fi
}
expect_exit() { local want="$1"; shift; run "$@"; [ "$RC" -eq "$want" ]; check "exit $want: $*" $?; }
expect_output_contains() { case "$OUT" in *"$1"*) check "output has $1" 0;; *) check "output has $1" 1;; esac; }
expect_stderr_contains() { case "$ERR" in *"$1"*) check "stderr has $1" 0;; *) check "stderr has $1" 1;; esac; }
for f in "$HERE"/*.case.sh; do
  [ -e "$f" ] || continue
  if [ -n "${PACKORACLE_CLI_CASES:-}" ]; then
    case " $PACKORACLE_CLI_CASES " in *" $(basename "$f" .case.sh) "*) ;; *) continue ;; esac
  fi
  # shellcheck disable=SC1090
  source "$f"
done
rm -f /tmp/packoracle_cli_err.$$
echo "cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
