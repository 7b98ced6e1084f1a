#!/usr/bin/env bash
# Proof driver (issue #5): checks one proof file and exits 0 only if it is proved as stated.
#   run_proofs.sh smt z3|cvc5 FILE.smt2   every (check-sat) must answer the file's "; expect:" line
#   run_proofs.sh coq FILE.v              coqc must succeed and every Print Assumptions must say
#                                         "Closed under the global context" (no axiom, no Admitted)
# Per-file solver options: header lines "; z3-options: ..." / "; cvc5-options: ...".
# Time limit per run: PROOF_TIMEOUT seconds (default 60): z3 -T, cvc5 --tlimit, plus an outer
# `timeout` as a backstop. Exit: 0 proved, 1 not proved (reason on stdout), 2 usage / missing tool.
set -u
limit="${PROOF_TIMEOUT:-60}"
fail() { echo "PROOF FAILED: $*"; exit 1; }
usage() { echo "usage: $0 smt z3|cvc5 FILE.smt2 | $0 coq FILE.v" >&2; exit 2; }

run_smt() {
  local solver="$1" file="$2" expect opts out rc n results r
  [ -r "$file" ] || usage
  command -v "$solver" >/dev/null || { echo "PROOF FAILED: $solver not found (scripts/setup installs it)"; exit 2; }
  expect=$(head -n 1 "$file" | sed -n 's/^; expect: *\(sat\|unsat\) *$/\1/p')
  [ -n "$expect" ] || fail "$file: first line must be '; expect: sat' or '; expect: unsat'"
  n=$(grep -c '^(check-sat)' "$file")
  [ "$n" -gt 0 ] || fail "$file: no (check-sat)"
  opts=$(sed -n "s/^; $solver-options: *//p" "$file" | head -n 1)
  case "$solver" in
    z3)   out=$(timeout $((limit + 15)) z3 -T:"$limit" $opts "$file" 2>&1); rc=$? ;;
    cvc5) out=$(timeout $((limit + 15)) cvc5 --tlimit=$((limit * 1000)) $opts "$file" 2>&1); rc=$? ;;
    *) usage ;;
  esac
  echo "$out" | head -n 60
  echo "-- $solver exit status $rc, expected $n x $expect"
  results=$(echo "$out" | grep -E '^(sat|unsat|unknown|timeout)$')
  for r in $results; do
    [ "$r" = "$expect" ] || fail "expected $expect, $solver answered $r"
  done
  [ "$(echo "$results" | grep -c .)" -eq "$n" ] ||
    fail "$n (check-sat) in the file, $(echo "$results" | grep -c .) answers (timeout or crash?)"
  case "$out" in *"(error"*) fail "$solver reported an error" ;; esac
  echo "PROVED: $(basename "$file") by $solver ($n x $expect)"
}

run_coq() {
  local file="$1" out rc n closed
  [ -r "$file" ] || usage
  command -v coqc >/dev/null || { echo "PROOF FAILED: coqc not found (scripts/setup installs coq)"; exit 2; }
  if grep -nE '\b(Admitted|admit|Axiom|Axioms|Parameter|Parameters|Conjecture)\b' "$file"; then
    fail "uses Admitted/admit/Axiom/Parameter/Conjecture ($file)"
  fi
  n=$(grep -c 'Print Assumptions' "$file")
  [ "$n" -gt 0 ] || fail "$file has no 'Print Assumptions' for its theorems"
  tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
  cp "$file" "$tmp/"   # compile in a scratch folder: no .vo/.glob files in the source tree
  out=$(cd "$tmp" && timeout "$limit" coqc -q "$(basename "$file")" 2>&1); rc=$?
  echo "$out" | head -n 60
  [ "$rc" -eq 0 ] || fail "coqc exit status $rc"
  case "$out" in *"Axioms:"*) fail "Print Assumptions shows axioms" ;; esac
  closed=$(echo "$out" | grep -c 'Closed under the global context')
  [ "$closed" -eq "$n" ] || fail "$n Print Assumptions, only $closed closed under the global context"
  echo "PROVED: $(basename "$file") by coqc ($n theorems closed under the global context)"
}

case "${1:-}" in
  smt) [ $# -eq 3 ] || usage; run_smt "$2" "$3" ;;
  coq) [ $# -eq 2 ] || usage; run_coq "$2" ;;
  *) usage ;;
esac
