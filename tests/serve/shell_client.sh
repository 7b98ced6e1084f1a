#!/usr/bin/env bash
# A shell client of `packoracle serve` (issue #9, docs/serve.md): bash only (coproc for stdin mode,
# /dev/tcp for --listen). Each response's "stdout" must be the CLI's output for the same argv and
# its "exit" the CLI's exit code; the JSON string is decoded with /usr/bin/python3 -c only.
# Usage: shell_client.sh BINARY FIXTURES
set -u
BIN="$1"; FIX="$2"; fails=0
ok() { echo "ok: $1"; }; bad() { echo "FAIL: $1"; fails=$((fails+1)); }
field() { /usr/bin/python3 -c 'import json,sys; r=json.loads(sys.stdin.readline()); v=r[sys.argv[1]]; sys.stdout.write(v if isinstance(v,str) else json.dumps(v))' "$1"; }
W=$(mktemp -d /tmp/packoracle-shell-XXXXXX); trap 'rm -rf "$W"; [ -n "${SPID:-}" ] && kill "$SPID" 2>/dev/null' EXIT
SQ="$FIX/shapes/square_with_hole.json"
REQ1="{\"id\": 1, \"command\": \"validate\", \"args\": {\"shape\": \"$SQ\"}}"
REQ2="{\"id\": \"two\", \"command\": \"nfp\", \"args\": {\"fixed\": \"$FIX/cli2d/slot_fixed.json\", \"moving\": \"$FIX/cli2d/slot_moving.json\"}}"
REQ3='{"id": 3, "command": "validate", "args": {"shape": {"outer": [[0,0],[0.1,0],[0,0.1]]}}}'
"$BIN" validate "$SQ" > "$W/want1"; rc1=$?
"$BIN" nfp "$FIX/cli2d/slot_fixed.json" "$FIX/cli2d/slot_moving.json" > "$W/want2"; rc2=$?
echo '{"outer": [[0,0],[0.1,0],[0,0.1]]}' > "$W/shape.json"
(cd "$W" && "$BIN" validate shape.json > want3); rc3=$?
check() {  # check NAME RESPONSE-LINE WANT-FILE WANT-RC
  printf '%s\n' "$2" | field stdout > "$W/got"
  local rc; rc=$(printf '%s\n' "$2" | field exit)
  cmp -s "$W/got" "$3" && [ "$rc" = "$4" ] && ok "$1" || bad "$1 (exit $rc, want $4)"
}
# stdin mode: a coprocess; one request at a time (--jobs 1: in order)
coproc SRV { "$BIN" serve --jobs 1 2>/dev/null; }
srv_pid=$SRV_PID  # bash unsets SRV_PID as soon as the coprocess has ended (a race with the wait below)
printf '%s\n' "$REQ1" "not json" "$REQ2" "$REQ3" >&"${SRV[1]}"
read -r L1 <&"${SRV[0]}"; read -r L2 <&"${SRV[0]}"; read -r L3 <&"${SRV[0]}"; read -r L4 <&"${SRV[0]}"
check "stdin: validate (path)" "$L1" "$W/want1" $rc1
[ "$(printf '%s\n' "$L2" | field exit)" = 3 ] && printf '%s\n' "$L2" | field stdout | grep -q '"code": "json_syntax"' \
  && ok "stdin: bad line -> json_syntax, exit 3" || bad "stdin: bad line: $L2"
check "stdin: nfp (paths)" "$L3" "$W/want2" $rc2
check "stdin: validate (inline, named shape.json like the CLI run)" "$L4" "$W/want3" $rc3
exec {SRV[1]}>&-
wait "$srv_pid"; [ $? -eq 0 ] && ok "stdin: server exits 0 at end of input" || bad "stdin: server exit"
# TCP mode through bash's /dev/tcp
"$BIN" serve --listen 127.0.0.1:0 --jobs 2 2> "$W/srv.err" & SPID=$!
for _ in $(seq 600); do grep -q listening "$W/srv.err" && break; sleep 0.1; done  # up to 60 s: the loaded CI machine
PORT=$(sed -n 's/.*listening on 127.0.0.1:\([0-9]*\).*/\1/p' "$W/srv.err")
[ -n "$PORT" ] && ok "tcp: listening on $PORT" || bad "tcp: no port"
exec 5<>"/dev/tcp/127.0.0.1/$PORT"
printf '%s\n' "$REQ1" >&5; read -r T1 <&5
check "tcp: validate" "$T1" "$W/want1" $rc1
printf '\xff\xfe\n' >&5; read -r T2 <&5
[ "$(printf '%s\n' "$T2" | field exit)" = 3 ] && ok "tcp: non-UTF-8 line -> exit 3" || bad "tcp: non-UTF-8: $T2"
printf '%s\n' "$REQ2" >&5; read -r T3 <&5
check "tcp: nfp after a bad line" "$T3" "$W/want2" $rc2
exec 5>&-
kill -0 "$SPID" 2>/dev/null && ok "tcp: server still up" || bad "tcp: server died"
"$BIN" serve --listen 0.0.0.0:0 > "$W/nl.out" 2>/dev/null; rc=$?
[ $rc -eq 3 ] && grep -q 'loopback' "$W/nl.out" && ok "--listen 0.0.0.0 refused (exit 3)" || bad "--listen 0.0.0.0: rc $rc"
echo "shell client: $fails failure(s)"
[ $fails -eq 0 ]
