#!/usr/bin/env bash
# AA-SIPP(m) and psoplan on new random instances (issue 34's target table), in one run on one
# machine: builds AA-SIPP(m) from the anchors (skipped when its binary exists), generates the
# instances from SEED (32 x 32 random grids and rooms, each without and with dynamic obstacles),
# runs AA-SIPP(m) on each, plans every agent with `psoplan plan --planner sipp` and `--planner pso
# --seed 1` among the obstacles and the earlier agents as AA-SIPP(m) logged them (and BASELINE the
# same way, alternating), judges every plan and AA-SIPP(m)'s own trajectories with `psoplan
# validate`, checks that each robot can stay at its goal after arriving, and prints the tables
# (markdown, stdout; progress on stderr). bench/aa_sipp_m_random.py does the work; see its header.
#
# Usage: bench/aa_sipp_m_random.sh [OUT]
#   OUT             where every per-run file stays (default: a new temp dir)
# Environment:
#   PSOPLAN         psoplan binary (default build/cli/psoplan); it also judges every plan
#   BASELINE        optional second psoplan binary, run the same way in the same run
#   SEED            instance seed (default 1)
#   QUICK=1         2 instances per family, 12 agents each (a minute or two), instead of
#   INSTANCES       instances per family (default 10) and
#   AGENTS          agents per instance (default 24); OBSTACLES dynamic obstacles in +dyn (12)
#   AFTER_ARRIVAL=stay  write "after_arrival": "stay" into the scenarios (off by default: psoplan
#                   846baa5 warns 'unknown field "after_arrival" ignored' and plans as before)
#   ANCHORS         the peers' sources (default ../shared/anchors of the repository)
#   BUILD_ANCHORS   build folder root (default build/anchors; AA-SIPP(m) in its aa-sipp-m/)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
out=${1:-${OUT:-$(mktemp -d)}}
psoplan=${PSOPLAN:-$repo/build/cli/psoplan}
if [ -z "${ANCHORS:-}" ]; then
  for d in "$repo/../shared/anchors" "$repo/../../shared/anchors"; do
    [ -d "$d/aa-sipp-m" ] && { ANCHORS=$d; break; }
  done
fi
src=$(cd "${ANCHORS:?no ../shared/anchors found: set ANCHORS}/aa-sipp-m" && pwd)
build=${BUILD_ANCHORS:-$repo/build/anchors}/aa-sipp-m
mkdir -p "$build"
build=$(cd "$build" && pwd)
case "$build/" in "$(cd "$src/../.." && pwd)/"*) echo "refusing to build inside $(cd "$src/../.." && pwd)" >&2; exit 2;; esac
aasipp=$build/aasipp
if [ ! -x "$aasipp" ]; then
  echo "building AA-SIPP(m) from $src into $build" >&2
  # as BUILD.md says (C++11, -O2); the sources are read where they are, nothing is written there
  (cd "$src" && g++ -std=c++11 -O2 -I. main.cpp tinyxml2.cpp xmlLogger.cpp mission.cpp map.cpp task.cpp config.cpp \
     dynamicobstacles.cpp aa_sipp.cpp constraints.cpp -o "$aasipp.tmp" 2>"$build/build.log") \
    || { cat "$build/build.log" >&2; exit 1; }
  mv "$aasipp.tmp" "$aasipp"
fi
[ -x "$psoplan" ] || { echo "no psoplan at $psoplan (set PSOPLAN)" >&2; exit 1; }
if [ "${QUICK:-0}" = 1 ]; then
  instances=${INSTANCES:-2} agents=${AGENTS:-12}
else
  instances=${INSTANCES:-10} agents=${AGENTS:-24}
fi
args=(--aasipp "$aasipp" --psoplan "$psoplan" --out "$out" --seed "${SEED:-1}" --instances "$instances"
      --agents "$agents" --obstacles "${OBSTACLES:-12}")
[ -n "${BASELINE:-}" ] && args+=(--baseline "$BASELINE")
[ "${AFTER_ARRIVAL:-}" = stay ] && args+=(--after-arrival-stay)
mkdir -p "$out"
python3 "$here/aa_sipp_m_random.py" "${args[@]}" | tee "$out/tables.md"
