"""Every ```python block of README.md runs as written, from a folder holding the repository's
data/ (as from the repository root, but writing its files elsewhere); one that fails fails."""
import os
import re
import subprocess
import sys

import pytest

import psoplan

DATA = os.path.abspath(os.environ.get("PSOPLAN_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data")))
README = os.path.join(os.path.dirname(DATA), "README.md")


def python_blocks(markdown):
    return re.findall(r"^```python\n(.*?)^```$", markdown, flags=re.M | re.S)


def run_block(code, folder):
    """Runs the code in `folder` (with data/) on the psoplan this test imports."""
    os.symlink(DATA, os.path.join(folder, "data"))
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(psoplan.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([package_parent, os.environ.get("PYTHONPATH", "")]))
    return subprocess.run([sys.executable, "-c", code], cwd=folder, env=env, capture_output=True, text=True,
                          timeout=600)


BLOCKS = python_blocks(open(README, encoding="utf-8").read())


def test_the_readme_has_python_blocks():
    assert len(BLOCKS) >= 1


@pytest.mark.parametrize("code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_readme_python_block_runs(tmp_path, code):
    r = run_block(code, str(tmp_path))
    assert r.returncode == 0, f"a README python block fails:\n{r.stderr}"
    assert "Warning" not in r.stderr, r.stderr  # and warns of nothing


def test_a_block_that_does_not_run_fails(tmp_path):
    blocks = python_blocks("text\n```python\nimport psoplan\nworld.plan(start, goal)\n```\n")
    assert blocks == ["import psoplan\nworld.plan(start, goal)\n"]
    r = run_block(blocks[0], str(tmp_path))
    assert r.returncode != 0 and "NameError" in r.stderr
