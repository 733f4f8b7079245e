"""Every ```python block of README.md and docs/*.md runs as written, from a folder holding the
repository's data/ (as from the repository root, but writing its files elsewhere); one that fails
fails."""
import glob
import os
import re
import subprocess
import sys

import pytest

import psoplan

DATA = os.path.abspath(os.environ.get("PSOPLAN_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data")))
ROOT = os.path.dirname(DATA)
MARKDOWN = [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))


def python_blocks(markdown):
    return re.findall(r"^```python\n(.*?)^```$", markdown, flags=re.M | re.S)


def run_block(code, folder):
    """Runs the code in `folder` (with data/) on the psoplan this test imports."""
    os.symlink(DATA, os.path.join(folder, "data"))
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(psoplan.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([package_parent, os.environ.get("PYTHONPATH", "")]))
    return subprocess.run([sys.executable, "-c", code], cwd=folder, env=env, capture_output=True, text=True,
                          timeout=600)


BLOCKS = [(os.path.relpath(path, ROOT), i, code) for path in MARKDOWN
          for i, code in enumerate(python_blocks(open(path, encoding="utf-8").read()))]


def test_the_readme_and_the_python_guide_have_python_blocks():
    files = {path for path, _, _ in BLOCKS}
    assert "README.md" in files and os.path.join("docs", "python.md") in files, files


@pytest.mark.parametrize("where,code", [(f"{path}:block{i}", code) for path, i, code in BLOCKS],
                         ids=[f"{path}:block{i}" for path, i, _ in BLOCKS])
def test_readme_python_block_runs(tmp_path, where, code):
    r = run_block(code, str(tmp_path))
    assert r.returncode == 0, f"{where}: a python block fails:\n{r.stderr}"
    assert "Warning" not in r.stderr, r.stderr  # and warns of nothing


def test_a_block_that_does_not_run_fails(tmp_path):
    blocks = python_blocks("text\n```python\nimport psoplan\nworld.plan(start, goal)\n```\n")
    assert blocks == ["import psoplan\nworld.plan(start, goal)\n"]
    r = run_block(blocks[0], str(tmp_path))
    assert r.returncode != 0 and "NameError" in r.stderr
