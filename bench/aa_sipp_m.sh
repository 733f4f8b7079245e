#!/usr/bin/env bash
# The AA-SIPP(m) example (../shared/benchmarks/aa-sipp-m) planned and judged by psoplan: converts
# it (bench/aa_sipp_m.py), plans each agent with sipp and pso (seeds 1..SEEDS) against the moving
# disks and the earlier agents as logged without turns, compares the arrival times with both logs
# (all_in_one_noturn_log.xml first: turning is free there, as for psoplan), judges every planned
# path again with `psoplan validate`, and judges the logs' own trajectories: as logged, and with
# the speed relaxed by 1e-6 (relative), which forgives durations rounded to float (8 digits) and
# shows whatever else is wrong. Prints two tables.
# Usage: bench/aa_sipp_m.sh [PSOPLAN=build/cli/psoplan] [INSTANCE=../shared/benchmarks/aa-sipp-m] [SEEDS=3] [OUT=temp dir]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
psoplan=${1:-$here/../build/cli/psoplan}
instance=${2:-$here/../../shared/benchmarks/aa-sipp-m}
seeds=${3:-3}
out=${4:-$(mktemp -d)}
python3 "$here/aa_sipp_m.py" "$instance" "$out" >&2

# `psoplan validate` on SCENARIO PATH [flags]: "valid", or "invalid (kind): message"
judge() {
  local scenario=$1 path=$2; shift 2
  "$psoplan" validate "$scenario" "$path" "$@" --json "$out/judge.json" >/dev/null 2>&1 || true
  python3 -c 'import json,sys
d = json.load(open(sys.argv[1]))
v = d.get("violation")
print("valid" if d.get("valid") else "invalid (%s): %s" % (v["kind"], v["message"]))' "$out/judge.json"
}

# Plans: one line per run into plans.tsv (agent, planner, seed, status, arrival, LB, ms, re-judged).
: >"$out/plans.tsv"
tail -n +2 "$out/agents.tsv" | while IFS=$'\t' read -r id rest; do
  for run in "sipp 1" $(seq -f "pso %g" 1 "$seeds" | tr ' ' :); do
    read -r planner seed <<<"${run/:/ }"
    rep=$out/plan_${id}_${planner}_$seed.json wkt=$out/plan_${id}_${planner}_$seed.wkt
    "$psoplan" plan "$out/agent_$id.json" --planner "$planner" --seed "$seed" --json "$rep" --wkt "$wkt" \
      >/dev/null 2>&1 || true
    again=-; [ -s "$wkt" ] && again=$(judge "$out/agent_$id.json" "$wkt")
    python3 -c 'import json,sys
d = json.load(open(sys.argv[1]))
print("\t".join(map(str, sys.argv[2:5] + [d.get("status"), d.get("arrival_time"), d.get("static_lower_bound"), d.get("time_ms"), sys.argv[5].split(" ")[0]])))' \
      "$rep" "$id" "$planner" "$seed" "$again" >>"$out/plans.tsv"
  done
done

python3 - "$out/agents.tsv" "$out/plans.tsv" "$seeds" <<'EOF'
import csv, statistics, sys
agents = list(csv.DictReader(open(sys.argv[1]), delimiter="\t"))
runs = [r.split("\t") for r in open(sys.argv[2]).read().splitlines()]
print("| agent | r | v | static LB | log, no turns | log, turns | sipp | sipp - log | pso median (best) over %s seeds | pso - log | sipp ms | pso median ms | re-judged valid/total |" % sys.argv[3])
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for a in agents:
    mine = [r for r in runs if r[0] == a["id"]]
    ok = lambda p: [r for r in mine if r[1] == p and r[3] == "ok"]
    sipp, pso = ok("sipp"), ok("pso")
    log = float(a["noturn_duration"])
    lb = next((float(r[5]) for r in mine if r[5] != "None"), float("nan"))
    s = float(sipp[0][4]) if sipp else float("nan")
    p = statistics.median(float(r[4]) for r in pso) if pso else float("nan")
    best = min((float(r[4]) for r in pso), default=float("nan"))
    pms = statistics.median(float(r[6]) for r in pso) if pso else float("nan")
    judged = [r for r in mine if r[3] == "ok"]
    print("| %s | %s | %s | %.6f | %s | %s | %s | %+.6f | %.6f (%.6f) | %+.6f | %.1f | %.1f | %d/%d |" % (
        a["id"], a["radius"], a["speed"], lb, a["noturn_duration"], a["turn_duration"],
        "%.6f" % s if sipp else "no path", s - log, p, best, p - log,
        float(sipp[0][6]) if sipp else float("nan"), pms, sum(r[7] == "valid" for r in judged), len(judged)))
    for r in mine:
        if r[3] != "ok":
            print("|  | %s seed %s: %s |" % (r[1], r[2], r[3]))
EOF

echo
echo "The logs' trajectories judged exactly (agent i against the disks and agents 0..i-1 of the same log):"
echo
echo "| agent | log | as logged | speed relaxed by 1e-6 |"
echo "|---|---|---|---|"
tail -n +2 "$out/agents.tsv" | while IFS=$'\t' read -r id radius speed rest; do
  relaxed=$(python3 -c 'import sys; print(repr(float(sys.argv[1]) * (1 + 1e-6)))' "$speed")
  for kind in noturn turn; do
    scenario=$out/agent_$id.json; [ $kind = turn ] && scenario=$out/agent_$id.turn.json
    [ -f "$out/agent_$id.$kind.wkt" ] || continue
    echo "| $id | $kind | $(judge "$scenario" "$out/agent_$id.$kind.wkt") | $(judge "$scenario" "$out/agent_$id.$kind.wkt" --speed "$relaxed") |"
  done
done
echo
echo "(files in $out)"
