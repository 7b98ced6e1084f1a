# `packoracle nest` (issue #8): exit codes, documents certify reads back, determinism over --jobs.
NF="$FIX/nest"
NT=$(mktemp -d)
# oversubscribed sheet (Frahan schema): by hand 2x2 at (0,0), 1x1 at (2,0) and (2,1): U = 1, exit 1
expect_exit 1 nest "$NF/sheet_oversub.frahan.json" -o "$NT/o.json" --quiet
expect_output_contains '"utilization": "1"'
expect_output_contains '"reason": "no_fit"'
expect_output_contains '"verdict": "feasible"'
expect_exit 0 certify "$NT/o.json"
expect_output_contains '"verdict": "feasible"'
# bins (jagua BPP): three 2x2 squares need three 3x2 bins; the 1x1 joins bin 0: U = 13/18
expect_exit 0 nest "$NF/bins_small.json" -o "$NT/b.json" --jagua-out "$NT/b.sol.json" --quiet
expect_output_contains '"bins_used": 3'
expect_output_contains '"utilization": "13/18"'
expect_exit 0 certify "$NT/b.bin0.json"
expect_exit 0 certify "$NT/b.sol.json" --input-format jagua
expect_output_contains '"verdict": "feasible"'
# boundary mode (§1.6) on the same bins: by hand each 2x2 touches the rim along 6 in either corner
# of its 3x2 bin, the 1x1 along 3 at (2,0) or (2,1): still 3 bins, U = 13/18, certified feasible
expect_exit 0 nest "$NF/bins_small.json" --mode boundary -o "$NT/bb.json" --quiet
expect_output_contains '"mode": "boundary"'
expect_output_contains '"placed_by": "boundary"'
expect_output_contains '"utilization": "13/18"'
expect_exit 0 certify "$NT/bb.bin0.json"
expect_output_contains '"verdict": "feasible"'
# a strip has no closed rim: boundary mode is refused (exit 3), as is a negative kappa
expect_exit 3 nest "$NF/strip_small.json" --mode boundary -o "$NT/sb.json" --quiet
expect_output_contains '"code": "invalid_argument"'
expect_exit 3 nest "$NF/bins_small.json" --mode boundary --kappa -1 -o "$NT/bk.json" --quiet
# boundary --tolerance (docs/nest.md §9): the bar's top edge is recessed 1/10 between its feet. By
# hand: tau = 0.1 (read as 1/10, echoed) counts the recess, contact 9 at (0,8) passes kappa*per(B)
# = 51/20 + sqrt(17)/2 ~ 4.61: placed by boundary, certified; tau = 0.05: contact 3, bottom-left
expect_exit 0 nest "$NF/sheet_recess.frahan.json" --mode boundary --tolerance 0.1 -o "$NT/rt.json" --quiet
expect_output_contains '"tolerance": "1/10"'
expect_output_contains '"placed_by": "boundary"'
expect_output_contains '"boundary_placements": 1'
expect_exit 0 certify "$NT/rt.json"
expect_output_contains '"verdict": "feasible"'
expect_exit 0 nest "$NF/sheet_recess.frahan.json" --mode boundary --tolerance 0.05 --quiet
expect_output_contains '"tolerance": "1/20"'
expect_output_contains '"placed_by": "bottom-left"'
expect_output_contains '"boundary_fallbacks": 1'
# a negative tau, and --tolerance outside boundary mode: invalid_argument, exit 3
expect_exit 3 nest "$NF/sheet_recess.frahan.json" --mode boundary --tolerance -1/10 --quiet
expect_output_contains '"code": "invalid_argument"'
expect_exit 3 nest "$NF/sheet_recess.frahan.json" --tolerance 1/10 --quiet
expect_output_contains '"code": "invalid_argument"'
# strip (jagua SPP): layout, jagua solution and SVG; both documents certify feasible
expect_exit 0 nest "$NF/strip_small.json" -o "$NT/s.json" --jagua-out "$NT/s.sol.json" --svg "$NT/s.svg"
expect_stderr_contains 'placed, U'
expect_output_contains '"kind": "strip"'
expect_exit 0 certify "$NT/s.json"
expect_output_contains '"verdict": "feasible"'
expect_exit 0 certify "$NT/s.sol.json" --input-format jagua
expect_output_contains '"verdict": "feasible"'
[ -s "$NT/s.svg" ]; check "nest --svg writes a file" $?
# multi-start: byte-identical for --jobs 1 / 2 and on a rerun; shuffle seeds printed
expect_exit 0 nest "$NF/strip_small.json" --orders 6 --jobs 1 --quiet
J1="$OUT"
expect_stderr_contains 'shuffle with seed 2'
expect_exit 0 nest "$NF/strip_small.json" --orders 6 --jobs 2 --quiet
[ "$OUT" = "$J1" ]; check "nest --orders 6: --jobs 2 output equals --jobs 1" $?
expect_exit 0 nest "$NF/strip_small.json" --orders 6 --jobs 2 --quiet
[ "$OUT" = "$J1" ]; check "nest --orders 6: rerun is byte-identical" $?
# spacing: certified with exact squared distances
expect_exit 0 nest "$NF/strip_small.json" --spacing 1/4 --quiet
expect_output_contains '"spacing": "pass"'
# with margin 1/8 the 3x3 frame no longer fits the 3-high strip (3 + 1/4 > 3): exit 1
expect_exit 1 nest "$NF/strip_small.json" --spacing 1/4 --margin 1/8 --quiet
expect_output_contains '"margin": "pass"'
expect_output_contains '"reason": "no_fit"'
# a zero budget: nothing is tried, "complete": false, exit 4
expect_exit 4 nest "$NF/strip_small.json" --budget 0.000001 --quiet
expect_output_contains '"complete": false'
expect_output_contains '"reason": "not_tried"'
# bad input: typed error, exit 3; --jagua-out needs a jagua instance
expect_exit 3 nest "$NF/no_such_file.json"
expect_output_contains '"code": "io_error"'
expect_exit 3 nest "$NF/sheet_oversub.frahan.json" --jagua-out "$NT/x.json" --quiet
expect_output_contains '"code": "invalid_argument"'
rm -rf "$NT"
