#!/usr/bin/env bash
# A psoplan batch as a Slurm job array: each array task plans one disjoint shard.
#   sbatch --array=0-15 tools/slurm_batch.sh INPUT OUT_DIR [psoplan batch flags...]
#   sbatch --dependency=afterok:JOBID tools/slurm_batch.sh --merge OUT_DIR
# tools/slurm_submit.sh submits both. Task K of N (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT)
# runs `psoplan batch INPUT --out OUT_DIR/shard-K --shard K/N --jobs SLURM_CPUS_PER_TASK
# --resume`, writing its log to OUT_DIR/task-K.log. A task resubmitted alone (sbatch --array=K)
# has a task count of 1: give it PSOPLAN_SHARDS=N (sbatch --export=ALL,PSOPLAN_SHARDS=N).
# The merge writes OUT_DIR/merged/results.jsonl. psoplan is $PSOPLAN, else the one on PATH.
#SBATCH --job-name=psoplan
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
set -euo pipefail
usage="usage: sbatch --array=0-(N-1) tools/slurm_batch.sh INPUT OUT_DIR [flags], or tools/slurm_batch.sh --merge OUT_DIR"
psoplan=${PSOPLAN:-$(command -v psoplan || echo build/cli/psoplan)}

# Runs psoplan; a run that printed its summary table ran to its end: items without a path
# (exit 1, or 6: not found), bad input items (2) or timeouts (4) are results, not a failed job, so the jobs that
# depend on this one (afterok) still run. Usage errors, crashes and an output that
# could not be written (exit 5: the batch stopped, no table) fail the job.
run_to_summary() {
  local summary rc
  summary=$(mktemp)
  set +e
  "$@" | tee "$summary"
  rc=${PIPESTATUS[0]}
  set -e
  if [ "$rc" != 0 ] && [ "$rc" != 3 ] && grep -q '^| items |' "$summary"; then
    echo "slurm_batch: psoplan exited $rc (some items have no path, none found, bad input or a timeout: see results.jsonl)"
    rc=0
  fi
  rm -f "$summary"
  return "$rc"
}

if [ "${1:-}" = --merge ]; then
  out=${2:?$usage}
  exec >>"$out/merge.log" 2>&1
  echo "slurm_batch: merging $out/shard-* (job ${SLURM_JOB_ID:-none})"
  run_to_summary "$psoplan" merge "$out"/shard-* --out "$out/merged"
  exit
fi

input=${1:?$usage}
out=${2:?$usage}
shift 2
task=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-(N-1)}
shards=${PSOPLAN_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
mkdir -p "$out"
exec >>"$out/task-$task.log" 2>&1
echo "slurm_batch: task $task of $shards (job ${SLURM_ARRAY_JOB_ID:-?}_$task on $(hostname -s), ${SLURM_CPUS_PER_TASK:-1} CPUs)"
# --resume: a task that was cancelled or requeued goes on where it stopped
run_to_summary "$psoplan" batch "$input" --out "$out/shard-$task" --shard "$task/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume "$@"
