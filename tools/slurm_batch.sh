#!/usr/bin/env bash
# Example Slurm job array for a large psoplan batch: each array task runs one disjoint shard.
#   sbatch --array=0-15 tools/slurm_batch.sh queries.csv results/
# then, once every task is done:
#   build/cli/psoplan merge results/shard-* --out results/merged
#SBATCH --job-name=psoplan
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=psoplan-%A_%a.log
set -euo pipefail
input=${1:?usage: sbatch --array=0-(N-1) tools/slurm_batch.sh INPUT OUT_DIR}
out=${2:?usage: sbatch --array=0-(N-1) tools/slurm_batch.sh INPUT OUT_DIR}
psoplan=${PSOPLAN:-build/cli/psoplan}
# SLURM_ARRAY_TASK_ID runs 0..N-1 with --array=0-(N-1); SLURM_ARRAY_TASK_COUNT is N.
# --resume lets a requeued task continue where it stopped.
exec "$psoplan" batch "$input" --out "$out/shard-$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume
