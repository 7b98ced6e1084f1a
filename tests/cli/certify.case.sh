# `packoracle certify` (issue #3): exit codes, exact output values, formats, batch determinism.
CF="$FIX/certify2d"
expect_exit 0 certify "$CF/mini.solution.json"
expect_output_contains '"verdict": "feasible"'
expect_output_contains '"density": "25/62"'
expect_output_contains '"agrees_to_digits_given": true'
expect_exit 1 certify "$CF/mini_overlap.solution.json"
expect_output_contains '"kind": "overlap"'
expect_output_contains '"area": "1/20"'
expect_output_contains '"area_outside": "1/20"'
expect_exit 1 certify "$CF/mini_overlap.solution.json" --numbers binary32
expect_exit 0 certify "$CF/mini.solution.json" --instance "$CF/mini.instance.json" --input-format jagua
expect_exit 0 certify "$CF/own_feasible.json"
expect_output_contains '"touching_pairs": 2'
expect_exit 1 certify "$CF/own_feasible.json" --touching forbidden
expect_output_contains '"kind": "touching"'
expect_exit 1 certify "$CF/own_feasible.json" --spacing 1/2
expect_output_contains '"kind": "clearance"'
expect_exit 1 certify "$CF/own_feasible.json" --margin 0.5
expect_output_contains '"kind": "margin"'
expect_exit 1 certify "$CF/own_overlap.json" --format text
expect_output_contains 'verdict: infeasible'
expect_output_contains 'in_hole item 2'
expect_exit 4 certify "$CF/own_rotated_touch.json"
expect_output_contains '"check": "overlap"'
expect_exit 1 certify "$CF/own_ulp.json"
expect_output_contains '"area": "1/9007199254740992"'
expect_exit 0 certify "$CF/own_ulp.json" --numbers binary32
expect_exit 1 certify "$CF/frahan_mini.json"
expect_output_contains '"layout": "bad"'
expect_output_contains '"layout": "good"'
expect_exit 0 certify "$CF/frahan_mini.json" --layout good
expect_output_contains '"util_stock_pct"'
expect_exit 3 certify "$CF/frahan_mini.json" --layout nosuch
expect_exit 3 certify "$FIX/shapes/bowtie.json"
expect_exit 3 certify "$CF/does_not_exist.json"
expect_exit 2 certify "$CF/own_overlap.json" --touching sometimes
SVG_OUT=$(mktemp /tmp/packoracle_cert_XXXXXX.svg)
expect_exit 1 certify "$CF/own_overlap.json" --svg "$SVG_OUT"
grep -q '<svg' "$SVG_OUT"; check "svg written" $?
rm -f "$SVG_OUT"
# batch: JSON Lines in input order, byte-identical for any --jobs
B1=$(mktemp /tmp/packoracle_cert_XXXXXX.jsonl); B3=$(mktemp /tmp/packoracle_cert_XXXXXX.jsonl)
expect_exit 1 certify --batch "$CF/batch.txt" --jobs 1 -o "$B1"
expect_stderr_contains '[6/6]'
expect_exit 1 certify --batch "$CF/batch.txt" --jobs 3 -o "$B3"
cmp -s "$B1" "$B3"; check "batch --jobs 3 output byte-identical to --jobs 1" $?
[ "$(wc -l < "$B1")" -eq 7 ]; check "batch: one line per layout (7)" $?
head -1 "$B1" | grep -q '"file":"mini.solution.json","verdict":"feasible"'; check "batch: first line is the first input" $?
rm -f "$B1" "$B3"
expect_exit 0 certify "$CF/bpp_mini.solution.json"
expect_output_contains '"format": "jagua-bpp"'
expect_exit 1 certify "$CF/bpp_mini_bad.solution.json"
expect_output_contains '"kind": "quality_zone"'
expect_output_contains '"kind": "stock"'
# --emit-smt (issue #5 writer): unsat certifies feasibility, sat refutes it (checked with z3 when present)
SMT_OUT=$(mktemp /tmp/packoracle_cert_XXXXXX.smt2)
expect_exit 0 certify "$CF/own_feasible.json" --emit-smt "$SMT_OUT"
grep -q 'check-sat' "$SMT_OUT"; check "smt written" $?
if command -v z3 >/dev/null 2>&1; then
  [ "$(timeout 120 z3 "$SMT_OUT" | head -1)" = "unsat" ]; check "z3: feasible layout is unsat" $?
  expect_exit 1 certify "$CF/own_overlap.json" --emit-smt "$SMT_OUT"
  [ "$(timeout 120 z3 "$SMT_OUT" | head -1)" = "sat" ]; check "z3: overlapping layout is sat" $?
fi
expect_exit 3 certify "$CF/own_rotated_touch.json" --emit-smt "$SMT_OUT"
rm -f "$SMT_OUT"
# invalid input: typed errors, exit 3, never a crash
expect_exit 3 certify "$CF/bad_translation.json"
expect_output_contains '"code": "wrong_type"'
expect_exit 3 certify "$CF/bad_item_id.solution.json"
expect_output_contains '"code": "invalid_argument"'
expect_exit 3 certify "$CF/bad_type.solution.json"
expect_output_contains '"code": "wrong_type"'
# issue #14 item 1: at --mpfr-bits 64 the enclosure cannot decide these (the former radius gave
# the opposite verdicts: infeasible resp. feasible); at 256 bits the true verdicts
expect_exit 4 certify "$CF/rot64_gap_above.json" --mpfr-bits 64
expect_output_contains '"check": "overlap"'
expect_exit 4 certify "$CF/rot64_overlap_below.json" --mpfr-bits 64
expect_exit 0 certify "$CF/rot64_gap_above.json"
expect_exit 1 certify "$CF/rot64_overlap_below.json"
expect_output_contains '"area_enclosure": {'
expect_output_contains '"max_overlap_area": null'
expect_exit 1 certify "$CF/rot64_overlap_below.json" --format text
expect_output_contains 'area in ['
# issue #14 item 7: a needle of area 5e-700 outside the strip (exit 70 before)
expect_exit 1 certify "$CF/needle_outside.json"
expect_output_contains '"kind": "outside_container"'
# the same needle rotated by 30 degrees: 1e-700 thin, far below the rotation band (1e-75), so
# no point provably inside the true item exists: undecided (exit 70 before)
expect_exit 4 certify "$CF/rotated_needle_outside.json"
expect_output_contains '"check": "containment"'
# issue #14 item 7, CLI regressions for the exact witnesses (the former nudge gave up after 2000
# halvings, 2^-2000 ~ 1e-602, wider than these 1e-700 slivers: exit 70 "... witness not found").
# Two exact needles of area 5e-700 shifted by (1, 0): overlap area 81·1e-700/20 by hand
# (height h(x−1)/20 − max(0, h(x−10)/10) integrated over x in [1, 19]).
expect_exit 1 certify "$CF/sliver_overlap.json"
expect_output_contains '"kind": "overlap"'
expect_output_contains "\"area\": \"81/2$(printf '0%.0s' $(seq 1 701))\""
# the same needle twice, both rotated 30°: thinner than the rotation band, so undecided (never 70)
expect_exit 4 certify "$CF/rotated_sliver_overlap.json"
expect_output_contains '"check": "overlap"'
# reported bug: a 30°-rotated needle (translation (1,2)) inside an exact 100×100 plate gave exit 70
# "interiors_overlap: boundary witness not found"; the truth is an overlap, undecided is allowed
expect_exit 4 certify "$CF/rotated_needle_on_plate.json"
expect_output_contains '"check": "overlap"'
expect_output_contains '"item_ids": [
        "plate",
        "needle"
      ]'
# issue #14: --emit-smt refuses what it cannot encode (usage error, exit 2)
SMT_OUT=$(mktemp /tmp/packoracle_cert_XXXXXX.smt2)
expect_exit 2 certify "$CF/own_feasible.json" --emit-smt "$SMT_OUT" --spacing 1/2
expect_stderr_contains 'does not encode --spacing, --margin or --touching forbidden'
expect_exit 2 certify "$CF/own_feasible.json" --emit-smt "$SMT_OUT" --margin 0.5
expect_stderr_contains 'does not encode'
expect_exit 2 certify "$CF/own_feasible.json" --emit-smt "$SMT_OUT" --touching forbidden
expect_stderr_contains 'does not encode'
# demand and quality zones are encoded: unsat agrees with the verdict
if command -v z3 >/dev/null 2>&1; then
  expect_exit 1 certify "$CF/smt_demand_missing.json" --emit-smt "$SMT_OUT"
  [ "$(timeout 120 z3 "$SMT_OUT" | head -1)" = "sat" ]; check "z3: missing demand is sat" $?
  expect_exit 1 certify "$CF/smt_zone_bad.json" --emit-smt "$SMT_OUT"
  [ "$(timeout 120 z3 "$SMT_OUT" | head -1)" = "sat" ]; check "z3: forbidden zone overlap is sat" $?
  expect_exit 0 certify "$CF/smt_zone_ok.json" --emit-smt "$SMT_OUT"
  [ "$(timeout 120 z3 "$SMT_OUT" | head -1)" = "unsat" ]; check "z3: allowed zone is unsat" $?
fi
rm -f "$SMT_OUT"
