#!/usr/bin/env bash
# Says which interpreter has psoplan, and whether the python3 first on PATH can import it (a
# pyenv or venv python3 first on PATH is another interpreter, often without psoplan or NumPy).
# tools/setup.sh run calls it; tests/package/check_pip.sh tests it.
#   tools/which_python.sh PYTHON
python=$1
echo "setup: psoplan is importable from $python"
first=$(command -v python3 || true)
[ -n "$first" ] || exit 0
if ! (cd / && "$first" -c 'import psoplan' >/dev/null 2>&1); then
  echo "setup: note: the python3 first on PATH ($first) cannot import psoplan: run $python for psoplan"
fi
