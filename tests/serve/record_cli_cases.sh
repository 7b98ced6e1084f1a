#!/usr/bin/env bash
# Sources the tests/cli case files with `run` replaced by a recorder (issue #9): every CLI
# invocation of the contract tests is written to OUT as  cwd \0 argc \0 arg1 \0 ... argN \0.
# Usage: record_cli_cases.sh BINARY FIXTURES OUT. tests/serve/test_serve_identity.py replays them.
set -u
BIN="$1"; FIX="$2"; REC="$3"; HERE="$(cd "$(dirname "$0")/../cli" && pwd)"
: > "$REC"
passed=0; failed=0; OUT=""; ERR=""; RC=0
run() { printf '%s\0' "$PWD" "$#" "$@" >> "$REC"; OUT=""; ERR=""; RC=0; }
check() { :; }
expect_exit() { shift; run "$@"; }
expect_output_contains() { :; }
expect_stderr_contains() { :; }
for f in "$HERE"/*.case.sh; do
  # shellcheck disable=SC1090
  source "$f" >/dev/null 2>&1
done
exit 0
