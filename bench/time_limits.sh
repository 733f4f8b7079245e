#!/usr/bin/env bash
# How closely each planner holds --time-limit (issue 22, item 4; moving worlds: issue 32, item 10).
# Plans the paper's four scenes and every STEP-th Iron Harvest query (r = 0.03, a prepared world,
# one job) with each planner
# under each limit, and prints per planner and limit: the items, how many stopped at the limit
# (timeout), and the planning time (the report's time_ms) past the limit: median and max. Items
# that are bad input (an Iron Harvest start within r of a wall) are not planned and not counted.
# Then the moving worlds of bench/moving_worlds.py (issue 32, item 10: a mover with 100,000 keys,
# a door of 400 keys, 200 random movers) with sipp and pso under MOVING_LIMITS: per world, planner
# and limit, the status, the report's time_ms, and the whole command's wall time (reading the
# scenario and building the world included), median / max over RUNS runs.
#   bench/time_limits.sh [STEP=40] [LIMITS="0.01 1 5 20"] [PSOPLAN=build/cli/psoplan]
#   PARTS="static moving" MOVING_LIMITS="1 20 2000" RUNS=3: which parts, the moving limits
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
map=${IRON_HARVEST:-$here/../shared/benchmarks/iron-harvest}
step=${1:-40}; limits=${2:-0.01 1 5 20}; psoplan=${3:-$here/build/cli/psoplan}
parts=${PARTS:-static moving}; moving_limits=${MOVING_LIMITS:-1 20 2000}; runs=${RUNS:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

moving_table() {
  /usr/bin/python3 "$here/bench/moving_worlds.py" "$work"
  echo "| world | planner | limit ms | status | time_ms: median | max | wall ms: median | max |"
  echo "|---|---|---|---|---|---|---|---|"
  for world in mover_100k door_400 movers_200; do
    for planner in sipp pso; do
      for limit in $moving_limits; do
        for run in $(seq "$runs"); do
          start=$(date +%s%N)
          "$psoplan" plan "$work/$world.json" --planner "$planner" --time-limit "$limit" \
            --json "$work/$world-$planner-$limit-$run.json" >/dev/null 2>&1 || true
          echo $(( ($(date +%s%N) - start) / 1000 )) >"$work/$world-$planner-$limit-$run.wall"
        done
        /usr/bin/python3 - "$work" "$world" "$planner" "$limit" "$runs" <<'PY'
import json, statistics, sys
work, world, planner, limit, runs = sys.argv[1:]
reports = [json.load(open(f"{work}/{world}-{planner}-{limit}-{k}.json")) for k in range(1, int(runs) + 1)]
walls = [int(open(f"{work}/{world}-{planner}-{limit}-{k}.wall").read()) / 1000 for k in range(1, int(runs) + 1)]
times = [r["time_ms"] for r in reports]
status = "/".join(sorted({r["status"] for r in reports}))
print(f"| {world} | {planner} | {limit} | {status} | {statistics.median(times):.2f} | {max(times):.2f} | "
      f"{statistics.median(walls):.1f} | {max(walls):.1f} |")
PY
      done
    done
  done
}

case " $parts " in *" moving "*) moving_table ;; esac
case " $parts " in *" static "*) ;; *) exit 0 ;; esac
awk -F, -v step="$step" 'NR==1 || (NR-2)%step==0' "$map/scene_mp_2p_01.queries.csv" >"$work/ih.csv"
"$psoplan" prepare "$map/scene_mp_2p_01.obstacles.wkt" --radius 0.03 -o "$work/ih.world" >/dev/null
echo "| inputs | planner | limit ms | items | timeout | ok | past the limit: median ms | max ms |"
echo "|---|---|---|---|---|---|---|---|"
for planner in visibility pso paper; do
  for limit in $limits; do
    for inputs in paper iron-harvest; do
      out=$work/$planner-$limit-$inputs
      if [ $inputs = paper ]; then set -- "$here"/data/env[1-4].json; else set -- "$work/ih.csv" --obstacles "$map/scene_mp_2p_01.obstacles.wkt" --radius 0.03 --world "$work/ih.world"; fi
      "$psoplan" batch "$@" --out "$out" --jobs 1 --planner "$planner" --time-limit "$limit" >/dev/null 2>&1 || true
      /usr/bin/python3 - "$out/results.jsonl" "$limit" "$planner" "$inputs" <<'PY'
import json, statistics, sys
rows = [r for r in map(json.loads, open(sys.argv[1])) if "time_ms" in r]  # (bad input: not planned)
limit = float(sys.argv[2])
over = sorted(max(0.0, r["time_ms"] - limit) for r in rows)
count = lambda s: sum(r["status"] == s for r in rows)
print(f"| {sys.argv[4]} | {sys.argv[3]} | {sys.argv[2]} | {len(rows)} | {count('timeout')} | {count('ok')} | "
      f"{statistics.median(over):.3f} | {over[-1]:.3f} |")
PY
    done
  done
done
