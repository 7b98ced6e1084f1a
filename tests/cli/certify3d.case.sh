# certify3d CLI contract (issue #4 part B): exit codes, exact output keys, jobs determinism.
S="$FIX/scene3d"
expect_exit 0 certify3d "$S/touching.json"
expect_output_contains '"verdict": "feasible"'
expect_output_contains '"relation": "touching"'
expect_exit 1 certify3d "$S/overlap.json"
expect_output_contains '"verdict": "infeasible"'
expect_output_contains '"intersection_volume": "1/3"'
expect_exit 0 certify3d "$S/tetra_edge.json"
expect_output_contains '"drop_distance": "1/7"'
expect_output_contains '"drop_event": "edge-edge"'
expect_output_contains '"rho_honest": "7/45"'
expect_exit 1 certify3d "$S/not_rigid.json"
expect_output_contains '"status": "not_rigid"'
expect_output_contains '"orthonormality_deviation": "163871/25000000000000"'
expect_exit 3 certify3d "$S/unknown_key.json"
expect_output_contains '"code": "unknown_key"'
# issue #14: a reflection pose is a typed error; a stone with one component outside a mesh container
expect_exit 3 certify3d "$S/reflection.json"
expect_output_contains '"code": "invalid_argument"'
expect_exit 1 certify3d "$S/two_components_container.json"
expect_output_contains '"inside": false'
# issue #14 item 7: a 1e-30 overlap of gridded cubes is decided with a witness (was exit 70)
expect_exit 1 certify3d "$S/tiny_overlap.json"
expect_output_contains '"intersection_volume": "1/1875000000000000000000000000000"'
expect_exit 2 certify3d "$S/stack.json" --format xml
expect_exit 0 certify3d "$S/stack.json" --format text
expect_output_contains 'stone top: valid volume=1 (1) inside drop=3/2 (vertex-face base)'
run certify3d "$S/stack.json" --jobs 1; ONE="$OUT"
run certify3d "$S/stack.json" --jobs 2; [ "$OUT" = "$ONE" ]; check "certify3d --jobs 2 output identical to --jobs 1" $?
run certify3d "$S/overlap.json" --jobs 1; ONE="$OUT"
run certify3d "$S/overlap.json" --jobs 3; [ "$OUT" = "$ONE" ]; check "certify3d --jobs 3 output identical (overlap)" $?
expect_exit 0 certify3d --numbers binary64 "$S/tetra_edge.json"
expect_output_contains '"numbers": "binary64"'
