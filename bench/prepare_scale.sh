#!/usr/bin/env bash
# How a prepared world grows: random fields of N obstacles (bench/random_field.sh's, r = 0.2),
# `psoplan prepare` timed (wall, peak RSS) and its file's size, then one query planned from it
# (`plan --world`, peak RSS: the prepared world in memory). With a second binary, the same for
# it, alternately.
#   bench/prepare_scale.sh [SIZES="1000 10000 50000"] [BASELINE_PSOPLAN] [SEED=1]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sizes=${1:-1000 10000 50000}
baseline=${2:-}
seed=${3:-1}
psoplan=${PSOPLAN:-$here/build/cli/psoplan}
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"
measure() {  # BINARY SCENARIO TAG -> "prepare_s rss_mb file_mb plan_rss_mb"
  /usr/bin/time -o "$work/$3.prepare.time" -f "%e %M" "$1" prepare "$2" -o "$work/$3.world" >/dev/null
  echo 0 >"$work/$3.plan.time"
  # (the one query is skipped past PLAN_MAX obstacles: a one-shot search of a 50,000-obstacle
  # field takes minutes, whatever the file)
  [ "$n" -le "${PLAN_MAX:-10000}" ] && { /usr/bin/time -o "$work/$3.plan.time" -f "%M" "$1" plan "$2" --world "$work/$3.world" \
    --planner visibility --json "$work/$3.json" >/dev/null 2>&1 || true; }
  tail -1 "$work/$3.prepare.time" | awk -v f="$(du -k "$work/$3.world" | cut -f1)" -v p="$(tail -1 "$work/$3.plan.time")" \
    '{ printf "%.2f | %.0f | %.1f | %.0f", $1, $2 / 1024, f / 1024, p / 1024 }'
}
echo "| obstacles | vertices | prepare s | prepare peak RSS MB | file MB | plan --world peak RSS MB |${baseline:+ baseline: prepare s | RSS MB | file MB | plan RSS MB |}"
echo "|---|---|---|---|---|---|${baseline:+---|---|---|---|}"
for n in $sizes; do
  scenario=$work/field_$n.json
  "$here/bench/random_field.sh" --scene "$n" "$seed" >"$scenario"
  vertices=$(python3 -c "
import json, sys
j = json.load(open(sys.argv[1]))
print(sum(1 if isinstance(o, dict) else o.count(',') for o in j['obstacles']))" "$scenario")
  row="| $n | $vertices | $(measure "$psoplan" "$scenario" new_$n) |"
  [ -n "$baseline" ] && row+=" $(measure "$baseline" "$scenario" old_$n) |"
  echo "$row"
done
echo "(a circle counts as one vertex; files in $work)"
