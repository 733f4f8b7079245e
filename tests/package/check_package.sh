#!/usr/bin/env bash
# The installed package as a consumer sees it: cmake --install into an empty prefix, the
# examples/cpp project built against it with find_package alone (every public header compiled
# on its own with -Wall -Wextra -Werror), run; the library's path for a scenario and seed is
# bit for bit the one `psoplan plan` writes. And the API boundary: cli/ and python/ include only
# installed headers and are compiled without any library's internal (src/) include folder.
#   check_package.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -u
BUILD=$1 SOURCE=$2 WORK=$3
fail() { echo "FAIL [package]: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
cmake --install "$BUILD" --prefix "$WORK/prefix" >install.log || fail "cmake --install"
for f in bin/psoplan include/psoplan/psoplan.h lib/cmake/psoplan/psoplanConfig.cmake \
         lib/cmake/psoplan/psoplanConfigVersion.cmake; do
  [ -e "prefix/$f" ] || fail "prefix/$f not installed"
done
grep -rl '#include <CGAL\|#include "CGAL' prefix/include && fail "a public header includes CGAL"
grep -rhn '#include "psoplan/' prefix/include | sed 's/.*#include "\([^"]*\)".*/\1/' | sort -u | while read -r h; do
  [ -e "prefix/include/$h" ] || fail "an installed header includes $h, which is not installed"
done || exit 1
# cli/ and python/ are built against the public headers alone: every psoplan/ header they include
# is installed, and their targets' include paths name no library's src/ (internal headers).
for f in "$SOURCE"/cli/*.cpp "$SOURCE"/cli/*.h "$SOURCE"/python/src/*.cpp; do
  sed -n 's/^#include "\(psoplan\/[^"]*\)".*/\1/p' "$f" | while read -r h; do
    [ -e "prefix/include/$h" ] || fail "$f includes $h, which is internal (not installed)"
  done || exit 1
done
# (a Makefile build: flags.make; a Ninja build: build.ninja's INCLUDES of the target's first source)
include_flags() {  # TARGET_DIR SOURCE_OBJECT
  if [ -e "$BUILD/$1/flags.make" ]; then grep '^CXX_INCLUDES' "$BUILD/$1/flags.make"
  elif [ -e "$BUILD/build.ninja" ]; then grep -A12 "^build $1/$2:" "$BUILD/build.ninja" | grep -m1 '^ *INCLUDES'
  fi
}
for target in cli/CMakeFiles/psoplan.dir:main.cpp.o python/CMakeFiles/_psoplan.dir:src/module.cpp.o; do
  dir=${target%%:*} object=${target#*:}
  [ -d "$BUILD/$dir" ] || { [ "$dir" = python/CMakeFiles/_psoplan.dir ] && continue; fail "no $BUILD/$dir"; }
  flags=$(include_flags "$dir" "$object")
  [ -n "$flags" ] || fail "$dir: its include folders are not found in the build files"
  internal=$(echo "$flags" | tr ' ' '\n' | grep -E "^-I$SOURCE/[a-z]+/src\$")
  [ -z "$internal" ] || fail "$dir is built with an internal include folder: $internal"
done
# a program written for an earlier minor version (0.x changes the API between minors) is stopped at
# find_package, with a message that names this version and where to read what changed
mkdir -p old-program
# (this prefix alone: a psoplan installed elsewhere, say an older one in /usr/local, would answer)
printf 'cmake_minimum_required(VERSION 3.18)\nproject(old NONE)\nfind_package(psoplan 0.3 REQUIRED PATHS "%s" NO_DEFAULT_PATH)\n' \
  "$WORK/prefix" >old-program/CMakeLists.txt
version=$(sed -n 's/^#define PSOPLAN_VERSION "\(.*\)"$/\1/p' prefix/include/psoplan/version.h)
[ -n "$version" ] && [ "$version" != 0.3.0 ] || fail "version.h: PSOPLAN_VERSION is '$version'"
cmake -S old-program -B old-program/build >old.log 2>&1 && fail "find_package(psoplan 0.3) accepted psoplan $version"
tr -s ' \n' '  ' <old.log >old.txt  # CMake wraps its messages
grep -q "psoplan $version .* does not meet the request for psoplan 0.3: " old.txt && grep -q 'docs/changes.md' old.txt ||
  { cat old.log >&2; fail "find_package(psoplan 0.3): no message naming $version and docs/changes.md"; }
cmake -S "$SOURCE/examples/cpp" -B examples -DCMAKE_PREFIX_PATH="$WORK/prefix" >configure.log 2>&1 ||
  { cat configure.log >&2; fail "the examples do not configure against the package"; }
cmake --build examples -j 2 >build.log 2>&1 || { tail -30 build.log >&2; fail "the examples do not build"; }
for scenario in "$SOURCE"/data/env*.json; do
  for seed in 1 7; do
    examples/plan_scenario "$scenario" $seed lib.wkt >report.json || fail "plan_scenario $scenario"
    grep -q '"status": "ok"' report.json || fail "plan_scenario report"
    grep -q '"convergence": \[' report.json || fail "plan_scenario report: no convergence series (its trace)"
    prefix/bin/psoplan plan "$scenario" --seed $seed --wkt cli.wkt >/dev/null || fail "installed psoplan plan"
    cmp -s lib.wkt cli.wkt || fail "$scenario seed $seed: the library's path differs from psoplan plan's"
    examples/validate_path "$scenario" cli.wkt >verdict.txt || fail "validate_path"
    grep -q '^valid' verdict.txt || fail "validate_path verdict"
  done
done
echo 'LINESTRING(0 0, 3.5 9)' >straight.wkt
examples/validate_path "$SOURCE/data/env1.json" straight.wkt >verdict.txt
[ $? = 1 ] && grep -q '^invalid: segment 0' verdict.txt || fail "validate_path accepts a path through obstacles"
examples/many_threads 120 3 || fail "many_threads"
# the umbrella alone: World, solve and a figure
examples/draw_plan "$SOURCE/data/env1.json" figure.svg || fail "draw_plan"
grep -q '<polyline\|<path' figure.svg && grep -q '</svg>' figure.svg || fail "draw_plan drew no path"
# a moving obstacle: sipp goes round it (arrives after the static bound 10), the too-early path is judged invalid
examples/moving_obstacles >moving.txt || fail "moving_obstacles"
grep -Eq '^arrives at 1[0-9]\.[0-9]+ \(no plan before 10\)$' moving.txt || fail "moving_obstacles: $(tail -2 moving.txt)"
grep -q 'comes closer than r to moving obstacle 0 (cart) between t = ' moving.txt || fail "moving_obstacles: no violation: $(tail -1 moving.txt)"
# the library's batch: its results.jsonl is the CLI's, but for the times
examples/batch_queries "$SOURCE/data/queries.csv" lib-batch >lib-batch.txt || fail "batch_queries"
prefix/bin/psoplan batch "$SOURCE/data/queries.csv" --planner visibility --out cli-batch >/dev/null 2>&1 || fail "installed psoplan batch"
strip_times() { sed -E 's/"(time_ms|cspace_ms)":[0-9.e+-]+,?//g; s/,"line_hash":"[^"]*"//' "$1"; }  # (line_hash seals the times)
[ "$(strip_times lib-batch/all/results.jsonl)" = "$(strip_times cli-batch/results.jsonl)" ] || fail "batch_queries: results differ from psoplan batch's"
[ "$(strip_times lib-batch/merged/results.jsonl)" = "$(strip_times cli-batch/results.jsonl)" ] || fail "batch_queries: merged shards differ"
# docs/library.md's batch example is the one built here, line for line
/usr/bin/python3 - "$SOURCE/docs/library.md" "$SOURCE/examples/cpp/batch_queries.cpp" <<'PY' || fail "docs/library.md: its batch block is not examples/cpp/batch_queries.cpp's"
import re, sys
doc, example = (open(f, encoding="utf-8").read() for f in sys.argv[1:])
block = re.search(r"^<!-- not run by the README test: examples/cpp/batch_queries\.cpp.*?-->\n```cpp\n(.*?)^```", doc, re.S | re.M)
body = re.search(r"^  // batch: begin\n(.*?)^  // batch: end\n", example, re.S | re.M)
strip = lambda text: "\n".join(line[2:] if line.startswith("  ") else line for line in text.split("\n"))
sys.exit(0 if block and body and block.group(1) == strip(body.group(1)) else 1)
PY
# the whole programs of the docs: README.md's example and docs/library.md's, each a cmake and a
# cpp block, built as written against the installed package and run from the repository root
for doc in README.md docs/library.md; do
  dir=program-$(basename "$doc" .md)
  mkdir -p "$dir" && /usr/bin/python3 - "$SOURCE/$doc" "$dir" <<'PY' || fail "$doc: not one cmake and one cpp block"
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
# a block the README test leaves out is not the program either (docs/library.md's batch excerpt)
text = re.sub(r"^<!-- not run by the README test: .*?-->\n```.*?^```", "", text, flags=re.S | re.M)
blocks = re.findall(r"^```(cmake|cpp)\n(.*?)^```", text, re.S | re.M)
langs = sorted(lang for lang, _ in blocks)
if langs != ["cmake", "cpp"]:
    sys.exit(f"{sys.argv[1]}: cmake and cpp blocks: {langs}")
for lang, body in blocks:
    open(sys.argv[2] + ("/CMakeLists.txt" if lang == "cmake" else "/main.cpp"), "w").write(body)
PY
  cmake -S "$dir" -B "$dir/build" -DCMAKE_PREFIX_PATH="$WORK/prefix" -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" \
    >"$dir.log" 2>&1 && cmake --build "$dir/build" >>"$dir.log" 2>&1 || { tail -30 "$dir.log" >&2; fail "$doc: its program does not build"; }
  (cd "$SOURCE" && "$WORK/$dir/build/app") >"$dir.out" || fail "$doc: its program fails"
  grep -Eq '^[0-9]+\.[0-9]+$' "$dir.out" || fail "$doc: its program prints no length: $(cat "$dir.out")"
done
echo "ok [package]"
