#!/usr/bin/env bash
# How closely each planner holds --time-limit (issue 22, item 4). Plans the paper's four scenes
# and every STEP-th Iron Harvest query (r = 0.03, a prepared world, one job) with each planner
# under each limit, and prints per planner and limit: the items, how many stopped at the limit
# (timeout), and the planning time (the report's time_ms) past the limit: median and max. Items
# that are bad input (an Iron Harvest start within r of a wall) are not planned and not counted.
#   bench/time_limits.sh [STEP=40] [LIMITS="0.01 1 5 20"] [PSOPLAN=build/cli/psoplan]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
map=${IRON_HARVEST:-$here/../shared/benchmarks/iron-harvest}
step=${1:-40}; limits=${2:-0.01 1 5 20}; psoplan=${3:-$here/build/cli/psoplan}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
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
