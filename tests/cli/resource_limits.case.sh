# Resource and input size limits (issue #13; docs/robustness.md).
# --memory-limit: the NFP of two 600-vertex stars with holes grows past 11 GB without a limit;
# at 300M it must answer undecided quickly, with one document, never an OOM kill.
bash "$HERE/star_pair.sh" 600 /tmp/packoracle_m600a.$$.json /tmp/packoracle_m600b.$$.json
t0=$(date +%s%N)
expect_exit 4 --memory-limit 300M nfp /tmp/packoracle_m600a.$$.json /tmp/packoracle_m600b.$$.json
t1=$(date +%s%N)
expect_output_contains '"verdict": "undecided"'
expect_output_contains '"code": "resource_limit"'
expect_output_contains '"message": "memory limit of 300 MiB reached"'
[ "$(printf '%s\n' "$OUT" | grep -c '^}$')" -eq 1 ]; check "memory limit: exactly one document" $?
echo "memory limit: 600-vertex star NFP at --memory-limit 300M answered in $(( (t1 - t0) / 1000000 )) ms"
[ $(( (t1 - t0) / 1000000000 )) -lt $(( 120 * ${PACKORACLE_CLI_TIME_SCALE:-1} )) ]; check "memory limit: answered within 120 s (x PACKORACLE_CLI_TIME_SCALE)" $?
rm -f /tmp/packoracle_m600a.$$.json /tmp/packoracle_m600b.$$.json
expect_exit 0 --memory-limit none validate "$FIX/shapes/square_with_hole.json"
expect_exit 0 --memory-limit 64M validate "$FIX/shapes/square_with_hole.json"
expect_output_contains '"area": "12"'
for m in abc 512K 1.5G -1M 10X ""; do expect_exit 2 --memory-limit "$m" validate "$FIX/shapes/square_with_hole.json"; done
expect_exit 0 --help
expect_output_contains 'half of this machine'
# certify --batch: per-input limits make that input undecided and the batch goes on
BL=$(mktemp /tmp/packoracle_lim_XXXXXX.jsonl)
expect_exit 4 certify --batch "$FIX/certify2d/batch.txt" --input-time-limit 0.000000001 -o "$BL"
[ "$(grep -c '"verdict":"undecided","error":{"code":"resource_limit","message":"input time limit of 1e-09 s reached"' "$BL")" -eq 6 ]
check "batch: every input past its time budget is undecided (6 lines)" $?
expect_exit 1 certify --batch "$FIX/certify2d/batch.txt" --input-time-limit 600 --input-memory-limit 1G -o "$BL"
! grep -q resource_limit "$BL"; check "batch: generous per-input limits change nothing" $?
expect_exit 2 certify --batch "$FIX/certify2d/batch.txt" --input-memory-limit lots
rm -f "$BL"
# input size limit, at its real default: a shape of 1000001 vertices is refused (input_too_large, exit 3)
awk 'BEGIN{n=1000001; printf "{\"outer\": ["; for(i=0;i<n;i++) printf "%s[%d,%d]", (i?",":""), i, i%2; printf "]}\n"}' > /tmp/packoracle_big_ring.$$.json
expect_exit 3 validate /tmp/packoracle_big_ring.$$.json
expect_output_contains '"code": "input_too_large"'
expect_output_contains '1000001 vertices in one shape, more than the limit of 1000000'
rm -f /tmp/packoracle_big_ring.$$.json
