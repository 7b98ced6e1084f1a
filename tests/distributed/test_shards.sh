#!/usr/bin/env bash
# certify --batch --shard/--resume and merge on the sparrow corpus (issue #9, docs/distributed.md):
# the GNU parallel recipe and the Slurm array script (run with the array variables set by hand)
# must give a merged file byte-identical to one single-process batch; a killed shard resumes;
# missing and duplicated results are typed errors (exit 3). The shard rule is checked against awk.
# Usage: test_shards.sh BINARY [DATA]    (skips with 77 when the corpus or GNU parallel is missing)
set -u
BIN="$1"; DATA="${PACKORACLE_DATA:-${2:-$(dirname "$0")/../../../shared/data}}"
HERE="$(cd "$(dirname "$0")" && pwd)"
S="$DATA/esicup/solutions"
[ -f "$S/exact_check.csv" ] || { echo "SKIP: $S/exact_check.csv not found (set PACKORACLE_DATA)"; exit 77; }
S="$(cd "$S" && pwd)"
command -v parallel >/dev/null || { echo "SKIP: GNU parallel not installed"; exit 77; }
W=$(mktemp -d /tmp/packoracle-shards-XXXXXX); trap 'rm -rf "$W"' EXIT
fails=0; ok() { echo "ok: $1"; }; bad() { echo "FAIL: $1"; fails=$((fails+1)); }
# the corpus LIST (the files of exact_check.csv, as the corpus test reads them), with a comment
{ echo "# sparrow corpus"; tail -n +2 "$S/exact_check.csv" | cut -d, -f1 | sed 's/\.svg$/.solution.json/' | sed "s|^|$S/|"; } > "$W/list.txt"
n=$(grep -vc '^#' "$W/list.txt")
t0=$(date +%s.%N)
"$BIN" certify --batch "$W/list.txt" --jobs 2 -o "$W/single.jsonl" 2>/dev/null; rc_single=$?
t1=$(date +%s.%N)
[ "$(wc -l < "$W/single.jsonl")" -eq "$n" ] && ok "single batch: $n lines, exit $rc_single" || bad "single batch line count"
# shard rule: entry k (0-based, comments not counted) is in shard k mod N — checked with awk
N=4
for i in 0 1 2 3; do
  "$BIN" certify --batch "$W/list.txt" --shard "$i/$N" -o "$W/rule$i.jsonl" 2>/dev/null
  grep -v '^#' "$W/list.txt" | awk -v i=$i -v n=$N '(NR-1)%n==i' > "$W/want$i.txt"
  /usr/bin/python3 -c 'import json,sys; [print(json.loads(l)["file"]) for l in open(sys.argv[1])]' "$W/rule$i.jsonl" > "$W/got$i.txt"
  cmp -s "$W/want$i.txt" "$W/got$i.txt" && ok "shard $i/$N holds the entries k = $i mod $N" || bad "shard $i/$N entries"
done
# GNU parallel recipe (docs/distributed.md)
t2=$(date +%s.%N)
seq 0 $((N - 1)) | parallel --jobs 2 --joblog "$W/joblog" --resume \
  "$BIN" certify --batch "$W/list.txt" --shard {}/$N --resume -o "$W/shard-{}.jsonl" 2>/dev/null
t3=$(date +%s.%N)
"$BIN" merge --list "$W/list.txt" "$W"/shard-*.jsonl -o "$W/merged.jsonl" 2>/dev/null; rc_merge=$?
cmp -s "$W/single.jsonl" "$W/merged.jsonl" && ok "parallel shards merged = single batch, byte for byte" || bad "merged != single"
[ "$rc_merge" -eq "$rc_single" ] && ok "merge exit $rc_merge = batch exit" || bad "merge exit $rc_merge != $rc_single"
[ "$(wc -l < "$W/joblog")" -eq $((N + 1)) ] && ok "joblog: $N jobs" || bad "joblog lines"
# a shard killed mid-write: cut shard 2 inside a line, forget its job, rerun the same command
head -c 30000 "$W/shard-2.jsonl" > "$W/cut" && mv "$W/cut" "$W/shard-2.jsonl"
grep -v "shard 2/$N" "$W/joblog" > "$W/jl" && mv "$W/jl" "$W/joblog"
seq 0 $((N - 1)) | parallel --jobs 2 --joblog "$W/joblog" --resume \
  "$BIN" certify --batch "$W/list.txt" --shard {}/$N --resume -o "$W/shard-{}.jsonl" 2>"$W/resume.err"
"$BIN" merge --list "$W/list.txt" "$W"/shard-*.jsonl -o "$W/merged2.jsonl" 2>/dev/null
cmp -s "$W/single.jsonl" "$W/merged2.jsonl" && ok "resumed shard: merged = single batch" || bad "resumed merge differs"
# a really killed run (SIGKILL while it writes), resumed
"$BIN" certify --batch "$W/list.txt" --resume --jobs 1 -o "$W/killed.jsonl" 2>/dev/null & P=$!
sleep 0.7; kill -9 $P 2>/dev/null; wait $P 2>/dev/null
k=$(wc -l < "$W/killed.jsonl")
"$BIN" certify --batch "$W/list.txt" --resume --jobs 2 -o "$W/killed.jsonl" 2>/dev/null
cmp -s "$W/single.jsonl" "$W/killed.jsonl" && ok "SIGKILLed after $k lines, resumed: = single batch" || bad "killed+resumed differs"
# missing, duplicated, foreign results: typed errors, exit 3, nothing written
"$BIN" merge --list "$W/list.txt" "$W/shard-0.jsonl" "$W/shard-1.jsonl" -o "$W/m3.jsonl" > "$W/err.json" 2>/dev/null; rc=$?
[ $rc -eq 3 ] && grep -q '"code": "invalid_argument"' "$W/err.json" && grep -q 'have no result' "$W/err.json" && [ ! -e "$W/m3.jsonl" ] \
  && ok "missing shard: exit 3, typed error" || bad "missing shard: rc $rc"
"$BIN" merge --list "$W/list.txt" "$W"/shard-*.jsonl "$W/shard-1.jsonl" -o "$W/m4.jsonl" > "$W/err.json" 2>/dev/null; rc=$?
[ $rc -eq 3 ] && grep -q 'has two results' "$W/err.json" && ok "duplicated shard: exit 3" || bad "duplicated: rc $rc"
echo '{"file":"not/in/list.json","verdict":"feasible"}' > "$W/foreign.jsonl"
"$BIN" merge --list "$W/list.txt" "$W/foreign.jsonl" "$W"/shard-*.jsonl > "$W/err.json" 2>/dev/null; rc=$?
[ $rc -eq 3 ] && grep -q 'which is not in' "$W/err.json" && ok "foreign result: exit 3" || bad "foreign: rc $rc"
head -c 5000 "$W/shard-0.jsonl" > "$W/partial.jsonl"
"$BIN" merge --list "$W/list.txt" "$W/partial.jsonl" "$W"/shard-[123].jsonl > "$W/err.json" 2>/dev/null; rc=$?
[ $rc -eq 3 ] && grep -q 'partial line' "$W/err.json" && ok "partial shard: exit 3" || bad "partial: rc $rc"
{ grep -v '^#' "$W/list.txt" | head -3; grep -v '^#' "$W/list.txt" | head -1; } > "$W/dup.txt"
"$BIN" merge --list "$W/dup.txt" "$W/single.jsonl" > "$W/err.json" 2>/dev/null; rc=$?
[ $rc -eq 3 ] && grep -q 'listed twice' "$W/err.json" && ok "LIST with a repeated entry: exit 3" || bad "dup list: rc $rc"
"$BIN" certify --batch "$W/list.txt" --shard 4/4 > /dev/null 2>&1; [ $? -eq 3 ] && ok "--shard 4/4: exit 3" || bad "--shard 4/4"
# the Slurm array script, run as its N array tasks would run it
for i in 0 1 2; do
  SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_ID=$i PACKORACLE="$BIN" bash "$HERE/slurm_certify_array.sh" "$W/list.txt" "$W/slurm" \
    || bad "slurm task $i exit"
done
"$BIN" merge --list "$W/list.txt" "$W"/slurm/shard-*.jsonl -o "$W/slurm.jsonl" 2>/dev/null
cmp -s "$W/single.jsonl" "$W/slurm.jsonl" && ok "slurm array (3 tasks) merged = single batch" || bad "slurm merge differs"
printf 'figures: %d files, single batch --jobs 2: %.1f s; parallel %d shards --jobs 2: %.1f s\n' "$n" \
  "$(echo "$t1 - $t0" | bc)" "$N" "$(echo "$t3 - $t2" | bc)"
echo "shards: $fails failure(s)"
[ $fails -eq 0 ]
