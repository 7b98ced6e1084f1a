# Core CLI contract (issue #2): version, usage errors, validation errors with exit code 3.
expect_exit 0 --version
expect_output_contains "packoracle 0.1.0"
expect_exit 2 no-such-command
expect_exit 2 validate
expect_exit 0 validate "$FIX/shapes/square_with_hole.json"
expect_output_contains '"area": "12"'
expect_exit 3 validate "$FIX/shapes/bowtie.json"
expect_output_contains '"code": "self_intersection"'
expect_output_contains '"vertex": 1'
expect_exit 3 validate "$FIX/shapes/unknown_key.json"
expect_output_contains '"code": "unknown_key"'
expect_exit 3 validate "$FIX/shapes/nan.json"
expect_output_contains '"code": "bad_number"'
expect_exit 3 validate "$FIX/shapes/huge.json"
expect_output_contains '"code": "number_too_large"'
run validate - <<< '{"outer": [[0,0],[0.1,0],[0,0.1]]}'
[ "$RC" -eq 0 ]; check "stdin shape" $?
expect_output_contains '"area": "1/200"'
run validate --numbers binary32 - <<< '{"outer": [[0,0],[0.1,0],[0,1]]}'
expect_output_contains '"13421773/134217728"'
