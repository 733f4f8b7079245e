#!/usr/bin/env bash
# A real Slurm run of a psoplan batch, started by the test itself on this machine:
#   check_slurm.sh PSOPLAN IRON_HARVEST_DIR WORK_DIR
# 1. a one-node cluster (tests/slurm/slurm_cluster.sh), stopped again however the test ends;
# 2. tools/slurm_submit.sh: an array of 4 shard tasks over a few hundred Iron Harvest queries,
#    then the dependent merge; the merged results equal one local batch line for line;
# 3. one task cancelled midway (scancel), resubmitted alone with --resume: nothing lost, the
#    merge again equals the local batch.
set -u
# (absolute: the test changes folder, and the daemons' configuration needs absolute paths)
PSOPLAN=$(realpath "$1") MAP=$(realpath -m "$2") WORK=$(realpath -m "$3")
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
# shellcheck source=slurm_cluster.sh
source "$HERE/slurm_cluster.sh"
CLUSTER_DIR=$WORK/cluster cluster_stop  # daemons an interrupted earlier run left
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
fail() { echo "FAIL [slurm]: $*" >&2; cluster_logs >&2 || true; exit 1; }
# the daemons stop however the test ends: failure, success, or a signal (a ctest timeout)
trap cluster_stop EXIT
trap 'exit 143' TERM INT HUP
for tool in munged slurmctld slurmd sbatch; do
  command -v $tool >/dev/null || fail "$tool is missing (tools/setup.sh slurm installs slurm-wlm and munge)"
done
[ -f "$MAP/scene_mp_2p_01.queries.csv" ] || fail "$MAP/scene_mp_2p_01.queries.csv: missing (the Iron Harvest benchmark; set IRON_HARVEST)"
cluster_start "$WORK/cluster" || fail "the cluster did not start"
export PSOPLAN

# every 7th Iron Harvest query: 286, with pso's clearance reward so that the swarm runs
awk -F, -v map="$MAP/scene_mp_2p_01.obstacles.wkt" \
  'NR==1{print "obstacles,start_x,start_y,goal_x,goal_y,radius"; next} (NR-2)%7==0 {print map","$1","$2","$3","$4",0.03"}' \
  "$MAP/scene_mp_2p_01.queries.csv" >queries.csv
FLAGS=(--planner pso --clearance-weight 1)
"$PSOPLAN" batch queries.csv --out local --jobs 2 "${FLAGS[@]}" >local.txt 2>&1
case $? in 0|1|2) ;; *) cat local.txt >&2; fail "the local batch failed" ;; esac
items=$(($(wc -l <queries.csv) - 1))
[ "$items" -gt 100 ] || fail "queries.csv has $items queries"
[ "$(wc -l <local/results.jsonl 2>/dev/null)" = "$items" ] || { cat local.txt >&2; fail "the local batch did not plan all $items queries"; }

# the merged results against the local ones: every line's id, index, status, waypoints and
# length, and each path's WKT file
same_as_local() {  # same_as_local OUT_DIR
  /usr/bin/python3 - local "$1" <<'PY' || return 1
import json, os, sys
local, out = sys.argv[1], sys.argv[2]
def lines(path):
    with open(path) as f:
        return [json.loads(l) for l in f]
a, b = lines(f"{local}/results.jsonl"), lines(f"{out}/merged/results.jsonl")
if len(a) != len(b):
    sys.exit(f"{out}: {len(b)} merged lines, the local batch has {len(a)}")
keys = ["id", "index", "status", "waypoints", "length", "valid"]
for x, y in zip(a, b):
    for k in keys:
        if x.get(k) != y.get(k):
            sys.exit(f"{out}: line {x['index']}: {k} differs: {y.get(k)!r}, locally {x.get(k)!r}")
    if "wkt" in x:
        shard = f"{out}/shard-{x['index'] % 4}/{x['wkt']}"
        if open(shard).read() != open(f"{local}/{x['wkt']}").read():
            sys.exit(f"{shard} differs from the local {x['wkt']}")
print(f"{out}: {len(b)} lines equal the local batch's")
PY
}

# 2. the array and its dependent merge, as docs/cli.md shows
"$ROOT/tools/slurm_submit.sh" --wait --cpus-per-task 1 4 queries.csv run "${FLAGS[@]}" >submit.txt 2>&1 || {
  cat submit.txt run/*.log run/*.out >&2; fail "slurm_submit.sh --wait failed"; }
grep -q "^array job [0-9]*: 4 tasks" submit.txt || fail "no array job id: $(cat submit.txt)"
for k in 0 1 2 3; do
  grep -q "task $k of 4" run/task-$k.log || fail "run/task-$k.log lacks its task line"
  grep -q "1 CPUs" run/task-$k.log || fail "--cpus-per-task 1 did not reach the task (--jobs)"
done
same_as_local run || fail "the merged Slurm batch differs from the local batch"

# 3. a task cancelled midway, then resubmitted alone: --resume loses nothing
mkdir -p killed  # (Slurm opens the output files before the script runs)
job=$(sbatch --parsable --array=0-3 --cpus-per-task=1 --output="$WORK/killed/slurm-%A_%a.out" \
  "$ROOT/tools/slurm_batch.sh" queries.csv killed "${FLAGS[@]}") || fail "sbatch"
job=${job%%;*}
for _ in $(seq 600); do  # until task 1 has planned some items
  lines=$(cat killed/shard-1/results.jsonl 2>/dev/null | wc -l)
  [ "$lines" -ge 5 ] && break
  sleep 0.1
done
scancel "${job}_1" || fail "scancel ${job}_1"
for _ in $(seq 600); do [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break; sleep 0.2; done
[ -z "$(squeue -h -j "$job")" ] || fail "job $job still queued: $(squeue -j "$job")"
kept=$(wc -l <killed/shard-1/results.jsonl)
share=$(( (items + 2) / 4 ))  # shard 1 has the items of index 1 modulo 4
[ "$kept" -lt "$share" ] || fail "task 1 finished ($kept of $share items) before scancel: nothing was cancelled"
echo "slurm: task ${job}_1 cancelled after $kept of its $share items"
sbatch --wait --array=1 --cpus-per-task=1 --export=ALL,PSOPLAN_SHARDS=4 --output="$WORK/killed/slurm-resumed-%A_%a.out" \
  "$ROOT/tools/slurm_batch.sh" queries.csv killed "${FLAGS[@]}" >/dev/null || fail "the resubmitted task failed"
[ "$(wc -l <killed/shard-1/results.jsonl)" = "$share" ] || fail "the resumed shard has $(wc -l <killed/shard-1/results.jsonl) of $share items"
grep -q "task 1 of 4" killed/task-1.log || fail "the resubmitted task did not run shard 1 of 4"
sbatch --wait --cpus-per-task=1 --output="$WORK/killed/slurm-merge-%j.out" "$ROOT/tools/slurm_batch.sh" --merge killed >/dev/null || fail "merge job"
same_as_local killed || fail "after scancel and --resume the merged batch differs from the local batch"
echo "ok [slurm]: $items queries on a 4-task array equal the local batch, and after scancel + --resume too"
