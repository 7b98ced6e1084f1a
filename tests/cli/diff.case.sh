# `diff nfp | ifp` (issue #8): exit codes 0 equal / 1 different / 3 bad input, exact documents.
CD="$FIX/diff"
DIFF_TMPD=$(mktemp -d /tmp/packoracle_clidiff.XXXXXX)  # not TMPD: determinism.sh sources this file
dcompact() { printf '%s' "$OUT" | tr -d ' \n'; }
dcontains() { case "$(dcompact)" in *"$1"*) check "compact output has $1" 0;; *) check "compact output has $1" 1;; esac; }

# the exact NFP (packoracle's own nfp document) against itself: equal, exit 0
run nfp "$CD/u_slot.json" "$CD/unit_square.json" -o "$DIFF_TMPD/n.json"
expect_exit 0 diff nfp "$CD/u_slot.json" "$CD/unit_square.json" "$DIFF_TMPD/n.json"
dcontains '"equal":true'
dcontains '"lost":{"edges":[],"points":[]}'
# the closure without its crack: false-blocked edge (1,1)-(1,3), lost, witness on it
expect_exit 1 diff nfp "$CD/u_slot.json" "$CD/unit_square.json" "$CD/u_slot_closure_only.json"
dcontains '"false_blocked":{"region":{"faces":[],"edges":[[["1","1"],["1","3"]]],"points":[]},"area":"0","area_double":0.0,"witness":["1","2"]}'
dcontains '"lost":{"edges":[[["1","1"],["1","3"]]],"points":[]}'
D1="$OUT"
run diff nfp "$CD/u_slot.json" "$CD/unit_square.json" "$CD/u_slot_closure_only.json"
[ "$OUT" = "$D1" ]; check "diff nfp byte-identical on two runs" $?
# a shrunk candidate: false-free area 4 - 1.8^2 = 19/25, overlap point given
expect_exit 1 diff nfp "$CD/unit_square.json" "$CD/unit_square.json" "$CD/square_nfp_shrunk.json"
dcontains '"area":"19/25","area_double":0.76'
dcontains '"overlap_point":["'
# two halves: the seam is false-free (a segment, area 0); --closed forbids it
expect_exit 1 diff nfp "$CD/unit_square.json" "$CD/unit_square.json" "$CD/square_nfp_halves.json"
dcontains '"false_free":{"region":{"faces":[],"edges":[[["0","-1"],["0","1"]]],"points":[]},"area":"0"'
# --closed: the seam is forbidden (no false-free), the boundary of [-1,1]^2 becomes false-blocked
expect_exit 1 diff nfp "$CD/unit_square.json" "$CD/unit_square.json" "$CD/square_nfp_halves.json" --closed --numbers binary64
dcontains '"false_free":{"region":{"faces":[],"edges":[],"points":[]},"area":"0"'
dcontains '"interpretation":"closed"'
# --against clipper1 at grid 1 on integer squares: exact
expect_exit 0 diff nfp "$CD/unit_square.json" "$CD/unit_square.json" --against clipper1 --grid 1
dcontains '"against":{"backend":"clipper1","grid":"1"}'
# ...but Clipper has no cracks: the slot's crack is lost
expect_exit 1 diff nfp "$CD/u_slot.json" "$CD/unit_square.json" --against clipper1 --grid 1000
dcontains '"lost":{"edges":[[["1","1"],["1","3"]]],"points":[]}'
# hull IFP on the L sheet: the false-free pentagon of area 14
expect_exit 1 diff ifp "$CD/l_sheet.json" "$CD/triangle6.json" --hull
dcontains '"false_free":{"region":{"faces":[{"outer":[["2","0"],["4","0"],["4","4"],["0","4"],["0","2"]],"holes":[]}],"edges":[],"points":[]},"area":"14"'
dcontains '"outside_point":["'
run ifp "$CD/l_sheet.json" "$CD/triangle6.json" -o "$DIFF_TMPD/i.json"
expect_exit 0 diff ifp "$CD/l_sheet.json" "$CD/triangle6.json" "$DIFF_TMPD/i.json"
# usage and input errors
expect_exit 3 diff nfp "$CD/u_slot.json" "$CD/unit_square.json"
expect_output_contains '"code": "invalid_argument"'
expect_exit 3 diff nfp "$CD/u_slot.json" "$CD/unit_square.json" "$CD/bad_syntax.json"
expect_output_contains '"code": "json_syntax"'
expect_exit 3 diff nfp "$CD/u_slot.json" "$CD/unit_square.json" --against clipper1 --grid 0
expect_exit 3 diff nfp "$CD/big_square.json" "$CD/unit_square.json" --against clipper1 --grid 1e15
expect_output_contains 'Clipper1'
expect_exit 2 diff nfp "$CD/u_slot.json" "$CD/unit_square.json" --against clipper2
rm -rf "$DIFF_TMPD"
# diff layout: hand-derived steps (test_diff.cpp): p* = (1,0) at step 1, displacement (2,2); step 2
# overlaps part 1 by 1/2 at distance² 1/4 from F; the exact rule reaches U = 3/100
expect_exit 1 diff layout "$FIX/diff/layout_three_squares.json"
dcontains '"steps_outside_feasible":1,"steps_not_bottom_left":2'
dcontains '"utilization":"3/100"'
dcontains '"overlaps":[1],"overlap_area":"1/2"'
dcontains '"distance2_to_feasible":"1/4"'
dcontains '"displacement":["2","2"]'
expect_exit 1 diff layout "$FIX/diff/layout_three_squares.json" --format text
expect_output_contains 'step 1 at (3, 2): in F (dimension 2); p* = (1, 0) (dimension 2), displacement (2, 2)'
# part-in-part: the filler placed exactly in the host's hole is in F as an isolated point (dimension 0)
expect_exit 1 diff layout "$FIX/certify2d/own_feasible.json" --format text
expect_output_contains 'step 1 at (5, 5): in F (dimension 0); p* = (26, 0) (dimension 1), displacement (-21, 5)'
# 26 + 16 = 42 = the strip width: the last filler's F is the exact-width segment {26}×[0,14]
expect_output_contains 'step 2 at (26, 0): in F (dimension 1); bottom-left'
# --svg-dir: one well-formed SVG per step
SVGD=$(mktemp -d /tmp/packoracle_clidiff_svg.XXXXXX)
expect_exit 1 diff layout "$FIX/diff/layout_three_squares.json" --svg-dir "$SVGD" -o /dev/null
[ "$(ls "$SVGD"/*_step*.svg | wc -l)" -eq 3 ] && /usr/bin/python3 -c "import sys,xml.dom.minidom; [xml.dom.minidom.parse(f) for f in sys.argv[1:]]" "$SVGD"/*.svg
check "diff layout --svg-dir writes 3 well-formed SVGs" $?
rm -rf "$SVGD"
