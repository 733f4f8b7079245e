#!/usr/bin/env bash
# `pip install ./python` as docs/python.md says, into a fresh virtualenv with nothing from an index:
# the wheel builds (through the project's CMake, reusing BUILD_DIR, leaving no build in the source
# tree), says in its METADATA what python/pyproject.toml says with CMake's version, installs, and
# works from another folder.
#   check_pip.sh PYTHON SOURCE_DIR BUILD_DIR WORK_DIR
set -u
PYTHON=$1 SOURCE=$2 BUILD=$3 WORK=$4
fail() { echo "FAIL [pip]: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
# the venv sees the system's packages (NumPy) but not a user's own: a psoplan of the same version
# there (tools/setup.sh run puts one) would satisfy the install and be what the checks import
export PYTHONNOUSERSITE=1
"$PYTHON" -m venv --system-site-packages venv || fail "python3 -m venv"
# the build folder as `tools/setup.sh run` names it, relative to the repository root when it is
# inside it: pip runs the backend in python/, which must not make a second build in python/build
build_dir=$BUILD
case $BUILD in "$SOURCE"/*) build_dir=${BUILD#"$SOURCE"/} ;; esac
[ -e "$SOURCE/python/build" ] && had_python_build=1 || had_python_build=0
# the CMake builds inside the source tree apart from BUILD (which pip may use): pip adds none, so
# this test can run beside the others, and a user's checkout stays as it was
source_builds() { find "$SOURCE" \( -path "$SOURCE/.git" -o -path "$BUILD" \) -prune -o -name CMakeCache.txt -print | sort; }
builds_before=$(source_builds)
cache_before=$(stat -c %y "$BUILD/CMakeCache.txt" 2>/dev/null)
PSOPLAN_BUILD_DIR="$build_dir" venv/bin/python -m pip wheel --no-index --no-deps --quiet -w wheels "$SOURCE/python" \
  >pip.log 2>&1 || { tail -30 pip.log >&2; fail "pip wheel ./python"; }
[ $had_python_build = 0 ] && [ -e "$SOURCE/python/build" ] &&
  fail "pip built the library again in python/build (PSOPLAN_BUILD_DIR=$build_dir was not taken from the root)"
new_builds=$(comm -13 <(echo "$builds_before") <(source_builds))
[ -z "$new_builds" ] || fail "pip made a build inside the source tree: $new_builds"
# reused as it is: configuring it again would rewrite files the tests beside this one read
[ -n "$cache_before" ] && [ "$(stat -c %y "$BUILD/CMakeCache.txt")" != "$cache_before" ] &&
  fail "pip configured $BUILD again instead of reusing it (was it built after its CMakeLists.txt changed?)"
wheels=(wheels/*.whl)
[ ${#wheels[@]} = 1 ] && [ -f "${wheels[0]}" ] || fail "pip wheel wrote ${#wheels[@]} wheels: ${wheels[*]}"
# CMake's own reading of the project() line, from BUILD's cache (not the backend's parser)
cmake_version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$BUILD/CMakeCache.txt")
[ -n "$cmake_version" ] || fail "no CMAKE_PROJECT_VERSION in $BUILD/CMakeCache.txt"
venv/bin/python - "${wheels[0]}" "$SOURCE/python/pyproject.toml" "$cmake_version" <<'PY' || fail "the wheel's METADATA"
# the wheel's METADATA says what pyproject.toml says, extras included, with CMake's version
import email.parser, os, sys, tomllib, zipfile
wheel, pyproject, version = sys.argv[1:]
with zipfile.ZipFile(wheel) as z:
    [name] = [n for n in z.namelist() if n.endswith(".dist-info/METADATA")]
    meta = email.parser.Parser().parsestr(z.read(name).decode())
with open(pyproject, "rb") as f:
    project = tomllib.load(f)["project"]
assert "version" not in project, "pyproject.toml has a version of its own: " + project["version"]
assert meta["Version"] == version and os.path.basename(wheel).startswith(f"psoplan-{version}-"), (meta["Version"], wheel)
assert (meta["Name"], meta["Summary"], meta["Requires-Python"]) == \
    (project["name"], project["description"], project["requires-python"]), meta.items()
extras = project["optional-dependencies"]
assert extras and meta.get_all("Provides-Extra") == list(extras), (meta.get_all("Provides-Extra"), extras)
wanted = project["dependencies"] + [f'{r}; extra == "{e}"' for e, rs in extras.items() for r in rs]
assert meta.get_all("Requires-Dist") == wanted, (meta.get_all("Requires-Dist"), wanted)
PY
venv/bin/python -m pip install --no-index --quiet "${wheels[0]}" >>pip.log 2>&1 ||
  { tail -30 pip.log >&2; fail "pip install ${wheels[0]}"; }
venv/bin/python - "$SOURCE/data/env2.json" "$cmake_version" <<'PY' || fail "the installed module does not plan"
import importlib.metadata, sys
import psoplan
assert psoplan.__file__.startswith(sys.prefix + "/"), (psoplan.__file__, sys.prefix)  # the venv's, just installed
assert psoplan.__version__ == importlib.metadata.version("psoplan") == sys.argv[2], psoplan.__version__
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
