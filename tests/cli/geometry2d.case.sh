# 2D kernel commands (issue #2, kernels 1–4): nfp, ifp, feasible — exit codes, exact output documents
# on small fixtures (tests/fixtures/cli2d/), determinism, stdin, --numbers, --svg, typed errors.
C2="$FIX/cli2d"
TMP2D=$(mktemp -d /tmp/packoracle_cli2d.XXXXXX)
compact() { printf '%s' "$OUT" | tr -d ' \n'; }
expect_compact() {  # the whole output document, whitespace removed
  [ "$(compact)" = "$1" ]; check "document is $1" $?
}
expect_compact_contains() { case "$(compact)" in *"$1"*) check "compact output has $1" 0;; *) check "compact output has $1" 1;; esac; }
expect_compact_lacks() { case "$(compact)" in *"$1"*) check "compact output lacks $1" 1;; *) check "compact output lacks $1" 0;; esac; }

# --- nfp: slot of exact width 0.3 -> crack on the slot's centre-line locus x = 3/10, y in [3/10, 9/10]
expect_exit 0 nfp "$C2/slot_fixed.json" "$C2/slot_moving.json"
expect_compact_contains '"cracks":{"edges":[[["3/10","3/10"],["3/10","9/10"]]],"points":[]}'
expect_compact_contains '"closure":{"faces":[{"outer":[["-3/10","-3/10"],'
expect_compact_contains '"holes":[]}],"edges":[],"points":[]}'
NFP1="$OUT"
run nfp "$C2/slot_fixed.json" "$C2/slot_moving.json"
[ "$OUT" = "$NFP1" ]; check "nfp output byte-identical on two runs" $?
# stdin for either input
run nfp - "$C2/slot_moving.json" < "$C2/slot_fixed.json"
[ "$RC" -eq 0 ] && [ "$OUT" = "$NFP1" ]; check "nfp FIXED from stdin" $?
run nfp "$C2/slot_fixed.json" - < "$C2/slot_moving.json"
[ "$RC" -eq 0 ] && [ "$OUT" = "$NFP1" ]; check "nfp MOVING from stdin" $?
expect_exit 3 nfp - - < "$C2/slot_moving.json"
expect_output_contains '"code": "invalid_argument"'
# -o writes the same document
expect_exit 0 nfp "$C2/slot_fixed.json" "$C2/slot_moving.json" -o "$TMP2D/nfp.json"
[ -z "$OUT" ] && [ "$(cat "$TMP2D/nfp.json")" = "$NFP1" ]; check "nfp -o FILE" $?
# binary32: 0.3f = 5033165/2^24, and 0.6f − 0.3f = 0.3f exactly, so the crack survives at x = 0.3f
expect_exit 0 nfp --numbers binary32 "$C2/slot_fixed.json" "$C2/slot_moving.json"
expect_compact_contains '"cracks":{"edges":[[["5033165/16777216","5033165/16777216"],["5033165/16777216","7549747/8388608"]]]'
# --svg draws inputs, closure and the crack
expect_exit 0 nfp "$C2/slot_fixed.json" "$C2/slot_moving.json" --svg "$TMP2D/nfp.svg"
[ "$OUT" = "$NFP1" ]; check "nfp --svg leaves the JSON unchanged" $?
grep -q 'fill-rule="evenodd"' "$TMP2D/nfp.svg" && grep -q 'crack (3/10, 3/10)–(3/10, 9/10)' "$TMP2D/nfp.svg"
check "nfp --svg has the closure and the crack segment" $?
# typed errors: FIXED is item 0, MOVING item 1
expect_exit 3 nfp "$FIX/shapes/bowtie.json" "$C2/slot_moving.json"
expect_output_contains '"code": "self_intersection"'
expect_output_contains '"item": 0'
expect_exit 3 nfp "$C2/slot_fixed.json" "$FIX/shapes/bowtie.json"
expect_output_contains '"code": "self_intersection"'
expect_output_contains '"item": 1'
expect_exit 3 nfp "$C2/slot_fixed.json" "$FIX/shapes/nan.json"
expect_output_contains '"code": "bad_number"'
expect_exit 3 nfp "$C2/bad_syntax.json" "$C2/slot_moving.json"
expect_output_contains '"code": "json_syntax"'
expect_exit 3 nfp "$C2/no_such_file.json" "$C2/slot_moving.json"
expect_output_contains '"code": "io_error"'
expect_exit 2 nfp "$C2/slot_fixed.json"
expect_exit 2 nfp --numbers binary16 "$C2/slot_fixed.json" "$C2/slot_moving.json"

# --- ifp: part equal to the (concave) sheet -> exactly one point
expect_exit 0 ifp "$C2/l_sheet.json" "$C2/l_part_translated.json"
expect_compact '{"ifp":{"faces":[],"edges":[],"points":[["-1","-2"]]}}'
# part exactly as wide as the L corridor's arms -> two segments
expect_exit 0 ifp "$C2/l_corridor_sheet.json" "$C2/unit_square.json"
expect_compact '{"ifp":{"faces":[],"edges":[[["0","0"],["0","2"]],[["0","0"],["2","0"]]],"points":[]}}'
IFP1="$OUT"
run ifp "$C2/l_corridor_sheet.json" "$C2/unit_square.json"
[ "$OUT" = "$IFP1" ]; check "ifp output byte-identical on two runs" $?
run ifp - "$C2/unit_square.json" < "$C2/l_corridor_sheet.json"
[ "$RC" -eq 0 ] && [ "$OUT" = "$IFP1" ]; check "ifp SHEET from stdin" $?
# concave counterexample: the exact IFP is empty (exit 1), the hull-vertex IFP is a 2D face (exit 0)
expect_exit 1 ifp "$C2/concave_hull_sheet.json" "$C2/concave_hull_bar.json"
expect_compact '{"ifp":{"faces":[],"edges":[],"points":[]}}'
EXACT_IFP="$OUT"
expect_exit 0 ifp --hull "$C2/concave_hull_sheet.json" "$C2/concave_hull_bar.json"
expect_compact_contains '{"ifp":{"faces":[{"outer":'
[ "$OUT" != "$EXACT_IFP" ]; check "ifp --hull differs from the exact IFP on a concave sheet" $?
# on a convex sheet with a convex part the two agree
run ifp "$C2/slot_moving.json" "$C2/slot_moving.json"; A="$OUT"
run ifp --hull "$C2/slot_moving.json" "$C2/slot_moving.json"
[ "$RC" -eq 0 ] && [ "$OUT" = "$A" ]; check "ifp --hull equals ifp for convex S and B" $?
expect_exit 0 ifp "$C2/l_corridor_sheet.json" "$C2/unit_square.json" --svg "$TMP2D/ifp.svg"
grep -q 'bottom-left (0, 0)' "$TMP2D/ifp.svg"; check "ifp --svg marks the bottom-left point" $?
expect_exit 1 ifp "$C2/concave_hull_sheet.json" "$C2/concave_hull_bar.json" --svg "$TMP2D/ifp_empty.svg"
grep -q 'EMPTY' "$TMP2D/ifp_empty.svg"; check "ifp --svg says when the IFP is empty" $?
# typed errors: SHEET is item -1, MOVING item 0
expect_exit 3 ifp "$FIX/shapes/bowtie.json" "$C2/unit_square.json"
expect_output_contains '"item": -1'
expect_exit 3 ifp "$C2/l_sheet.json" "$FIX/shapes/bowtie.json"
expect_output_contains '"item": 0'
expect_exit 3 ifp "$C2/l_sheet.json" "$FIX/shapes/unknown_key.json"
expect_output_contains '"code": "unknown_key"'

# --- feasible: exact-fit pocket -> F is one point, dimension 0, exact bottom-left
expect_exit 0 feasible "$C2/pocket_problem.json"
expect_compact '{"feasible":{"faces":[],"edges":[],"points":[["3/10","1/10"]]},"bottom_left":["3/10","1/10"],"bottom_left_double":[0.3,0.1],"dimension":0,"exact":true,"clearance":"0"}'
FEAS1="$OUT"
run feasible "$C2/pocket_problem.json"
[ "$OUT" = "$FEAS1" ]; check "feasible output byte-identical on two runs" $?
run feasible - < "$C2/pocket_problem.json"
[ "$RC" -eq 0 ] && [ "$OUT" = "$FEAS1" ]; check "feasible PROBLEM from stdin" $?
# the same file read as binary64: 0.7 − 0.3 < 0.4 in doubles, so the part no longer fits (exit 1)
expect_exit 1 feasible --numbers binary64 "$C2/pocket_problem.json"
expect_compact '{"feasible":{"faces":[],"edges":[],"points":[]},"bottom_left":null,"bottom_left_double":null,"dimension":null,"exact":true,"clearance":"0"}'
expect_exit 1 feasible "$C2/pocket_too_small_problem.json"
expect_compact_contains '"bottom_left":null,"bottom_left_double":null,"dimension":null'
# corridor of exact height -> a segment, dimension 1
expect_exit 0 feasible "$C2/corridor_problem.json"
expect_compact '{"feasible":{"faces":[],"edges":[[["0","0"],["3/2","0"]]],"points":[]},"bottom_left":["0","0"],"bottom_left_double":[0.0,0.0],"dimension":1,"exact":true,"clearance":"0"}'
# ring corridor around a sheet hole of exactly the part's width -> the four sides of a square
expect_exit 0 feasible "$C2/ring_corridor_problem.json"
expect_compact '{"feasible":{"faces":[],"edges":[[["0","0"],["0","3"]],[["0","0"],["3","0"]],[["0","3"],["3","3"]],[["3","0"],["3","3"]]],"points":[]},"bottom_left":["0","0"],"bottom_left_double":[0.0,0.0],"dimension":1,"exact":true,"clearance":"0"}'
# wider ring -> one face with a hole, dimension 2 ("obstacles" omitted = none)
expect_exit 0 feasible "$C2/ring_face_problem.json"
expect_compact_contains '"faces":[{"outer":[["0","0"],["7/2","0"],["7/2","7/2"],["0","7/2"]],"holes":[[["1/2","1/2"],'
expect_compact_contains '"bottom_left":["0","0"],"bottom_left_double":[0.0,0.0],"dimension":2,'
# clearance 1/2 is echoed; the part keeps 1/2 from the sheet boundary and from the obstacle
expect_exit 0 feasible "$C2/clearance_problem.json"
expect_compact_contains '"bottom_left":["3/2","1/2"],"bottom_left_double":[1.5,0.5],"dimension":2,'
expect_compact_contains '"clearance":"1/2"}'
# clearance 1 on a diamond sheet (issue #14 item 4): the octagon's F' is empty, but a placement
# exists (d² ≥ 2 by hand): a finer circumscribed polygon finds it -> exit 0, exact false (was exit 1)
expect_exit 0 feasible "$FIX/nest2d/feasible_diamond_clearance.json"
expect_compact_contains '"dimension":2,"exact":false,"clearance":"1"}'
expect_compact_lacks '"verdict"'
# d² < 2: emptiness proven by the inscribed polygon -> exit 1, exact true
expect_exit 1 feasible "$FIX/nest2d/feasible_diamond_clearance_empty.json"
expect_compact '{"feasible":{"faces":[],"edges":[],"points":[]},"bottom_left":null,"bottom_left_double":null,"dimension":null,"exact":true,"clearance":"1"}'
# d − √2 ≈ 4e-40: neither found nor disproven -> undecided, exit 4, never "cannot be placed"
expect_exit 4 feasible "$FIX/nest2d/feasible_diamond_clearance_undecided.json"
expect_compact_contains '"exact":false,"clearance":"1","verdict":"undecided","reason":"clearance1:'
expect_compact_contains 'emptinessisnotproven"}'
# pocket with a diagonal chamfer: F_σ = {(1,1)} exactly, found by the exact vertex check (was exit 1)
expect_exit 0 feasible "$FIX/nest2d/feasible_chamfer_pocket_clearance.json"
expect_compact '{"feasible":{"faces":[],"edges":[],"points":[["1","1"]]},"bottom_left":["1","1"],"bottom_left_double":[1.0,1.0],"dimension":0,"exact":false,"clearance":"1"}'
expect_exit 4 feasible "$FIX/nest2d/feasible_diamond_clearance_undecided.json" --svg "$TMP2D/undecided.svg"
grep -q 'UNDECIDED' "$TMP2D/undecided.svg"; check "feasible --svg says undecided" $?
expect_exit 0 feasible "$C2/pocket_problem.json" --svg "$TMP2D/feasible.svg"
grep -q 'bottom-left (3/10, 1/10)' "$TMP2D/feasible.svg" && grep -q 'id="layer-obstacles"' "$TMP2D/feasible.svg"
check "feasible --svg marks the bottom-left point and draws the obstacles" $?
run feasible "$C2/pocket_problem.json" --svg "$TMP2D/feasible2.svg"
cmp -s "$TMP2D/feasible.svg" "$TMP2D/feasible2.svg"; check "feasible --svg byte-identical on two runs" $?
# typed errors: sheet item -1, obstacles 0..n-1, moving n
expect_exit 3 feasible "$C2/bad_unknown_key_problem.json"
expect_output_contains '"code": "unknown_key"'
expect_output_contains "unknown key 'spacing'"
expect_exit 3 feasible "$C2/bad_obstacle_problem.json"
expect_output_contains '"code": "self_intersection"'
expect_output_contains '"item": 1'
expect_exit 3 feasible "$C2/bad_sheet_problem.json"
expect_output_contains '"code": "zero_area"'
expect_output_contains '"item": -1'
expect_exit 3 feasible "$C2/bad_moving_problem.json"
expect_output_contains '"code": "hole_outside"'
expect_output_contains '"item": 2'
expect_exit 3 feasible "$C2/bad_clearance_problem.json"
expect_output_contains '"code": "invalid_argument"'
expect_exit 3 feasible "$C2/bad_missing_moving_problem.json"
expect_output_contains '"code": "missing_key"'
expect_exit 3 feasible - <<< '{"sheet": {"outer": [[0,0],[1,0],[1,1],[0,1]]}, "obstacles": {}, "moving": {"outer": [[0,0],[1,0],[1,1],[0,1]]}}'
expect_output_contains '"code": "wrong_type"'
expect_exit 3 feasible - <<< '{"sheet": {"outer": [[0,0],[1,0],[1,"nan"],[0,1]]}, "moving": {"outer": [[0,0],[1,0],[1,1],[0,1]]}}'
expect_output_contains '"code": "bad_number"'
expect_output_contains '"item": -1'
expect_output_contains '"vertex": 2'
expect_output_contains 'sheet.outer[2][1]'
expect_exit 3 feasible "$C2/pocket_problem.json" --svg -
expect_output_contains '"code": "invalid_argument"'
expect_exit 0 feasible "$C2/pocket_problem.json" --svg - -o "$TMP2D/f.json"
expect_output_contains '<svg '
expect_exit 2 feasible

# issue #14 item 7: needle holes and obstacles of width 1e-700. contains(S, B+p) takes an interior
# point of every hole of S; the former nudge gave up after 2000 halvings (2^-2000 ~ 1e-602), so the
# IFP's vertex check and the feasible set's membership tests would end in exit 70.
# IFP hole by hand: the needle hole (40,0),(50,0),(60,h) ⊕ [−1,0]² = (39,−1),(39,0),(59,h),(60,h),(60,h−1),(50,−1).
expect_exit 0 ifp "$C2/needle_hole_sheet.json" "$C2/unit_square.json"
expect_compact_contains '"outer":[["0","-10"],["99","-10"],["99","99"],["0","99"]],"holes":[[["39","-1"],["39","0"],["59","1/1'
expect_exit 0 ifp "$C2/needle_hole_sheet.json" "$C2/needle.json"
expect_exit 0 feasible "$C2/needle_problem.json"
expect_compact_contains '"bottom_left":["0","-10"]'
expect_compact_contains '"dimension":2,"exact":true'
# guards (no hole, no cap on these paths): NFPs of needles
expect_exit 0 nfp "$C2/needle.json" "$C2/needle.json"
expect_exit 0 nfp "$C2/unit_square.json" "$C2/needle.json"

rm -rf "$TMP2D"
