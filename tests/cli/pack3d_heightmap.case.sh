# pack3d heightmap CLI contract (issue #11 §2.1): exit codes, report keys, -o scene certified again.
P="$FIX/pack3d"
PACKED="$P/.packed_cli_test.json"
expect_exit 0 pack3d heightmap "$P/tetra_slab.json" --pitch 1 -o "$PACKED"
expect_output_contains '"profile": "exact"'
expect_output_contains '"seed": 1'
expect_output_contains '"rest_height": "2"'
expect_output_contains '"verdict": "feasible"'
expect_output_contains '"rho_honest": "59/192"'
expect_exit 0 certify3d "$PACKED"
expect_output_contains '"verdict": "feasible"'
# --sampled: the slab sinks into the tetrahedron (hand-derived overlap 4/81, tests/geom3d)
expect_exit 1 pack3d heightmap "$P/tetra_slab.json" --pitch 1 --sampled -o "$PACKED"
expect_output_contains '"profile": "sampled"'
expect_output_contains '"rest_height": "4/3"'
expect_output_contains '"overlap_volume": "4/81"'
expect_output_contains '"verdict": "infeasible"'
expect_exit 1 certify3d "$PACKED"
rm -f "$PACKED"
# four unit cubes fill the 2x2x1 box, the fifth has no room (exit 1, listed); seed echoed
expect_exit 1 pack3d heightmap "$P/cubes5.json" --pitch 1/2 --seed 42 --orientations all
expect_output_contains '"unplaced": [
    "e"
  ]'
expect_output_contains '"seed": 42'
# rerun byte-identical
A=$("$BIN" pack3d heightmap "$P/cubes5.json" --pitch 1/2 --seed 42 --wc 0 2>/dev/null)
B=$("$BIN" pack3d heightmap "$P/cubes5.json" --pitch 1/2 --seed 42 --wc 0 2>/dev/null)
[ "$A" = "$B" ]; check "pack3d heightmap rerun identical" $?
# time limit: undecided, every stone untried, the (empty) scene still written
expect_exit 4 pack3d heightmap "$P/cubes5.json" --pitch 1 --time-limit 0.000000001
expect_output_contains '"complete": false'
expect_output_contains '"untried"'
# invalid input
expect_exit 3 pack3d heightmap "$P/cubes5.json" --pitch 0
expect_output_contains '"code": "invalid_argument"'
expect_exit 3 pack3d heightmap "$P/cubes5.json" --pitch 1 --quaternion 1,2,3
expect_exit 3 pack3d heightmap "$P/cubes5.json" --pitch 1 --quaternion 0,0,0,0
expect_exit 3 pack3d heightmap "$P/cubes5.json" --pitch 1 --wh -1
expect_exit 3 pack3d heightmap "$P/mesh_container.json" --pitch 1
expect_exit 2 pack3d heightmap "$P/cubes5.json"
expect_exit 2 pack3d heightmap "$P/cubes5.json" --pitch 1 --orientations diagonal
