#!/usr/bin/env bash
# The installed package as a consumer sees it: cmake --install into an empty prefix, the
# examples/cpp project built against it with find_package alone (every public header compiled
# on its own with -Wall -Wextra -Werror), run; the library's path for a scenario and seed is
# bit for bit the one `psoplan plan` writes.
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
cmake -S "$SOURCE/examples/cpp" -B examples -DCMAKE_PREFIX_PATH="$WORK/prefix" >configure.log 2>&1 ||
  { cat configure.log >&2; fail "the examples do not configure against the package"; }
cmake --build examples -j 2 >build.log 2>&1 || { tail -30 build.log >&2; fail "the examples do not build"; }
for scenario in "$SOURCE"/data/env*.json; do
  for seed in 1 7; do
    examples/plan_scenario "$scenario" $seed lib.wkt >report.json || fail "plan_scenario $scenario"
    grep -q '"status": "ok"' report.json || fail "plan_scenario report"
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
# the whole programs of the docs: README.md's example and docs/library.md's, each a cmake and a
# cpp block, built as written against the installed package and run from the repository root
for doc in README.md docs/library.md; do
  dir=program-$(basename "$doc" .md)
  mkdir -p "$dir" && /usr/bin/python3 - "$SOURCE/$doc" "$dir" <<'PY' || fail "$doc: not one cmake and one cpp block"
import re, sys
blocks = re.findall(r"^```(cmake|cpp)\n(.*?)^```", open(sys.argv[1], encoding="utf-8").read(), re.S | re.M)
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
