#!/bin/bash
# Slurm job array: certify a LIST in N shards, one array task per shard (docs/distributed.md).
#   sbatch --array=0-15 tests/distributed/slurm_certify_array.sh LIST OUTDIR
# then, after the array:  packoracle merge --list LIST OUTDIR/shard-*.jsonl -o ALL.jsonl
# A requeued or resubmitted task continues its shard (--resume). Exit 0/1/4 (feasible / infeasible
# found / undecided found) are results, not failures: the task reports success for them.
#SBATCH --job-name=packoracle-certify
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --requeue
set -u
LIST="$1"; OUT="$2"
N="${SLURM_ARRAY_TASK_COUNT:?run as a job array}"; I="${SLURM_ARRAY_TASK_ID:?run as a job array}"
I=$((I - ${SLURM_ARRAY_TASK_MIN:-0}))
mkdir -p "$OUT"
"${PACKORACLE:-packoracle}" certify --batch "$LIST" --shard "$I/$N" --resume --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  -o "$OUT/shard-$I.jsonl" 2> "$OUT/shard-$I.log"
rc=$?
case $rc in 0|1|4) exit 0 ;; *) exit $rc ;; esac
