#!/usr/bin/env bash
# Regenerates docs/figures/, the figures of README.md and docs/*.md, with the commands written here:
#   tools/figures.sh [PSOPLAN=build/cli/psoplan]
set -euo pipefail
cd "$(dirname "$0")/.."
psoplan=${1:-build/cli/psoplan}
out=docs/figures
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
for e in 1 2 3 4; do  # the paper's four environments, the paper's planner and parameters
  "$psoplan" plan data/env$e.json --planner paper --svg $out/env$e.svg --wkt "$work/paper$e.wkt" >/dev/null
done
"$psoplan" plan data/env1.json --planner pso --clearance-weight 5 --wkt "$work/pso.wkt" >/dev/null
"$psoplan" plan data/env1.json --planner visibility --wkt "$work/visibility.wkt" >/dev/null
"$psoplan" render data/env1.json --path "$work/paper1.wkt:paper" --path "$work/pso.wkt:pso (clearance 5)" \
  --path "$work/visibility.wkt:visibility" --svg $out/env1_planners.svg --width 85mm --title "env1: three planners"
"$psoplan" plan data/env2.json --planner pso --clearance-weight 5 --seeds 1-10 --convergence-svg $out/env2_convergence.svg >/dev/null
"$psoplan" plan data/env2.json --planner paper --convergence-svg $out/env2_paper_convergence.svg >/dev/null
"$psoplan" plan data/env1.json --planner paper --swarm-strip $out/env1_paper_swarm_strip.svg \
  --swarm-svg $out/env1_paper_swarm.svg >/dev/null
"$psoplan" plan data/env2.json --planner pso --clearance-weight 5 --swarm-strip $out/env2_pso_swarm_strip.svg \
  --swarm-svg $out/env2_pso_swarm.svg >/dev/null
"$psoplan" plan data/moving_crossing.json --planner sipp --wkt "$work/crossing.wkt" --svg $out/moving_crossing_plan.svg \
  --animation-svg $out/moving_crossing_animation.svg --instants-svg $out/moving_crossing_instants.svg >/dev/null
ls $out
