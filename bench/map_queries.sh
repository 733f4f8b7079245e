#!/usr/bin/env bash
# Map queries against a baseline commit, in one run, alternating (the machine is noisy): the
# Iron Harvest map (../shared/benchmarks/iron-harvest), all 2,000 queries, r = 0.03, one thread,
# a prepared world. Per round, planner and build: `prepare` (time, file size), `batch --jobs 1`
# (wall time: reports and files included; peak RSS), and bench/map_queries (each solve() timed
# whole: endpoint checks, planning, exact validation). Then one-shot `psoplan plan` of a short,
# a middle and a long query without a prepared world (process start to exit). Prints the
# medians over the rounds as a table, and compares the two builds' paths.
#   bench/map_queries.sh BASE_COMMIT [ROUNDS=3] [PLANNERS="visibility pso"]
# BASE_COMMIT is built once (git archive, Release, installed into $WORK/base/prefix); this
# tree's build is build/ (configured already: its psoplan and bench/map_queries are built here).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
map=${IRON_HARVEST:-$here/../shared/benchmarks/iron-harvest}
base=${1:?usage: bench/map_queries.sh BASE_COMMIT [ROUNDS] [PLANNERS]}
rounds=${2:-3}
planners=${3:-visibility pso}
work=${WORK:-/tmp/psoplan-map-queries}
mkdir -p "$work"
obstacles=$map/scene_mp_2p_01.obstacles.wkt queries=$map/scene_mp_2p_01.queries.csv

if [ ! -x "$work/base/prefix/bin/psoplan" ] || [ "$(cat "$work/base/commit" 2>/dev/null)" != "$(git -C "$here" rev-parse "$base")" ]; then
  rm -rf "$work/base" && mkdir -p "$work/base/src"
  git -C "$here" archive "$base" | tar -x -C "$work/base/src"
  cmake -S "$work/base/src" -B "$work/base/build" -DCMAKE_BUILD_TYPE=Release -DPSOPLAN_BUILD_TESTS=OFF \
    -DPSOPLAN_BUILD_BENCH=OFF ${CMAKE_ARGS:-} >/dev/null
  cmake --build "$work/base/build" -j "$(nproc)" >/dev/null
  cmake --install "$work/base/build" --prefix "$work/base/prefix" >/dev/null
  git -C "$here" rev-parse "$base" >"$work/base/commit"
fi
# the same bench source, built against the baseline's installed package
mkdir -p "$work/base/mq"
cat >"$work/base/mq/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.16)
project(map_queries_base CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(psoplan REQUIRED)
add_executable(map_queries $here/bench/map_queries.cpp)
target_link_libraries(map_queries PRIVATE psoplan::psoplan)
CMAKE
cmake -S "$work/base/mq" -B "$work/base/mq/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/base/prefix" >/dev/null
cmake --build "$work/base/mq/build" >/dev/null

cmake --build "$here/build" -j "$(nproc)" --target psoplan map_queries >/dev/null
declare -A bin=([base]="$work/base/prefix/bin/psoplan" [new]="$here/build/cli/psoplan")
declare -A mq=([base]="$work/base/mq/build/map_queries" [new]="$here/build/bench/map_queries")
figures=$work/figures.txt
: >"$figures"
seconds() { /usr/bin/time -f "%e %M" "$@" 2>&1 >/dev/null | tail -1; }  # wall s, peak RSS KB
for ((round = 0; round < rounds; ++round)); do
  order="base new"; ((round % 2)) && order="new base"
  for side in $order; do
    read -r t _ < <(seconds "${bin[$side]}" prepare "$obstacles" --radius 0.03 -o "$work/$side.world")
    echo "$side any prepare_s=$t world_mb=$(du -k "$work/$side.world" | awk '{printf "%.2f", $1 / 1024}')" >>"$figures"
    for planner in $planners; do
      rm -rf "$work/$side-$planner"
      read -r t rss < <(seconds "${bin[$side]}" batch "$queries" --obstacles "$obstacles" --radius 0.03 --jobs 1 \
        --planner "$planner" --world "$work/$side.world" --out "$work/$side-$planner")
      echo "$side $planner batch_s=$t batch_rss_mb=$((rss / 1024)) $("${mq[$side]}" "$obstacles" "$queries" \
        "$work/$side.world" 0.03 "$planner" "$work/$side-$planner.paths")" >>"$figures"
    done
    for row in 2 1000 1999; do  # short, middle, long: the CSV is sorted by distance
      IFS=, read -r sx sy gx gy _ < <(sed -n "$((row + 1))p" "$queries")
      t0=$(date +%s%N)
      "${bin[$side]}" plan "$obstacles" --radius 0.03 --start "$sx,$sy" --goal "$gx,$gy" --planner visibility \
        --json "$work/$side-oneshot-$row.json" >/dev/null 2>&1 || true
      echo "$side oneshot_$row oneshot_ms=$((($(date +%s%N) - t0) / 1000000))" >>"$figures"
    done
  done
done
python3 - "$figures" "$work" "$planners" <<'PY'
import collections, statistics, sys
figures, work, planners = sys.argv[1], sys.argv[2], sys.argv[3].split()
values = collections.defaultdict(list)
for line in open(figures):
    side, what, *pairs = line.split()
    for p in pairs:
        k, v = p.split("=")
        values[(side, what, k)].append(float(v))
med = lambda side, what, k: statistics.median(values[(side, what, k)]) if values[(side, what, k)] else float("nan")
print("| figure | baseline | this build | baseline / this |\n|---|---|---|---|")
def row(name, what, k, scale=1.0, fmt="%.3f"):
    b, n = med("base", what, k) * scale, med("new", what, k) * scale
    print(f"| {name} | {fmt % b} | {fmt % n} | {b / n:.2f}x |" if n else f"| {name} | {fmt % b} | {fmt % n} | |")
row("prepare s", "any", "prepare_s", fmt="%.2f")
row("prepared world MB (file)", "any", "world_mb", fmt="%.2f")
for p in planners:
    q = med("new", p, "queries")
    row(f"{p}: solve() median ms (planning + exact validation)", p, "solve_median_ms")
    row(f"{p}: solve() p99 ms", p, "solve_p99_ms")
    row(f"{p}: planning median ms", p, "plan_median_ms")
    row(f"{p}: batch --jobs 1 wall ms per query (reports, files)", p, "batch_s", 1000 / 2000)
    row(f"{p}: batch peak RSS MB", p, "batch_rss_mb", fmt="%.0f")
    for side in ("base", "new"):
        m, p99 = med(side, p, "solve_median_ms"), med(side, p, "solve_p99_ms")
        print(f"|   {p} {side}: p99 / median | {p99 / m:.2f} | valid {med(side, p, 'valid'):.0f} of {q:.0f} | |")
for r in ("2", "1000", "1999"):
    row(f"one-shot plan, query {r}, no prepared world (ms)", f"oneshot_{r}", "oneshot_ms", fmt="%.0f")
# the paths: equal, or (where routes tie) of equal length
import math
for p in planners:
    same = tie = differ = 0
    for a, b in zip(open(f"{work}/base-{p}.paths"), open(f"{work}/new-{p}.paths")):
        if a == b: same += 1; continue
        def length(line):
            v = list(map(float, line.split())); pts = list(zip(v[::2], v[1::2]))
            return sum(math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1))
        la, lb = length(a), length(b)
        if abs(la - lb) <= 1e-9 * max(la, 1): tie += 1
        else: differ += 1
    print(f"\n{p}: paths identical {same}, equal length {tie}, different {differ}")
PY
