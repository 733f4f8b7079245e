#!/usr/bin/env bash
# Random mover fields (issue 34): N = 10, 50, 200, 500 movers in a 50 x 50 box, 5 seeds each, and
# the moving bench's named scenes. Each scene is planned by `psoplan plan --planner sipp` and
# `--planner pso --seed 1` (PSOPLAN, and BASELINE when given: alternately, the order flipped
# per scene), and by build/bench/lattice_reference (a brute-force space-time lattice, every edge
# exact: an upper bound on the optimum) at each spacing of REF_H. Every plan is judged again by
# `PSOPLAN validate` as written and with the hold at the goal appended ((goal, T_end): the robot
# stays at its goal until every mover has stopped). Best known = the earliest arrival over all
# plans valid with the hold. Prints the markdown tables (bench/moving_fields.py table).
#   PSOPLAN=... [BASELINE=...] [QUICK=1] [OUT=dir] [SIZES="10 50 200 500"] [SEEDS=5]
#   [REF_H="0.5 0.25 0.125"] [REF_TIME=60 (s)] [PLAN_MS=60000] bench/moving_fields.sh
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
psoplan=${PSOPLAN:-$here/build/cli/psoplan}
baseline=${BASELINE:-}
reference=${REFERENCE:-$here/build/bench/lattice_reference}
out=${OUT:-$(mktemp -d)}
if [[ -n ${QUICK:-} ]]; then
  sizes=${SIZES:-10 50 200}; seeds=${SEEDS:-2}; ref_h=${REF_H:-0.5}; ref_time=${REF_TIME:-5}
else
  sizes=${SIZES:-10 50 200 500}; seeds=${SEEDS:-5}; ref_h=${REF_H:-0.5 0.25 0.125}; ref_time=${REF_TIME:-60}
fi
plan_ms=${PLAN_MS:-60000}
py="python3 $here/bench/moving_fields.py"
mkdir -p "$out/scenes" "$out/runs"
results=$out/results.jsonl
: > "$results"
for bin in "$psoplan" $baseline "$reference"; do [[ -x $bin ]] || { echo "not executable: $bin" >&2; exit 2; }; done

now_ms() { date +%s%3N; }

# judge SCEN WKT: "valid as written" and "valid with the hold", by PSOPLAN validate (exit 0 = valid)
judge() {
  local scen=$1 wkt=$2 plain=none held=none
  if [[ -s $wkt ]]; then
    "$psoplan" validate "$scen" "$wkt" > "$wkt.verdict" 2>&1 && plain=valid || plain=invalid
    $py hold "$scen" "$wkt" "$wkt.hold"
    "$psoplan" validate "$scen" "$wkt.hold" > "$wkt.hold.verdict" 2>&1 && held=valid || held=invalid
  fi
  echo "$plain $held"
}

# plan GROUP SCEN LABEL BIN PLANNER: one psoplan run, recorded
plan() {
  local group=$1 scen=$2 label=$3 bin=$4 planner=$5 base rc=0 t0 t1
  base=$out/runs/$(basename "$scen" .json).$label.$planner
  rm -f "$base.wkt" "$base.json"
  t0=$(now_ms)
  "$bin" plan "$scen" --planner "$planner" --seed 1 --time-limit "$plan_ms" --json "$base.json" --wkt "$base.wkt" \
    > "$base.log" 2>&1 || rc=$?
  t1=$(now_ms)
  read -r plain held < <(judge "$scen" "$base.wkt")
  $py record "$group" "$(basename "$scen" .json)" "$label" "$planner" "$rc" "$base.json" "$plain" "$held" $((t1 - t0)) >> "$results"
}

# reference GROUP SCEN H: the lattice at spacing H; its WKT already holds the goal, judged the same way
reference() {
  local group=$1 scen=$2 h=$3 base rc=0 t0 t1
  base=$out/runs/$(basename "$scen" .json).ref$h
  rm -f "$base.wkt"
  t0=$(now_ms)
  "$reference" "$scen" --h "$h" --time-limit "$ref_time" --wkt "$base.wkt" > "$base.out" 2> "$base.log" || rc=$?
  t1=$(now_ms)
  read -r plain held < <(judge "$scen" "$base.wkt")
  $py record "$group" "$(basename "$scen" .json)" "lattice h=$h" lattice "$rc" "$base.out" "$plain" "$held" $((t1 - t0)) >> "$results"
}

labels=(today)
bins=("$psoplan")
[[ -n $baseline ]] && labels+=(baseline) && bins+=("$baseline")
k=0
while read -r group scen; do
  order=(0 1)
  (( k % 2 )) && order=(1 0)
  for i in "${order[@]}"; do
    (( i < ${#bins[@]} )) || continue
    for planner in sipp pso; do plan "$group" "$scen" "${labels[$i]}" "${bins[$i]}" "$planner"; done
  done
  for h in $ref_h; do reference "$group" "$scen" "$h"; done
  k=$((k + 1))
  echo "$(date +%T) $(basename "$scen")" >&2
done < <($py gen "$out/scenes" "$sizes" "$seeds")
echo "PSOPLAN=$psoplan${baseline:+ BASELINE=$baseline} sizes=[$sizes] seeds=$seeds REF_H=[$ref_h] REF_TIME=${ref_time}s PLAN_MS=$plan_ms; files in $out"
echo
$py table "$results"
