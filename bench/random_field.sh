#!/usr/bin/env bash
# One-shot queries across large random fields: N obstacles (convex polygons and circles, about
# one per 9 square units, so 2,500 fill 150 x 150), a disk robot of radius 0.2, one long
# diagonal query per field (visibility), process start to exit. With a second binary, both run alternately
# on the same files and the table gives the ratio of the medians of the runs.
#   bench/random_field.sh [SIZES="2500 5000 10000"] [BASELINE_PSOPLAN] [SEED=1] [RUNS=3]
#   bench/random_field.sh --scene N SEED   (the field's scenario JSON alone, on stdout)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sizes=${1:-2500 5000 10000}
baseline=${2:-}
seed=${3:-1}
runs=${4:-3}
psoplan=${PSOPLAN:-$here/build/cli/psoplan}
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"

field() {  # field N SEED > scenario JSON: obstacles kept 3 units clear of the query's corners
  python3 - "$1" "$2" <<'PY'
import json, math, random, sys
n, seed = int(sys.argv[1]), int(sys.argv[2])
rnd = random.Random(seed * 1000003 + n)
side = 3 * math.sqrt(n)
obstacles = []
while len(obstacles) < n:
    x, y, size = rnd.uniform(0, side), rnd.uniform(0, side), rnd.uniform(0.3, 1.2)
    if min(math.hypot(x - 1, y - 1), math.hypot(x - side + 1, y - side + 1)) < 3:
        continue
    if rnd.random() < 0.3:
        obstacles.append({"circle": [round(x, 6), round(y, 6), round(size / 2, 6)]})
    else:
        angles = sorted(rnd.uniform(0, 2 * math.pi) for _ in range(rnd.randint(3, 7)))
        pts = [(x + size * math.cos(a), y + size * math.sin(a)) for a in angles]
        pts.append(pts[0])
        obstacles.append("POLYGON((" + ", ".join(f"{px:.6f} {py:.6f}" for px, py in pts) + "))")
print(json.dumps({"name": f"field_{n}", "start": [1, 1], "goal": [side - 1, side - 1], "robot_radius": 0.2,
                  "obstacles": obstacles}))
PY
}

if [ "$sizes" = --scene ]; then
  field "$2" "$3"
  exit 0
fi

one_shot() {  # one_shot BINARY SCENARIO JSON_OUT -> wall-clock ms
  local t0 t1
  t0=$(date +%s%N)
  "$1" plan "$2" --planner visibility --json "$3" >/dev/null 2>"$3.err" || true
  t1=$(date +%s%N)
  echo $(( (t1 - t0) / 1000000 ))
}

echo "| obstacles | field side | status | length | this binary ms (C-space ms, plan ms) |${baseline:+ baseline ms | baseline / this |}"
echo "|---|---|---|---|---|${baseline:+---|---|}"
for n in $sizes; do
  scenario=$work/field_$n.json
  field "$n" "$seed" >"$scenario"
  side=$(python3 -c "import math; print(3 * math.sqrt($n))")
  new=() old=()
  for ((k = 0; k < runs; ++k)); do
    [ -n "$baseline" ] && old+=("$(one_shot "$baseline" "$scenario" "$work/old_$n.json")")
    new+=("$(one_shot "$psoplan" "$scenario" "$work/new_$n.json")")
  done
  median() { printf '%s\n' "$@" | sort -n | awk '{v[NR] = $1} END {print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
  read -r status length cms pms < <(python3 - "$work/new_$n.json" <<'PY'
import json, sys
try:
    j = json.load(open(sys.argv[1]))
    print(j["status"], "%.4f" % j["length"] if j.get("length") else "-", "%.0f" % j["cspace_ms"], "%.0f" % j["time_ms"])
except Exception as e:
    print("error - - -")
PY
)
  row="| $n | $(printf '%.0f' "$side") | $status | $length | $(median "${new[@]}") ($cms, $pms) |"
  if [ -n "$baseline" ]; then
    b=$(median "${old[@]}"); m=$(median "${new[@]}")
    row+=" $b | $(awk -v b="$b" -v m="$m" 'BEGIN{printf "%.1fx", b / m}') |"
  fi
  echo "$row"
done
echo "(each time the median of $runs runs; files in $work)"
