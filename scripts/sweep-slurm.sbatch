#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A crawlsim sweep as a Slurm job array: one shard per array task, then a merge job.
# Submit both with (N shards, sweep options in SWEEP_ARGS, results in OUT):
#   export N=16 OUT=$PWD/sweeps/crab SWEEP_ARGS="--motion crab --speeds 0.05:1.1:0.05 --starts 16"
#   jid=$(sbatch --parsable --array=1-$N --export=ALL scripts/sweep-slurm.sbatch)
#   sbatch --dependency=afterok:$jid --export=ALL,MODE=merge scripts/sweep-slurm.sbatch
# Each task's output goes to OUT/logs/crawlsim-<array job>_<task>.log (the merge job's to
# ..._merge.log), not into the submit directory. A failed or pre-empted task can be resubmitted
# alone (--array=K); it resumes its shard. Tested on a single-node Slurm by tests/cli/slurm.sh.
#SBATCH --job-name=crawlsim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=/dev/null
set -euo pipefail
bin=${CRAWLSIM:-crawlsim}
: "${N:?set N, the number of shards}" "${OUT:?set OUT, the results folder}"
mkdir -p "$OUT/logs"
if [ "${MODE:-shard}" = merge ]; then
  exec >>"$OUT/logs/crawlsim-${SLURM_JOB_ID:-local}_merge.log" 2>&1
  dirs=()
  for k in $(seq 1 "$N"); do dirs+=("$OUT/shards/$k"); done
  exec "$bin" merge "${dirs[@]}" --out "$OUT"
fi
k=${SLURM_ARRAY_TASK_ID:?run as an array job (sbatch --array=1-N)}
exec >>"$OUT/logs/crawlsim-${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-local}}_$k.log" 2>&1
resume=()
[ -f "$OUT/shards/$k/sweep-spec.json" ] && resume=(--resume)
# shellcheck disable=SC2086
exec "$bin" sweep $SWEEP_ARGS --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$N" --out "$OUT/shards/$k" "${resume[@]}"
