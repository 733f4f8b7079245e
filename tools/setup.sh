#!/usr/bin/env bash
# psoplan set-up on Debian 12: installs what is missing, builds, then
#   tools/setup.sh run    builds the library, the CLI and the Python module (not the tests or
#                         benches), installs psoplan into PREFIX (default /usr/local) and plans
#                         the paper's four environments into out/ (SVG, WKT, JSON)
#   tools/setup.sh test      runs the whole test suite, then again under ASan + UBSan (build-asan/)
#   tools/setup.sh sanitize  only the ASan + UBSan build and run of the suite
#   tools/setup.sh bench     also installs OMPL (for the comparison) and prints the bench tables
#   tools/setup.sh fuzz [SECONDS] [TARGET...]  also installs clang, then runs tools/fuzz.sh
#   tools/setup.sh slurm     also installs slurm-wlm and munge, then runs a real Slurm batch on a
#                            one-node cluster the test starts and stops (tests/slurm/check_slurm.sh)
# BUILD_DIR (default build) and BUILD_TYPE (default Release) may be set in the environment;
# PSOPLAN_SKIP_SANITIZE=1 leaves the sanitizer pass out of `test`.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-run}
BUILD_DIR=${BUILD_DIR:-build}
BUILD_TYPE=${BUILD_TYPE:-Release}

packages=(g++ cmake make libcgal-dev libgmp-dev libmpfr-dev libboost-dev nlohmann-json3-dev libcli11-dev
          python3 pybind11-dev python3-dev python3-numpy python3-pip python3-venv python3-shapely)
# what only the suite needs: Catch2, sharded batches, pytest, the figures' checks (SVG 1.1 DTD,
# PNG diff, one font)
[ "$mode" = run ] || packages+=(catch2 libxml2-utils librsvg2-bin parallel python3-pytest
                                w3c-sgml-lib python3-pil fonts-dejavu-core)
[ "$mode" = bench ] && packages+=(libompl-dev libeigen3-dev)
[ "$mode" = fuzz ] && packages+=(clang libclang-rt-14-dev)
[ "$mode" = slurm ] && packages+=(slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ "$mode" = fuzz ]; then
  shift
  exec tools/fuzz.sh "$@"
fi
jobs=$(nproc 2>/dev/null || echo 2)
sanitized_suite() {  # the whole suite (unit, CLI, fuzz corpus replay) under ASan + UBSan
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPSOPLAN_SANITIZE=ON \
    -DPSOPLAN_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan -j "$jobs"
  ctest --test-dir build-asan --output-on-failure -j "$jobs"
}
if [ "$mode" = sanitize ]; then
  sanitized_suite
  exit 0
fi
# the Python module is built for Debian's python3, whose numpy, Shapely and pytest set-up installed
python=/usr/bin/python3
# `run` builds what it installs and runs (the library, the CLI, the Python module); the tests and
# benches are built by the modes that run them
suite=ON
[ "$mode" = run ] && suite=OFF
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DPSOPLAN_BUILD_PYTHON=ON \
  -DPSOPLAN_BUILD_TESTS=$suite -DPSOPLAN_BUILD_BENCH=$suite \
  -DPython3_EXECUTABLE="$python" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$jobs"

case $mode in
run)
  # installed, `psoplan ...` works as the docs write it (PREFIX=... to install elsewhere)
  prefix=${PREFIX:-/usr/local}
  if [ -w "$prefix" ] || [ "$(id -u)" = 0 ]; then
    cmake --install "$BUILD_DIR" --prefix "$prefix" >/dev/null && echo "setup: installed psoplan into $prefix"
  else
    echo "setup: $prefix is not writable: not installed (set PREFIX, e.g. PREFIX=\$HOME/.local)"
  fi
  # `import psoplan` for Debian's python3 (the user site). The module built above is reused: pip
  # runs the backend in python/, so the build folder goes by its absolute path (a relative one
  # made pip build the whole library a second time, in python/build).
  PSOPLAN_BUILD_DIR="$(cd "$BUILD_DIR" && pwd)" "$python" -m pip install --quiet --user --break-system-packages \
    --no-index --no-deps --force-reinstall --root-user-action=ignore ./python
  tools/which_python.sh "$python"
  mkdir -p out
  for scenario in data/env1.json data/env2.json data/env3.json data/env4.json; do
    name=$(basename "$scenario" .json)
    "$BUILD_DIR"/cli/psoplan plan "$scenario" --planner paper --compare-optimal --svg "out/$name.svg" --wkt "out/$name.wkt" \
      --json "out/$name.json" --cspace-wkt "out/$name.cspace.wkt"
  done
  echo "setup: figures, paths and reports are in out/"
  ;;
bench)
  "$BUILD_DIR"/bench/paper_bench 5
  "$BUILD_DIR"/bench/optimal_bench 20 5 1
  "$BUILD_DIR"/bench/moving_bench
  ;;
test)
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$jobs"
  [ "${PSOPLAN_SKIP_SANITIZE:-0}" = 1 ] || sanitized_suite
  ;;
slurm)
  # the daemons run as root on this machine only, on their own ports; the test stops them
  [ "$(id -u)" = 0 ] || { echo "setup: slurm: the test starts slurmd, which needs root" >&2; exit 2; }
  map=${IRON_HARVEST:-../shared/benchmarks/iron-harvest}
  bash tests/slurm/check_slurm.sh "$BUILD_DIR"/cli/psoplan "$map" "$BUILD_DIR"/slurm-test
  ;;
*)
  echo "usage: tools/setup.sh run|test|sanitize|bench|fuzz|slurm" >&2
  exit 2
  ;;
esac
