# Core CLI contract (issue #2): version, usage errors, validation errors with exit code 3.
expect_exit 0 --version
expect_output_contains "packoracle 0.2.0"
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
# --time-limit edges (issue #14 item 9): huge = no limit (it used to overflow sleep_for and answer
# undecided at once); NaN, negative and non-numbers are usage errors.
for t in 1e19 1e30 1e300 inf; do
  expect_exit 0 --time-limit "$t" validate "$FIX/shapes/square_with_hole.json"
  expect_output_contains '"area": "12"'
done
for t in nan NaN -0.5 -inf abc 1s 0x10 " 1"; do expect_exit 2 --time-limit "$t" validate "$FIX/shapes/square_with_hole.json"; done
# Exactly one document per run, even when the run ends right at the limit: 40 runs of a command
# with limits around its runtime (measured here), each printing one document (finished or undecided).
star 24 40 30 > /tmp/packoracle_star_c.$$.json
star 24 20 15 > /tmp/packoracle_star_d.$$.json
times=""
for i in 1 2 3; do
  t0=$(date +%s%N); "$BIN" nfp /tmp/packoracle_star_c.$$.json /tmp/packoracle_star_d.$$.json > /dev/null; t1=$(date +%s%N)
  times="$times $((t1 - t0))"
done
median=$(echo $times | tr ' ' '\n' | sort -n | sed -n 2p)
n_done=0; n_undecided=0; n_bad=0
for i in $(seq 40); do  # limits swept from 0.5x to 1.5x the median runtime, across the boundary
  limit=$(awk -v ns="$median" -v i="$i" 'BEGIN{printf "%.5f", ns * (0.5 + (i - 1) / 39.0) / 1e9}')
  run --time-limit "$limit" nfp /tmp/packoracle_star_c.$$.json /tmp/packoracle_star_d.$$.json
  docs=$(printf '%s\n' "$OUT" | grep -c '^}$')
  if [ "$docs" -ne 1 ] || { [ "$RC" -ne 0 ] && [ "$RC" -ne 4 ]; }; then n_bad=$((n_bad+1)); echo "run $i: rc=$RC, $docs documents"; fi
  [ "$RC" -eq 0 ] && n_done=$((n_done+1)); [ "$RC" -eq 4 ] && n_undecided=$((n_undecided+1))
done
echo "time-limit race: median $((median / 1000000)) ms, $n_done finished, $n_undecided undecided, $n_bad bad of 40"
[ "$n_bad" -eq 0 ]; check "40 runs at the time limit print exactly one document each" $?
rm -f /tmp/packoracle_star_c.$$.json /tmp/packoracle_star_d.$$.json
# Deterministic form of that race: a finished run whose document (> 64 KiB, more than a pipe holds)
# is still being written when the limit passes, because the reader is slow. It used to get the
# undecided document appended and exit 4; now the run owns the output: one document, exit 0.
awk 'BEGIN{n=4000; printf "{\"outer\": ["; for(i=0;i<n;i++){a=6.283185307179586*i/n; printf "%s[%.6f,%.6f]", (i?",":""), 100*cos(a), 100*sin(a)}; printf "]}\n"}' > /tmp/packoracle_big.$$.json
# PACKORACLE_CLI_TIME_SCALE (the ASan+UBSan run sets 10, issue #13): the validation must end within the limit
ts=${PACKORACLE_CLI_TIME_SCALE:-1}
"$BIN" --time-limit "$ts" validate /tmp/packoracle_big.$$.json 2>/dev/null | (sleep $((3 * ts)); cat) > /tmp/packoracle_big_out.$$.txt
RC=${PIPESTATUS[0]}; OUT=$(tail -c 300 /tmp/packoracle_big_out.$$.txt); ERR=""
[ "$RC" -eq 0 ] && [ "$(grep -c '^}$' /tmp/packoracle_big_out.$$.txt)" -eq 1 ]; check "slow reader past the limit: one document, exit 0" $?
rm -f /tmp/packoracle_big.$$.json /tmp/packoracle_big_out.$$.txt

# Every documented subcommand (README "Command line") is linked in and answers --help (issue #14:
# no weak-symbol stubs that could ship a binary without a subcommand).
documented=$(sed -n 's/^packoracle \([a-z][a-z0-9-]*\) .*/\1/p' "$HERE/../../README.md" | sort -u)
[ "$(echo "$documented" | wc -l)" -ge 9 ]; check "README documents the subcommands" $?
for sub in $documented; do
  expect_exit 0 "$sub" --help
  expect_output_contains "$sub"
done

# Raw non-UTF-8 bytes anywhere in the input (issue #14 item 6): a typed error document, exit 3,
# and the output is valid UTF-8 (the bytes are escaped as \xNN). They used to abort (SIGABRT).
T=$(mktemp -d)
B=$(printf '\377')
expect_utf8() { printf '%s' "$OUT" | iconv -f UTF-8 -t UTF-8 > /dev/null 2>&1; check "output is valid UTF-8 ($1)" $?; }
printf '{"outer%s": [[0,0],[1,0],[0,1]]}' "$B" > "$T/key.json"
printf '{"outer": [["0%s",0],[1,0],[0,1]]}' "$B" > "$T/string.json"
printf '{"outer": [[0%s,0],[1,0],[0,1]]}' "$B" > "$T/literal.json"
for f in key string literal; do
  expect_exit 3 validate "$T/$f.json"; expect_output_contains '"code": "json_syntax"'; expect_utf8 "$f"
  expect_exit 3 certify "$T/$f.json"; expect_output_contains '"code": "json_syntax"'; expect_utf8 "certify $f"
done
printf 'v 0 0 0\nv 1 0 0%s\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' "$B" > "$T/line.obj"
expect_exit 3 mesh-check "$T/line.obj"; expect_output_contains '\\xFF'; expect_utf8 "OBJ line"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n%sf 2 3 4\n' "$B" > "$T/start.obj"
expect_exit 3 mesh-check "$T/start.obj"; expect_utf8 "OBJ line start"
cp "$FIX/scene3d/cube.off" "$T/cube.off"
sed "s/\"id\": \"a\"/\"id\": \"a$B\"/" "$FIX/scene3d/touching.json" > "$T/scene_id.json"
expect_exit 3 certify3d "$T/scene_id.json"; expect_output_contains '"code": "json_syntax"'; expect_utf8 "scene id"
expect_exit 3 certify --spacing "1$B" "$FIX/certify2d/own_feasible.json"; expect_output_contains '"code": "bad_number"'
expect_utf8 "option value"
# file names: existing files and missing ones
cp "$FIX/shapes/square_with_hole.json" "$T/shape$B.json"
cp "$FIX/certify2d/own_feasible.json" "$T/layout$B.json"
cp "$FIX/geom3d/cube.obj" "$T/cube$B.obj"
cp "$FIX/scene3d/touching.json" "$T/scene$B.json"
for args in "validate $T/shape$B.json" "validate $T/none$B.json" "certify $T/layout$B.json" "certify $T/none$B.json" \
            "mesh-check $T/cube$B.obj" "mesh-check $T/none$B.obj" "certify3d $T/scene$B.json" "certify3d $T/none$B.json"; do
  # shellcheck disable=SC2086
  expect_exit 3 $args; expect_output_contains '"code": "invalid_argument"'; expect_output_contains '\\xFF'; expect_utf8 "$args"
done
# the other subcommands read files the same way (read_text_file)
for args in "nfp $T/shape$B.json $FIX/shapes/square_with_hole.json" "ifp $FIX/shapes/square_with_hole.json $T/shape$B.json" \
            "feasible $T/none$B.json" "proxy-check $T/cube$B.obj --pieces $FIX/geom3d/cube.obj" \
            "proxy-check $FIX/geom3d/cube.obj --pieces $T/cube$B.obj" "heightmap-check $T/cube$B.obj --pitch 1" \
            "certify --instance $T/none$B.json $FIX/certify2d/mini.solution.json"; do
  # shellcheck disable=SC2086
  expect_exit 3 $args; expect_output_contains '"code": "invalid_argument"'; expect_utf8 "$args"
done
expect_exit 3 heightmap-check "$FIX/geom3d/cube.obj" --pitch 1 --pose "{\"translation$B\": [0,0,0]}"; expect_utf8 "--pose"
expect_exit 3 validate --numbers binary32 "-o" "$T/out.json" "$T/shape$B.json"; expect_utf8 "-o with a bad input name"
# certify --batch: the bad entry gets its own error line; the other entries are still certified.
printf 'layout%s.json\nown_feasible.json\n' "$B" > "$T/list.txt"
cp "$FIX/certify2d/own_feasible.json" "$T/own_feasible.json"
expect_exit 3 certify --batch "$T/list.txt"
expect_output_contains '"code":"invalid_argument"'
expect_output_contains '{"file":"own_feasible.json","verdict":"feasible"'
expect_utf8 "batch list"
[ "$(printf '%s\n' "$OUT" | grep -c '^{"file":')" -eq 2 ]; check "batch: one line per entry" $?
rm -rf "$T"
# Found by the independent verifier after the issue #14 fixes: usage errors echoed raw argv bytes;
# a directory read as an empty mesh turned a scene into "infeasible" (exit 1); control characters
# in names reached the text report and the SVG raw (ESC sequences, an XML file that does not parse).
T=$(mktemp -d)
for args in "validate $FIX/shapes/square_with_hole.json --numbers bin$(printf '\377')" \
            "--time-limit 1$(printf '\377') validate $FIX/shapes/square_with_hole.json" \
            "validate $FIX/shapes/square_with_hole.json --numb$(printf '\377')ers binary64"; do
  # shellcheck disable=SC2086
  expect_exit 2 $args
  printf '%s' "$ERR" | iconv -f UTF-8 -t UTF-8 >/dev/null 2>&1; check "usage error stderr is UTF-8: $args" $?
  expect_stderr_contains '\xFF'
done
mkdir "$T/dir_as_mesh.obj"
printf '{"container":{"box":{"min":[0,0,0],"max":[1,1,1]}},"stones":[{"id":1,"mesh":"dir_as_mesh.obj"}]}' > "$T/scene.json"
expect_exit 3 certify3d "$T/scene.json"; expect_output_contains '"code": "io_error"'
expect_exit 3 mesh-check "$T/dir_as_mesh.obj"; expect_output_contains '"code": "io_error"'
expect_exit 3 validate "$T"; expect_output_contains '"code": "io_error"'
expect_exit 1 certify "$FIX/certify2d/control_chars_in_name.json" --format text
case "$OUT" in *$(printf '\033')*|*$(printf '\001')*) check "text report has no raw control bytes" 1;; *) check "text report has no raw control bytes" 0;; esac
expect_output_contains 'n\x1B[31mRED\x01'
expect_exit 1 certify "$FIX/certify2d/control_chars_in_name.json" --svg "$T/c.svg"
/usr/bin/python3 -c "import sys, xml.dom.minidom as m; m.parse(sys.argv[1])" "$T/c.svg"; check "svg with control characters in names is well-formed XML" $?
rm -rf "$T"
