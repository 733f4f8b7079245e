#!/usr/bin/env bash
# `pip install ./python` as docs/python.md says, into a fresh virtualenv with nothing from an index:
# the wheel builds (through the project's CMake, reusing BUILD_DIR), installs, and works from
# another folder.
#   check_pip.sh PYTHON SOURCE_DIR BUILD_DIR WORK_DIR
set -u
PYTHON=$1 SOURCE=$2 BUILD=$3 WORK=$4
fail() { echo "FAIL [pip]: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
"$PYTHON" -m venv --system-site-packages venv || fail "python3 -m venv"
# the build folder as `tools/setup.sh run` names it, relative to the repository root when it is
# inside it: pip runs the backend in python/, which must not make a second build in python/build
build_dir=$BUILD
case $BUILD in "$SOURCE"/*) build_dir=${BUILD#"$SOURCE"/} ;; esac
[ -e "$SOURCE/python/build" ] && had_python_build=1 || had_python_build=0
PSOPLAN_BUILD_DIR="$build_dir" venv/bin/python -m pip install --no-index --quiet "$SOURCE/python" >pip.log 2>&1 ||
  { tail -30 pip.log >&2; fail "pip install ./python"; }
[ $had_python_build = 0 ] && [ -e "$SOURCE/python/build" ] &&
  fail "pip built the library again in python/build (PSOPLAN_BUILD_DIR=$build_dir was not taken from the root)"
venv/bin/python - "$SOURCE/data/env2.json" <<'PY' || fail "the installed module does not plan"
import sys
import psoplan
assert "site-packages" in psoplan.__file__, psoplan.__file__
plan = psoplan.load_scenario(sys.argv[1]).plan(seed=3)
assert plan.status == "ok" and plan.valid, plan
print("installed psoplan", psoplan.__version__, "plans env2:", round(plan.length, 6))
PY
# set-up names the interpreter that has psoplan, and warns when the python3 first on PATH is
# another one that cannot import it (here: an isolated interpreter, which sees no venv or user site)
mkdir -p other && printf '#!/bin/sh\nexec %s -I "$@"\n' "$PYTHON" >other/python3 && chmod +x other/python3
PATH="$WORK/other:$PATH" bash "$SOURCE/tools/which_python.sh" "$WORK/venv/bin/python" >which.txt
grep -q "^setup: psoplan is importable from $WORK/venv/bin/python\$" which.txt || fail "which_python: $(cat which.txt)"
grep -q "^setup: note: the python3 first on PATH ($WORK/other/python3) cannot import psoplan" which.txt ||
  fail "which_python does not warn of another python3: $(cat which.txt)"
PATH="$WORK/venv/bin:$PATH" bash "$SOURCE/tools/which_python.sh" "$WORK/venv/bin/python" >which.txt
grep -q "note" which.txt && fail "which_python warns though python3 on PATH has psoplan: $(cat which.txt)"
echo "ok [pip]"
