# settle / stability CLI contract (issue #10): exit codes, exact output keys, -o round trip.
S="$FIX/settle"
expect_exit 0 settle "$S/stack3_input.json" --order input
expect_output_contains '"fixpoint": true'
expect_output_contains '"rounds": 4'
expect_output_contains '"motion": "translation only"'
expect_exit 4 settle "$S/stack3_input.json" --order input --max-rounds 2
expect_output_contains '"fixpoint": false'
SETTLED="$S/.settled_cli_test.json"
expect_exit 0 settle "$S/stack3_input.json" -o "$SETTLED"
expect_exit 0 certify3d "$SETTLED"
expect_output_contains '"drop_distance": "0"'
expect_exit 0 settle "$SETTLED"
expect_output_contains '"rounds": 1'
rm -f "$SETTLED"
expect_exit 2 settle "$S/stack3_input.json" --order sideways
expect_exit 0 stability "$S/ramp.json" --friction 3/4 --fixed ramp
expect_output_contains '"verdict": "admissible"'
expect_output_contains '"forces"'
expect_exit 1 stability "$S/ramp.json" --friction 0.7499 --fixed ramp
expect_output_contains '"verdict": "not_admissible"'
expect_output_contains '"farkas"'
expect_exit 4 stability "$S/ramp_rot.json" --friction 3/4 --fixed ramp
expect_output_contains '"verdict": "undecided"'
expect_output_contains '"friction_bracket"'
expect_exit 3 stability "$S/ramp.json" --friction 1 --fixed nosuchstone
expect_output_contains '"code": "invalid_argument"'
expect_exit 2 stability "$S/ramp.json"
# certify3d --jobs 2 then stability, the LPs needing QSopt_ex's precision escalation (issue #10
# regression: its allocator crashed the one or the other)
expect_exit 0 certify3d "$S/arch.json" --jobs 2
expect_exit 0 stability "$S/arch.json" --friction 0.3
expect_output_contains '"verdict": "admissible"'
expect_exit 1 stability "$S/overhang_500000001_1000000000.json" --friction 0.5 --fixed base
expect_output_contains '"verdict": "not_admissible"'
expect_exit 0 certify3d "$S/arch.json" --jobs 2
expect_exit 1 stability "$S/point_off.json" --friction 1
expect_output_contains '"farkas"'
# per-stone verdicts (issue #10): the overhanging top cannot stand even with the base held fixed
expect_exit 1 stability "$S/overhang_500000001_1000000000.json" --friction 0.5
expect_output_contains '"certificate": "local_farkas"'
expect_output_contains '"farkas_stones": ['
# diff3d (issue #10): a peer's scene judged exactly
D="$FIX/diff3d"
expect_exit 1 diff3d "$D/hover.json" --reference "$D/floor.json"
expect_output_contains '"drop": "1/4"'
expect_output_contains '"displacement_max": "1/4"'
expect_exit 0 diff3d "$D/floor.json" --reference "$D/floor.json"
expect_output_contains '"poses_identical": true'
expect_exit 1 diff3d "$D/overlap.json" --jobs 2
expect_output_contains '"interpenetration_total": "3/8"'
expect_exit 3 diff3d "$D/nosuchfile.json"
# the QSopt_ex child crashing (test-only fault injection): undecided, exit 4, never a crash
export PACKORACLE_TEST_LP_FAULT=abort
expect_exit 4 stability "$S/ramp.json" --friction 3/4 --fixed ramp
expect_output_contains '"verdict": "undecided"'
unset PACKORACLE_TEST_LP_FAULT
