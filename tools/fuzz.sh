#!/usr/bin/env bash
# Fuzz psoplan's readers and validator with libFuzzer (clang, ASan + UBSan), keeping the corpus.
#   tools/fuzz.sh [SECONDS=600] [TARGET...]    (targets: fuzz_scenario fuzz_wkt fuzz_validate fuzz_api)
# Each target runs SECONDS with its kept corpus tests/fuzz/corpus/<target>; new inputs that add
# coverage are merged back into it (the corpus replays as an ordinary test in every build).
# Crashes, leaks, hangs (> 10 s per input) and trapped property failures are written to
# build-fuzz/artifacts/<target>/ and make the script exit 1.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}; shift || true
targets=("$@"); [ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario fuzz_wkt fuzz_validate fuzz_api)
build=${FUZZ_BUILD:-$here/build-fuzz}
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (tools/setup.sh fuzz installs it)" >&2; exit 2; }
CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPSOPLAN_FUZZ=ON \
  -DPSOPLAN_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
status=0
for t in "${targets[@]}"; do
  corpus=$here/tests/fuzz/corpus/$t fresh=$build/corpus/$t artifacts=$build/artifacts/$t
  mkdir -p "$fresh" "$artifacts"
  echo "== $t: ${seconds} s"
  # -rss_limit_mb: CGAL on a pathological input may need memory, but not this much
  if ! (cd "$build" && "$build/tests/fuzz/$t" "$fresh" "$corpus" -max_total_time="$seconds" -timeout=10 \
          -rss_limit_mb=4096 -max_len=4096 -print_final_stats=1 -artifact_prefix="$artifacts/" \
          >"$build/$t.log" 2>&1); then
    echo "$t: FOUND A FAILURE (see $build/$t.log and $artifacts/)"; status=1
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added" "$build/$t.log" || true
  # keep only inputs that add coverage: merge the fresh ones into the kept corpus
  (cd "$build" && "$build/tests/fuzz/$t" -merge=1 "$corpus" "$fresh" >"$build/$t.merge.log" 2>&1) || true
  echo "$t: kept corpus $(ls "$corpus" | wc -l) inputs"
done
exit $status
