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
# --time-limit: a run that cannot finish in time answers "undecided" (exit 4), never hangs.
# Two 400-vertex star polygons with holes make a slow exact NFP (seconds); 0.05 s is far too little.
star() {  # star N R_OUTER R_INNER
  awk -v n="$1" -v ro="$2" -v ri="$3" 'BEGIN{printf "{\"outer\": ["; for(i=0;i<n;i++){a=6.283185307179586*i/n; r=(i%2)?ri:ro; printf "%s[%.6f,%.6f]", (i?",":""), r*cos(a), r*sin(a)}; printf "], \"holes\": [[[-1,-1],[-1,1],[1,1],[1,-1]]]}\n"}'
}
star 400 40 30 > /tmp/packoracle_star_a.$$.json
star 400 20 15 > /tmp/packoracle_star_b.$$.json
expect_exit 4 --time-limit 0.05 nfp /tmp/packoracle_star_a.$$.json /tmp/packoracle_star_b.$$.json
expect_output_contains '"verdict": "undecided"'
expect_output_contains '"code": "resource_limit"'
rm -f /tmp/packoracle_star_a.$$.json /tmp/packoracle_star_b.$$.json
expect_exit 2 --time-limit -1 validate "$FIX/shapes/square_with_hole.json"
expect_exit 0 --time-limit 60 validate "$FIX/shapes/square_with_hole.json"
