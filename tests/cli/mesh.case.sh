# 3D mesh commands (issue #4, part A): mesh-check, proxy-check, heightmap-check.
G="$FIX/geom3d"
expect_exit 0 mesh-check "$G/cube.obj"
expect_output_contains '"valid": true'
expect_output_contains '"volume": "1"'
expect_output_contains '"genus": 0'
expect_output_contains '"1/2"'
expect_exit 0 mesh-check --format text "$G/tetra.stl"
expect_output_contains 'volume: 1/6'
expect_exit 0 mesh-check "$G/tetra.ply"
expect_exit 0 mesh-check "$G/tetra.off"
expect_exit 0 mesh-check "$G/cube_forms.obj"
expect_output_contains '"volume": "1/1000"'
expect_exit 0 mesh-check --numbers binary64 "$G/cube_forms.obj"
expect_output_contains '"numbers": "binary64"'
expect_exit 3 mesh-check "$G/cube_inverted.obj"
expect_output_contains '"valid": false'
expect_output_contains '"code": "mesh_inward_orientation"'
expect_exit 3 mesh-check "$G/open_box.obj"
expect_output_contains '"code": "mesh_open"'
expect_output_contains 'boundary edge (4, 5)'
expect_output_contains '"item": 3'
expect_exit 3 mesh-check "$G/two_cubes_edge.obj"
expect_output_contains '"code": "mesh_non_manifold"'
expect_exit 3 mesh-check "$G/two_cubes_overlap.obj"
expect_output_contains '"code": "mesh_self_intersection"'
expect_exit 3 mesh-check "$G/cube_degenerate.obj"
expect_output_contains '"code": "mesh_degenerate_face"'
expect_exit 0 mesh-check "$G/cube_unused_vertex.obj"
expect_output_contains '"unused_vertices": 1'
expect_exit 3 mesh-check --require-simple "$G/cube_unused_vertex.obj"
expect_output_contains '"code": "mesh_unused_vertices"'
expect_exit 0 mesh-check "$G/cube_with_cavity.obj"
expect_output_contains '"cavities": 1'
expect_output_contains '"volume": "26"'
expect_exit 3 mesh-check --require-simple "$G/two_cubes_apart.obj"
expect_output_contains '"code": "mesh_multiple_components"'
expect_exit 3 mesh-check "$G/bad_index.obj"
expect_output_contains '"code": "mesh_syntax"'
expect_output_contains 'bad_index.obj:5:'
expect_exit 3 mesh-check "$G/bad_number.obj"
expect_output_contains '"code": "bad_number"'
expect_exit 2 mesh-check
expect_exit 2 mesh-check --format yaml "$G/cube.obj"
# binary STL / PLY (issue #14): a binary header starting with "solid", exact binary32 values
expect_exit 0 mesh-check "$G/tetra_bin_solid.stl"
expect_output_contains '"volume": "13421773/805306368"'
expect_exit 0 mesh-check "$G/tetra_le_float.ply"
expect_output_contains '"volume": "13421773/805306368"'
expect_exit 0 mesh-check "$G/tetra_be_double.ply"
expect_output_contains '"volume": "3602879701896397/216172782113783808"'
expect_exit 3 mesh-check "$G/tetra_bin_truncated.stl"
expect_output_contains '"code": "mesh_syntax"'
expect_exit 3 mesh-check "$G/tetra_le_huge_count.ply"
expect_output_contains 'more than the file holds'
expect_exit 3 mesh-check "$G/tetra_le_huge_list.ply"
# proxy-check: missed 1/4 of the cube, false volume of a protruding piece, a non-convex piece
expect_exit 1 proxy-check "$G/proxy_cube2.obj" --pieces "$G/proxy_piece_a.obj" "$G/proxy_piece_b.obj"
expect_output_contains '"missed_volume": "2"'
expect_output_contains '"verdict": "unsafe"'
expect_exit 0 proxy-check "$G/proxy_cube2.obj" --pieces "$G/proxy_piece_a.obj" "$G/proxy_piece_b.obj" "$G/proxy_piece_c.obj"
expect_output_contains '"false_volume": "2"'
expect_output_contains '"verdict": "conservative"'
expect_exit 1 proxy-check "$G/proxy_cube2.obj" --pieces "$G/proxy_piece_l.obj"
expect_output_contains '"convex": false'
expect_output_contains '"hull_volume": "7"'
expect_exit 3 proxy-check "$G/proxy_cube2.obj" --pieces "$G/open_box.obj"
# issue #14 item 8: the stone's own hull is a definite answer (conservative, false = 64 − 190/3)
expect_exit 0 proxy-check "$G/dented_cube.obj" --pieces "$G/cube4.obj"
expect_output_contains '"verdict": "conservative"'
expect_output_contains '"missed_volume": "0"'
expect_output_contains '"false_volume": "2/3"'
# overlapping pieces: union 21/2, missed 1/2, false 3 (hand-derived in tests/geom3d/test_proxy.cpp)
expect_exit 1 proxy-check "$G/proxy_cube2.obj" --pieces "$G/proxy_overlap_p1.obj" "$G/proxy_overlap_p2.obj" "$G/proxy_overlap_p3.obj"
expect_output_contains '"union_volume": "21/2"'
expect_output_contains '"missed_volume": "1/2"'
expect_output_contains '"false_volume": "3"'
# pieces touching along an edge only: decided (union 4, missed 4), not resource_limit
expect_exit 1 proxy-check "$G/proxy_cube2.obj" --pieces "$G/proxy_edge_p1.obj" "$G/proxy_edge_p2.obj"
expect_output_contains '"missed_volume": "4"'
expect_exit 2 proxy-check "$G/proxy_cube2.obj"
# heightmap-check: exact deficits of the sampled profile
expect_exit 0 heightmap-check "$G/cube.obj" --pitch 1/2
expect_output_contains '"verdict": "conservative"'
expect_exit 1 heightmap-check "$G/tetra4.obj" --pitch 1 --svg /tmp/packoracle_cli_hm.$$.svg
expect_output_contains '"non_conservative": 12'
expect_output_contains '"worst_deficit": "1"'
expect_output_contains '"deficit": "2/3"'
[ -s /tmp/packoracle_cli_hm.$$.svg ]; check "heightmap svg written" $?
rm -f /tmp/packoracle_cli_hm.$$.svg
expect_exit 1 heightmap-check "$G/tetra4.obj" --pitch 1 --pose '{"quaternion": [0, 1, 0, 0], "translation": [0, 0, 0.5]}'
expect_output_contains '"kind": "bottom"'
expect_output_contains '"rigid": "rigid"'
expect_exit 1 heightmap-check "$G/tetra4.obj" --pitch 1 --pose '{"matrix": [[1,0,0],[0,1,0],[0,0,1.01]]}'
expect_output_contains '"rigid": "not_rigid"'
expect_exit 3 heightmap-check "$G/tetra4.obj" --pitch 0
expect_exit 3 heightmap-check "$G/open_box.obj" --pitch 1
expect_output_contains '"code": "mesh_open"'
expect_exit 3 heightmap-check "$G/tetra4.obj" --pitch 1 --pose '{"quaternion": [0,0,0,0]}'
# a pose matrix with det < 0 is a reflection, not a rigid motion (issue #14): exit 3 as in scenes
expect_exit 3 heightmap-check "$G/tetra4.obj" --pitch 1 --pose '{"matrix": [[-1,0,0],[0,1,0],[0,0,1]]}'
expect_output_contains '"code": "invalid_argument"'
# corpus (skipped when the data folder is absent)
D="${PACKORACLE_DATA:-$FIX/../../../shared/data}"
if [ -d "$D/stones3d/edge_cases" ]; then
  expect_exit 3 mesh-check "$D/stones3d/edge_cases/epfl_ex18_stone_153_open_selfintersecting.obj"
  expect_output_contains '"self_intersections_nonadjacent": 725'
  expect_exit 0 mesh-check "$D/stones3d/edge_cases/epfl_ex19_stone_054_genus2.obj"
  expect_output_contains '"genus": 2'
  expect_exit 3 mesh-check --require-simple "$D/stones3d/edge_cases/epfl_ex19_stone_054_genus2.obj"
  expect_output_contains '"code": "mesh_genus"'
  expect_exit 3 mesh-check --require-simple "$D/stones3d/edge_cases/epfl_ex19_stone_106_two_shells.obj"
  expect_output_contains '"code": "mesh_multiple_components"'
  expect_exit 3 mesh-check --require-simple "$D/stones3d/edge_cases/epfl_ex19_stone_066_unused_vertices.obj"
  expect_output_contains '"code": "mesh_unused_vertices"'
  expect_exit 0 mesh-check "$D/eth1100_subset/0000.obj"
  expect_output_contains '"volume": "1798886637165791/6000000000000000"'
fi
