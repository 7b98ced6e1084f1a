# pack3d voxel CLI contract (issue #11 §2.2-2.4): exit codes, report keys, -o round trip through certify3d.
V="$FIX/pack3d_voxel"
expect_exit 0 pack3d voxel "$V/stones.json" --voxel 1/2 --occupancy open
expect_output_contains '"verdict": "all_placed"'
expect_output_contains '"feasible": true'
expect_output_contains '"no_deeper_anchor": true'
expect_output_contains '"id": 7'
FIRST="$OUT"
expect_exit 0 pack3d voxel "$V/stones.json" --voxel 1/2 --occupancy open
[ "$OUT" = "$FIRST" ]; check "pack3d voxel rerun byte-identical" $?
PACKED="$V/.packed_cli_test.json"
expect_exit 0 pack3d voxel "$V/stones.json" --voxel 0.25 --occupancy open --orientations all --quaternion 1,1,0,0 -o "$PACKED"
expect_exit 0 certify3d "$PACKED"
expect_output_contains '"verdict": "feasible"'
rm -f "$PACKED"
expect_exit 0 pack3d voxel "$V/stones.json" --voxel 1/2 --occupancy open --no-settle --order input
expect_output_contains '"settle": null'
# the closed model pads the faces lying on grid planes: the 2 x 2 tetrahedra no longer fit
expect_exit 1 pack3d voxel "$V/stones.json" --voxel 1/2
expect_output_contains '"verdict": "some_unplaced"'
expect_exit 1 pack3d voxel "$V/too_many.json" --voxel 1 --occupancy open
expect_output_contains '"verdict": "some_unplaced"'
expect_output_contains '"unplaced": ['
expect_exit 0 pack3d voxel "$V/mesh_container.json" --voxel 1/2
expect_output_contains '"container_blocked_voxels": 0'
expect_exit 3 pack3d voxel "$V/posed.json" --voxel 1
expect_output_contains '"code": "invalid_argument"'
expect_exit 3 pack3d voxel "$V/stones.json" --voxel 0
expect_exit 3 pack3d voxel "$V/stones.json" --voxel 1 --quaternion 1,2,3
expect_exit 2 pack3d voxel "$V/stones.json"
expect_exit 2 pack3d voxel "$V/stones.json" --voxel 1 --orientations sideways
expect_exit 4 pack3d voxel "$V/stones.json" --voxel 1/64 --time-limit 0.000001
expect_output_contains '"time_limit_hit": true'
expect_output_contains '"verdict": "undecided"'
