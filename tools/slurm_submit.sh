#!/usr/bin/env bash
# Submits a psoplan batch to Slurm: an array of N shard tasks (tools/slurm_batch.sh), then a merge
# job that runs once every task has succeeded (--dependency=afterok).
#   tools/slurm_submit.sh [--wait] [--cpus-per-task C] N INPUT OUT_DIR [psoplan batch flags...]
# Prints the two job ids. With --wait it returns when the merge is done, with its exit code.
# OUT_DIR/merged/results.jsonl is the whole batch; OUT_DIR/task-K.log are the tasks' logs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
wait=() cpus=()
while [ $# -gt 0 ]; do
  case $1 in
    --wait) wait=(--wait); shift ;;
    --cpus-per-task) cpus=(--cpus-per-task="$2"); shift 2 ;;
    *) break ;;
  esac
done
n=${1:?usage: tools/slurm_submit.sh [--wait] [--cpus-per-task C] N INPUT OUT_DIR [flags]}
input=${2:?usage} out=${3:?usage}
shift 3
mkdir -p "$out"
array=$(sbatch --parsable --array=0-$((n - 1)) "${cpus[@]}" --output="$out/slurm-%A_%a.out" --job-name=psoplan-batch \
  "$here/slurm_batch.sh" "$input" "$out" "$@")
array=${array%%;*}
echo "array job $array: $n tasks"
merge=$(sbatch --parsable "${wait[@]}" --dependency=afterok:"$array" --kill-on-invalid-dep=yes --cpus-per-task=1 \
  --output="$out/slurm-merge-%j.out" \
  --job-name=psoplan-merge "$here/slurm_batch.sh" --merge "$out") || { echo "merge job failed: see $out/merge.log"; exit 1; }
echo "merge job ${merge%%;*}: $out/merged/results.jsonl"
