#!/usr/bin/env bash
# Determinism check (issue #13, docs/robustness.md "Determinism"): every CLI fixture invocation of
# tests/cli/*.case.sh runs twice, and for a subcommand that has --jobs also with --jobs 1 and
# --jobs 2; its standard output, exit code and every file it writes (-o, --svg, --emit-smt) must be
# byte-identical across the runs. Runs with --time-limit are run once (their answer depends on the
# clock by design). The case files' own assertions are the cli test's business and are not counted.
# Usage: determinism.sh BINARY FIXTURES            the check (exit 0 iff all identical)
#        determinism.sh --selftest BINARY FIXTURES  shows the check can fail: against a wrapper that
#                                                   appends a varying line, it must report differences
set -u
if [ "${1:-}" = "--selftest" ]; then
  shift
  real=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
  wrap=$(mktemp /tmp/packoracle_nondet_XXXXXX)
  printf '#!/bin/sh\n"%s" "$@"; rc=$?\n[ "$rc" -eq 0 ] && echo "nondeterministic $(date +%%s%%N) $$"\nexit $rc\n' "$real" > "$wrap"
  chmod +x "$wrap"
  # one case file is enough to show the check fails (the full set runs in cli.determinism)
  out=$(DETERMINISM_CASES=geometry2d bash "$0" "$wrap" "$2" 2>&1); rc=$?
  rm -f "$wrap"
  n=$(printf '%s\n' "$out" | sed -n 's/^determinism: \([0-9]*\) invocations, \([0-9]*\) differ.*/\2/p')
  echo "selftest: the check against a nondeterministic binary exited $rc with ${n:-?} differing invocations"
  [ "$rc" -ne 0 ] && [ "${n:-0}" -gt 0 ]
  exit $?
fi
BIN="$1"; FIX="$2"; HERE="$(cd "$(dirname "$0")" && pwd)"
OUT=""; ERR=""; RC=0
invocations=0; differ=0
TMPD=$(mktemp -d /tmp/packoracle_det_XXXXXX)
trap 'rm -rf "$TMPD"' EXIT
exec 3>&1  # the report; the case files' own output is discarded
has_jobs() {  # SUBCOMMAND: does it take --jobs? (asked once per subcommand)
  local f="$TMPD/jobs_$1"
  [ -e "$f" ] || { if "$BIN" "$1" --help 2>/dev/null | grep -q -- '--jobs'; then echo 1; else echo 0; fi > "$f"; }
  [ "$(cat "$f")" = 1 ]
}
# One run: stdout to $TMPD/out.K, exit code to $TMPD/rc.K, written files copied to $TMPD/file.K.N
one_run() {  # K ARGS...
  local k="$1"; shift
  local p0="" n0=0 a0
  for a0 in "$@"; do  # every run starts from the same files: an output path's earlier content
    case "$p0" in -o|--output|--svg|--emit-smt) [ -e "$TMPD/stale.$n0" ] && cp "$TMPD/stale.$n0" "$a0"; n0=$((n0+1));; esac
    p0="$a0"
  done
  if [ -e "$TMPD/stdin" ]; then "$BIN" "$@" < "$TMPD/stdin" > "$TMPD/out.$k" 2> "$TMPD/err.$k"; else "$BIN" "$@" > "$TMPD/out.$k" 2> "$TMPD/err.$k" < /dev/null; fi
  echo $? > "$TMPD/rc.$k"
  local prev="" n=0 a
  for a in "$@"; do
    case "$prev" in -o|--output|--svg|--emit-smt) [ "$a" != "-" ] && [ -f "$a" ] && cp "$a" "$TMPD/file.$k.$n" && rm -f "$a"; n=$((n+1));; esac
    prev="$a"
  done
}
same() {  # K1 K2: identical stdout, exit code and written files?
  cmp -s "$TMPD/out.$1" "$TMPD/out.$2" && cmp -s "$TMPD/rc.$1" "$TMPD/rc.$2" || return 1
  local f
  for f in "$TMPD"/file."$1".*; do [ -e "$f" ] || continue; cmp -s "$f" "$TMPD/file.$2.${f##*.}" || return 1; done
  return 0
}
with_jobs() {  # N ARGS...: ARGS with --jobs N (replacing a given --jobs value)
  local n="$1"; shift; local out=() prev="" a replaced=0
  for a in "$@"; do
    if [ "$prev" = "--jobs" ]; then out+=("$n"); replaced=1; else out+=("$a"); fi
    prev="$a"
  done
  [ "$replaced" -eq 1 ] || out+=(--jobs "$n")
  printf '%s\0' "${out[@]}"
}
run() {
  rm -f "$TMPD"/out.* "$TMPD"/rc.* "$TMPD"/err.* "$TMPD"/file.* "$TMPD"/stale.* "$TMPD/stdin"
  local a sub="" timed=0 p1="" n1=0
  for a in "$@"; do
    case "$p1" in -o|--output|--svg|--emit-smt) [ "$a" != "-" ] && [ -f "$a" ] && cp "$a" "$TMPD/stale.$n1"; n1=$((n1+1));; esac
    p1="$a"
  done
  for a in "$@"; do
    [ "$a" = "-" ] && [ ! -e "$TMPD/stdin" ] && cat > "$TMPD/stdin"
    [ "$a" = "--time-limit" ] && timed=1
  done
  for a in "$@"; do case "$a" in -*) ;; *) sub="$a"; break;; esac; done
  one_run 1 "$@"
  if [ "$timed" -eq 0 ]; then
    invocations=$((invocations+1))
    local variants=("run twice") ok=1
    one_run 2 "$@"; same 1 2 || ok=0
    if [ -n "$sub" ] && has_jobs "$sub"; then
      local j1 j2
      mapfile -d '' j1 < <(with_jobs 1 "$@"); mapfile -d '' j2 < <(with_jobs 2 "$@")
      one_run 3 "${j1[@]}"; same 1 3 || ok=0
      one_run 4 "${j2[@]}"; same 1 4 || ok=0
      variants+=("--jobs 1" "--jobs 2")
    fi
    if [ "$ok" -eq 0 ]; then
      differ=$((differ+1))
      echo "DIFFERS (${variants[*]}): $*" >&3
      for k in 2 3 4; do [ -e "$TMPD/out.$k" ] && ! cmp -s "$TMPD/out.1" "$TMPD/out.$k" && diff "$TMPD/out.1" "$TMPD/out.$k" | head -5 >&3; done
    fi
  fi
  # leave the first run's results where the case files expect them
  OUT=$(cat "$TMPD/out.1"); ERR=$(cat "$TMPD/err.1"); RC=$(cat "$TMPD/rc.1")
  local prev="" n=0
  for a in "$@"; do
    case "$prev" in -o|--output|--svg|--emit-smt) [ -e "$TMPD/file.1.$n" ] && cp "$TMPD/file.1.$n" "$a"; n=$((n+1));; esac
    prev="$a"
  done
}
check() { :; }
expect_exit() { shift; run "$@"; }
expect_output_contains() { :; }
expect_stderr_contains() { :; }
for f in "$HERE"/${DETERMINISM_CASES:-*}.case.sh; do  # DETERMINISM_CASES: one case file (the selftest)
  [ -e "$f" ] || continue
  # shellcheck disable=SC1090
  source "$f" > /dev/null
done
echo "determinism: $invocations invocations, $differ differ (each run twice; --jobs 1/2 where the command has --jobs)"
[ "$differ" -eq 0 ] && [ "$invocations" -gt 0 ]
