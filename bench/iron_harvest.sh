#!/usr/bin/env bash
# The Iron Harvest map (../shared/benchmarks/iron-harvest): plan every STEP-th of its 2,000
# queries with a disk robot of radius 0.03 in one `psoplan batch`, then compare each path with
# the query's exact point-robot optimum (a lower bound for any r > 0).
#   bench/iron_harvest.sh [STEP=7] [JOBS=2] [extra psoplan flags...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
map=${IRON_HARVEST:-$here/../shared/benchmarks/iron-harvest}
step=${1:-7}; jobs=${2:-2}; shift $(( $# > 2 ? 2 : $# )) || true
work=${WORK:-$(mktemp -d)}
mkdir -p "$work"
# the shipped CSV's rows as they are (every STEP-th): --obstacles and --radius stand in for the
# columns it lacks, and point_robot_optimum is carried into results.jsonl
awk -v step="$step" 'NR==1 || (NR-2)%step==0' "$map/scene_mp_2p_01.queries.csv" >"$work/queries.csv"
[ "${SKIP_RUN:-0}" = 1 ] || /usr/bin/time -v "$here/build/cli/psoplan" batch "$work/queries.csv" \
  --obstacles "$map/scene_mp_2p_01.obstacles.wkt" --radius 0.03 --out "$work/out" --jobs "$jobs" "$@" \
  >"$work/summary.txt" 2>"$work/stderr.txt" || true
cat "$work/summary.txt"
grep -E "Maximum resident set size|Elapsed" "$work/stderr.txt" || true
# gap to the point-robot optimum, planning time, and validity, from results.jsonl (POSIX awk)
grep '"status":"ok"' "$work/out/results.jsonl" | awk '
  { match($0, /"length":[-0-9.e+]+/); len = substr($0, RSTART + 9, RLENGTH - 9)
    match($0, /"point_robot_optimum":"[-0-9.e+]+"/); opt = substr($0, RSTART + 23, RLENGTH - 24)
    match($0, /"time_ms":[-0-9.e+]+/); t = substr($0, RSTART + 10, RLENGTH - 10)
    match($0, /"cspace_ms":[-0-9.e+]+/); c = substr($0, RSTART + 12, RLENGTH - 12)
    valid = ($0 ~ /"valid":true/)
    # the CSV prints optima rounded to a fixed number of decimals: shorter than the optimum
    # means shorter than the printed value minus half its last digit
    dot = index(opt, "."); decimals = dot ? length(opt) - dot : 0; tol = 0.5 * 10 ^ (-decimals)
    printf "%.12g %.6f %d %d %.3f\n", len / opt - 1, t, valid, (len + 0 < opt - tol), c }' >"$work/stats.txt"
n=$(wc -l <"$work/stats.txt")
pick() { sort -g -k"$1","$1" "$work/stats.txt" | awk -v k="$1" -v q="$2" -v n="$n" 'NR == int(q * (n - 1)) + 1 { print $k }'; }
echo "ok paths: $n, exactly valid: $(awk '{s += $3} END {print s}' "$work/stats.txt"), shorter than the point-robot optimum (beyond the CSV's rounding): $(awk '{s += $4} END {print s}' "$work/stats.txt")"
echo "gap to point-robot optimum: median $(pick 1 0.5 | awk '{printf "%.4f %%", 100 * $1}'), max $(pick 1 1 | awk '{printf "%.4f %%", 100 * $1}')"
echo "planning ms per query: median $(pick 2 0.5), p90 $(pick 2 0.9), p99 $(pick 2 0.99), max $(pick 2 1); C-space built once in $(head -1 "$work/stats.txt" | awk '{print $5}') ms"
echo "work folder: $work"
