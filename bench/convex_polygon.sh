#!/usr/bin/env bash
# One convex polygon of many vertices (issue 32): a regular N-gon of radius 1000 (vertices
# rounded to doubles; their turns are far above rounding, so it stays convex: one convex piece),
# a robot of radius 1 from (-1500, 0) to (1500, 0). Prints validate / render / plan seconds
# (process start to exit, each under a TIMEOUT: "> T" when it did not end) and plan's peak MB.
#   bench/convex_polygon.sh [SIZES="10000 100000 1000000"] [TIMEOUT=300]
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
sizes=${1:-10000 100000 1000000}
limit=${2:-300}
psoplan=${PSOPLAN:-$here/build/cli/psoplan}
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"

gon() {  # gon N > WKT
  awk -v n="$1" 'BEGIN { pi = atan2(0, -1); printf "POLYGON(("
    for (i = 0; i <= n; i++) { k = i % n; printf "%s%.17g %.17g", (i ? ", " : ""), 1000 * cos(2 * pi * k / n), 1000 * sin(2 * pi * k / n) }
    print "))" }'
}
timed() {  # timed OUT_VAR command...: seconds, or "> limit"
  local t0 t1 rc
  t0=$(date +%s.%N)
  timeout "$limit" "$@" >/dev/null 2>"$work/err.txt"; rc=$?
  t1=$(date +%s.%N)
  if [ $rc = 124 ]; then echo "> $limit"; else awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }'; fi
}
echo "| vertices | validate s | render s | plan s | plan peak MB |"
echo "|---:|---:|---:|---:|---:|"
for n in $sizes; do
  gon "$n" >"$work/gon$n.wkt"
  printf 'LINESTRING(-1500 0, -1500 1500, 1500 1500, 1500 0)\n' >"$work/around.wkt"
  v=$(timed "$psoplan" validate "$work/gon$n.wkt" "$work/around.wkt" --radius 1)
  r=$(timed "$psoplan" render "$work/gon$n.wkt" --radius 1 --start=-1500,0 --goal=1500,0 --svg "$work/gon$n.svg")
  p=$(timed /usr/bin/time -f "%M" -o "$work/mem.txt" "$psoplan" plan "$work/gon$n.wkt" --start=-1500,0 --goal=1500,0 --radius 1)
  mb=$(awk '/^[0-9]+$/ { printf "%.0f", $1 / 1024 }' "$work/mem.txt" 2>/dev/null)
  echo "| $n | $v | $r | $p | ${mb:-} |"
done
